// validateProject: the semantic checks shared by loading (after types are read) and saving.
#include "project/projectio.h"

#include "anim/posedata.h"
#include "project/jsonpath.h"

#include <array>
#include <cmath>
#include <map>
#include <string_view>

namespace linea {

namespace {

using jsonpath::fail;
using jsonpath::number;

constexpr std::array<const char *, 6> kHumanoidKeys = {"root",       "head",      "left_hand",
                                                       "right_hand", "left_foot", "right_foot"};

void checkHumanoid(const std::map<std::string, std::string> &humanoid)
{
    for (const auto &[key, joint] : humanoid) {
        const std::string path = "humanoid" + jsonpath::member(key);
        bool known = false;
        for (const char *k : kHumanoidKeys)
            known = known || key == k;
        if (!known)
            fail(path, "expected one of root, head, left_hand, right_hand, left_foot, right_foot");
        if (joint.empty())
            fail(path, "expected a joint name");
    }
}

void checkCamera(const Camera &c, const std::string &path)
{
    if (!c.eye.allFinite())
        fail(path + ".eye", "expected finite numbers");
    if (!c.target.allFinite())
        fail(path + ".target", "expected finite numbers");
    if (!c.up.allFinite())
        fail(path + ".up", "expected finite numbers");
    if (!std::isfinite(c.fovDeg) || c.fovDeg <= 0 || c.fovDeg >= 180)
        fail(path + ".fov_deg", "expected a number in (0, 180), got " + number(c.fovDeg));
    const Vec3 forward = c.target - c.eye;
    if (forward.squaredNorm() == 0)
        fail(path, "eye and target are the same point; the camera has no viewing direction");
    // r = f x up must exist (conventions.md), so up may not be zero or along f.
    if (forward.normalized().cross(c.up).norm() <= 1e-9 * c.up.norm() || c.up.squaredNorm() == 0)
        fail(path + ".up", "parallel to the viewing direction (or zero); the camera has no 'up'");
}

// A joint is held at one place at a time: a list naming it twice is ambiguous.
void checkJointPins(const std::vector<JointPin> &pins, const std::string &path)
{
    std::map<std::string_view, size_t> firstUse;
    for (size_t i = 0; i < pins.size(); ++i) {
        const std::string at = path + jsonpath::index(i);
        if (pins[i].joint.empty())
            fail(at + ".joint", "expected a joint name");
        if (!pins[i].position.allFinite())
            fail(at + ".position", "expected finite numbers");
        const auto [it, fresh] = firstUse.emplace(pins[i].joint, i);
        if (!fresh)
            fail(at + ".joint", "\"" + pins[i].joint + "\" is already held by " + path + jsonpath::index(it->second));
    }
}

void checkViewport(const Viewport &v, const std::string &path)
{
    if (!std::isfinite(v.width) || !std::isfinite(v.height) || v.width <= 0 || v.height <= 0)
        fail(path, "expected a positive [width, height] in pixels, got [" + number(v.width) + ", " +
                       number(v.height) + "]");
}

void checkStroke(const Stroke &s, const std::string &path)
{
    if (s.bodyLine.empty())
        fail(path + ".body_line", "expected \"auto\" or a body-line id");
    checkViewport(s.viewport, path + ".viewport");
    checkCamera(s.camera, path + ".camera");
    for (size_t i = 0; i < s.points.size(); ++i)
        if (!s.points[i].allFinite())
            fail(path + ".points" + jsonpath::index(i), "expected finite numbers");
    if (s.result) {
        if (s.result->bodyLine.empty())
            fail(path + ".result.body_line", "expected a body-line id");
        if (!std::isfinite(s.result->energy))
            fail(path + ".result.energy", "expected a finite number");
        for (size_t i = 0; i < s.result->contacts.size(); ++i)
            if (s.result->contacts[i].empty())
                fail(path + ".result.contacts" + jsonpath::index(i), "expected a joint name");
    }
    checkJointPins(s.pins, path + ".pins");
}

void checkPose(const PoseData &pose, const std::string &path)
{
    if (!pose.root.allFinite())
        fail(path + ".root", "expected finite numbers");
    for (const auto &[name, q] : pose.rotations) {
        const std::string at = path + ".rotations" + jsonpath::member(name);
        if (name.empty())
            fail(at, "expected a joint name as the key");
        const double norm = q.norm();
        if (!std::isfinite(norm))
            fail(at, "expected finite numbers");
        if (std::abs(norm - 1.0) > kUnitQuaternionTolerance)
            fail(at, "expected a unit quaternion [w, x, y, z], its norm is " + number(norm));
    }
}

void checkKeyframe(const Keyframe &k, const std::string &path, int length)
{
    if (k.frame < 0 || k.frame >= length)
        fail(path + ".frame", std::to_string(k.frame) + " is outside [0, " + std::to_string(length) +
                                  "), the project's length");
    for (size_t i = 0; i < k.strokes.size(); ++i)
        checkStroke(k.strokes[i], path + ".strokes" + jsonpath::index(i));
    if (k.basePose)
        checkPose(*k.basePose, path + ".base_pose");
    if (k.pose)
        checkPose(*k.pose, path + ".pose");
    checkJointPins(k.pins, path + ".pins");
    checkJointPins(k.contacts, path + ".contacts");
    for (size_t h = 0; h < k.replaced.size(); ++h) {
        const ReplacedHistory &r = k.replaced[h];
        const std::string at = path + ".replaced_history" + jsonpath::index(h);
        if (r.replacedBy.empty())
            fail(at + ".replaced_by", "expected what replaced the pose (paste, paste_mirrored, mirror, breakdown)");
        for (size_t i = 0; i < r.strokes.size(); ++i)
            checkStroke(r.strokes[i], at + ".strokes" + jsonpath::index(i));
        if (r.basePose)
            checkPose(*r.basePose, at + ".base_pose");
    }
}

void checkReferenceImage(const ReferenceImage &r, const std::string &path, int length)
{
    if (r.path.empty())
        fail(path + ".path", "expected a non-empty image file path");
    if (!std::isfinite(r.opacity) || r.opacity < 0 || r.opacity > 1)
        fail(path + ".opacity", "expected a number from 0 to 1, got " + number(r.opacity));
    if (r.frame && (*r.frame < 0 || *r.frame >= length))
        fail(path + ".frame", "expected a frame from 0 to " + std::to_string(length - 1) + ", got " +
                                  std::to_string(*r.frame));
}

void checkProject(const Project &p)
{
    if (p.character.empty())
        fail("character", "expected a non-empty string (\"builtin:mannequin\" or a rig file path)");
    checkHumanoid(p.humanoid);
    if (!std::isfinite(p.fps))
        fail("fps", "expected a finite number");
    if (p.fps <= 0)
        fail("fps", "expected a positive number, got " + number(p.fps));
    if (p.length <= 0)
        fail("length", "expected a positive integer, got " + std::to_string(p.length));
    std::map<int, size_t> firstUse;
    for (size_t i = 0; i < p.keyframes.size(); ++i) {
        const std::string path = "keyframes" + jsonpath::index(i);
        checkKeyframe(p.keyframes[i], path, p.length);
        const auto [it, fresh] = firstUse.emplace(p.keyframes[i].frame, i);
        if (!fresh)
            fail(path + ".frame", std::to_string(p.keyframes[i].frame) + " is already used by keyframes" +
                                      jsonpath::index(it->second));
    }
    if (const std::optional<CharacterPlacement> &placement = p.characterPlacement) {
        if (!std::isfinite(placement->floorOffset))
            fail("character_placement.floor_offset", "expected a finite number, got " + number(placement->floorOffset));
        if (!std::isfinite(placement->height) || placement->height <= 0)
            fail("character_placement.height",
                 "expected the character's height, a positive number, got " + number(placement->height));
    }
    if (p.shotCamera) {
        checkCamera(p.shotCamera->camera, "shot_camera.camera");
        checkViewport(p.shotCamera->viewport, "shot_camera.viewport");
    }
    for (size_t i = 0; i < p.referenceImages.size(); ++i)
        checkReferenceImage(p.referenceImages[i], "reference_images" + jsonpath::index(i), p.length);
}

} // namespace

Status validateProject(const Project &project)
{
    try {
        checkProject(project);
    } catch (const jsonpath::FieldError &e) {
        return makeError(e.message);
    }
    return {};
}

} // namespace linea
