#pragma once
// Test helper: the first field where two projects differ, bit for bit, as a JSON path ("" if none).

#include "project/project.h"

#include <bit>
#include <cstdint>
#include <string>

namespace linea::test {

inline bool sameBits(double a, double b)
{
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

template <typename M> bool sameBits(const M &a, const M &b)
{
    for (int i = 0; i < a.size(); ++i)
        if (!sameBits(a[i], b[i]))
            return false;
    return true;
}

inline bool sameBits(const Quat &a, const Quat &b)
{
    return sameBits(a.coeffs(), b.coeffs());
}

inline std::string diffPose(const PoseData &a, const PoseData &b, const std::string &at)
{
    if (!sameBits(a.root, b.root))
        return at + ".root";
    if (a.rotations.size() != b.rotations.size())
        return at + ".rotations (count)";
    for (auto ia = a.rotations.begin(), ib = b.rotations.begin(); ia != a.rotations.end(); ++ia, ++ib)
        if (ia->first != ib->first || !sameBits(ia->second, ib->second))
            return at + ".rotations." + ia->first;
    return {};
}

inline std::string diffOptionalPose(const std::optional<PoseData> &a, const std::optional<PoseData> &b,
                                    const std::string &at)
{
    if (a.has_value() != b.has_value())
        return at + " (presence)";
    return a ? diffPose(*a, *b, at) : std::string();
}

inline std::string diffPins(const std::vector<JointPin> &a, const std::vector<JointPin> &b, const std::string &at)
{
    if (a.size() != b.size())
        return at + " (count)";
    for (size_t i = 0; i < a.size(); ++i)
        if (a[i].joint != b[i].joint || !sameBits(a[i].position, b[i].position))
            return at + "[" + std::to_string(i) + "]";
    return {};
}

inline bool sameCameraBits(const Camera &a, const Camera &b)
{
    return sameBits(a.eye, b.eye) && sameBits(a.target, b.target) && sameBits(a.up, b.up) &&
           sameBits(a.fovDeg, b.fovDeg);
}

inline std::string diffStroke(const Stroke &a, const Stroke &b, const std::string &at)
{
    if (a.kind != b.kind)
        return at + ".kind";
    if (a.bodyLine != b.bodyLine)
        return at + ".body_line";
    if (!sameBits(a.viewport.width, b.viewport.width) || !sameBits(a.viewport.height, b.viewport.height))
        return at + ".viewport";
    if (!sameCameraBits(a.camera, b.camera))
        return at + ".camera";
    if (a.points.size() != b.points.size())
        return at + ".points (count)";
    for (size_t i = 0; i < a.points.size(); ++i)
        if (!sameBits(a.points[i], b.points[i]))
            return at + ".points[" + std::to_string(i) + "]";
    if (auto d = diffPins(a.pins, b.pins, at + ".pins"); !d.empty())
        return d;
    if (a.result.has_value() != b.result.has_value())
        return at + ".result (presence)";
    if (a.result && (a.result->bodyLine != b.result->bodyLine || a.result->reversed != b.result->reversed ||
                     !sameBits(a.result->energy, b.result->energy) || a.result->contacts != b.result->contacts))
        return at + ".result";
    return {};
}

inline std::string diffKeyframe(const Keyframe &a, const Keyframe &b, const std::string &at)
{
    if (a.frame != b.frame)
        return at + ".frame";
    if (a.interpolation != b.interpolation)
        return at + ".interpolation";
    if (a.strokes.size() != b.strokes.size())
        return at + ".strokes (count)";
    for (size_t i = 0; i < a.strokes.size(); ++i)
        if (auto d = diffStroke(a.strokes[i], b.strokes[i], at + ".strokes[" + std::to_string(i) + "]");
            !d.empty())
            return d;
    if (auto d = diffOptionalPose(a.basePose, b.basePose, at + ".base_pose"); !d.empty())
        return d;
    if (auto d = diffOptionalPose(a.pose, b.pose, at + ".pose"); !d.empty())
        return d;
    if (auto d = diffPins(a.pins, b.pins, at + ".pins"); !d.empty())
        return d;
    if (a.breakdown != b.breakdown)
        return at + ".breakdown";
    if (a.replaced.size() != b.replaced.size())
        return at + ".replaced_history (count)";
    for (size_t h = 0; h < a.replaced.size(); ++h) {
        const std::string hat = at + ".replaced_history[" + std::to_string(h) + "]";
        const ReplacedHistory &ra = a.replaced[h], &rb = b.replaced[h];
        if (ra.replacedBy != rb.replacedBy)
            return hat + ".replaced_by";
        if (ra.strokes.size() != rb.strokes.size())
            return hat + ".strokes (count)";
        for (size_t i = 0; i < ra.strokes.size(); ++i)
            if (auto d = diffStroke(ra.strokes[i], rb.strokes[i], hat + ".strokes[" + std::to_string(i) + "]");
                !d.empty())
                return d;
        if (auto d = diffOptionalPose(ra.basePose, rb.basePose, hat + ".base_pose"); !d.empty())
            return d;
    }
    return diffPins(a.contacts, b.contacts, at + ".contacts");
}

/** "" when a and b are equal field by field (doubles compared bit for bit), else the first difference. */
inline std::string diffProjects(const Project &a, const Project &b)
{
    if (a.character != b.character)
        return "character";
    if (a.humanoid != b.humanoid)
        return "humanoid";
    if (!sameBits(a.fps, b.fps))
        return "fps";
    if (a.length != b.length)
        return "length";
    if (a.floor != b.floor)
        return "floor";
    if (a.characterPlacement.has_value() != b.characterPlacement.has_value() ||
        (a.characterPlacement && (!sameBits(a.characterPlacement->floorOffset, b.characterPlacement->floorOffset) ||
                                  !sameBits(a.characterPlacement->height, b.characterPlacement->height))))
        return "character_placement";
    if (a.shotCamera.has_value() != b.shotCamera.has_value())
        return "shot_camera (presence)";
    if (a.shotCamera && (!sameCameraBits(a.shotCamera->camera, b.shotCamera->camera) ||
                         !sameBits(a.shotCamera->viewport.width, b.shotCamera->viewport.width) ||
                         !sameBits(a.shotCamera->viewport.height, b.shotCamera->viewport.height)))
        return "shot_camera";
    if (a.keyframes.size() != b.keyframes.size())
        return "keyframes (count)";
    for (size_t i = 0; i < a.keyframes.size(); ++i)
        if (auto d = diffKeyframe(a.keyframes[i], b.keyframes[i], "keyframes[" + std::to_string(i) + "]");
            !d.empty())
            return d;
    return {};
}

} // namespace linea::test
