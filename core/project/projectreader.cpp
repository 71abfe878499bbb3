// parseProject: JSON text -> Project. Types and presence are checked here, field by field, with
// the field's JSON path; ranges and cross-field rules are validateProject's.
#include "project/projectio.h"

#include "anim/posedata.h"
#include "project/jsonpath.h"
#include "project/projectdom.h"
#include "project/projectreaderjson.h"
#include "stroke/strokeprep.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace linea {

namespace {

using json = nlohmann::json;
using jsonpath::fail;
using jsonpath::Path;

std::string got(const json &v)
{
    // A large container is described, not printed: the message keeps 40 characters of it anyway.
    if ((v.is_array() || v.is_object()) && v.size() > 16)
        return ", got " + std::string(v.is_array() ? "an array of " : "an object of ") + std::to_string(v.size()) +
               (v.is_array() ? " items" : " members");
    std::string text = v.dump(-1, ' ', false, json::error_handler_t::replace);
    if (text.size() > 40)
        text = text.substr(0, 37) + "...";
    return ", got " + text;
}

const json &object(const json &v, const Path &p)
{
    if (!v.is_object())
        fail(p.str(), "expected an object" + got(v));
    return v;
}

const json &array(const json &v, const Path &p)
{
    if (!v.is_array())
        fail(p.str(), "expected an array" + got(v));
    return v;
}

const json *optional(const json &obj, const char *key)
{
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

const json &required(const json &obj, const Path &p, const char *key)
{
    const json *v = optional(obj, key);
    if (!v)
        fail(p[key].str(), "missing");
    return *v;
}

double number(const json &v, const Path &p)
{
    if (!v.is_number())
        fail(p.str(), "expected a number" + got(v));
    return v.get<double>();
}

int integer(const json &v, const Path &p)
{
    // Unsigned first: 2^64 - 1 read as a signed number would pass for -1.
    const bool fits = v.is_number_unsigned() ? v.get<std::uint64_t>() <= INT32_MAX
                                             : v.is_number_integer() && v.get<std::int64_t>() >= INT32_MIN &&
                                                   v.get<std::int64_t>() <= INT32_MAX;
    // 12.0 is accepted as 12; 12.5 is not.
    const bool integral = v.is_number_float() && std::trunc(v.get<double>()) == v.get<double>() &&
                          std::abs(v.get<double>()) <= INT32_MAX;
    if (!fits && !integral)
        fail(p.str(), "expected an integer" + got(v));
    return fits ? static_cast<int>(v.get<std::int64_t>()) : static_cast<int>(v.get<double>());
}

std::string string(const json &v, const Path &p)
{
    if (!v.is_string())
        fail(p.str(), "expected a string" + got(v));
    return v.get<std::string>();
}

bool boolean(const json &v, const Path &p)
{
    if (!v.is_boolean())
        fail(p.str(), "expected true or false" + got(v));
    return v.get<bool>();
}

// A fixed-size number array. The message names the array, then the element, so that a bad
// coordinate reads "points[5]: expected a number at [1], got ...".
template <int N> Eigen::Matrix<double, N, 1> vector(const json &v, const Path &p, const char *shape)
{
    if (!v.is_array() || v.size() != N)
        fail(p.str(), std::string("expected ") + shape + got(v));
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i) {
        if (!v[i].is_number())
            fail(p.str(), "expected a number at " + jsonpath::index(i) + got(v[i]));
        out[i] = v[i].get<double>();
    }
    return out;
}

Camera readCamera(const json &v, const Path &p)
{
    object(v, p);
    Camera c;
    c.eye = vector<3>(required(v, p, "eye"), p["eye"], "a number triple [x, y, z]");
    c.target = vector<3>(required(v, p, "target"), p["target"], "a number triple [x, y, z]");
    c.up = vector<3>(required(v, p, "up"), p["up"], "a number triple [x, y, z]");
    c.fovDeg = number(required(v, p, "fov_deg"), p["fov_deg"]);
    return c;
}

// A list of joint names (a stroke result's "contacts").
std::vector<std::string> readJointNames(const json &v, const Path &p)
{
    array(v, p);
    std::vector<std::string> names;
    names.reserve(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        names.push_back(string(v[i], p[i]));
    return names;
}

StrokeResult readResult(const json &v, const Path &p)
{
    object(v, p);
    StrokeResult r;
    r.bodyLine = string(required(v, p, "body_line"), p["body_line"]);
    r.reversed = boolean(required(v, p, "reversed"), p["reversed"]);
    r.energy = number(required(v, p, "energy"), p["energy"]);
    if (const json *c = optional(v, "contacts"))
        r.contacts = readJointNames(*c, p["contacts"]);
    return r;
}

// Pins and contacts: [{"joint": name, "position": [x, y, z]}, ...].
std::vector<JointPin> readJointPins(const json &v, const Path &p)
{
    array(v, p);
    std::vector<JointPin> pins;
    pins.reserve(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
        const Path at = p[i];
        object(v[i], at);
        JointPin pin;
        pin.joint = string(required(v[i], at, "joint"), at["joint"]);
        pin.position = vector<3>(required(v[i], at, "position"), at["position"], "a number triple [x, y, z]");
        pins.push_back(std::move(pin));
    }
    return pins;
}

std::vector<Vec2> readPoints(const json &v, const Path &p)
{
    // Counted before anything is allocated: a stroke is 16 bytes a point here and in the app.
    const size_t count = v.is_binary() ? v.get_binary().size() / (2 * sizeof(double)) : v.is_array() ? v.size() : 0;
    if (count > kMaxStrokePoints)
        fail(p.str(), std::to_string(count) + " points; Linea reads strokes of up to " +
                          std::to_string(kMaxStrokePoints));
    if (v.is_binary()) { // packed by projectdom::parse: x0, y0, x1, y1, ...
        const auto &bytes = v.get_binary();
        std::vector<Vec2> points(bytes.size() / (2 * sizeof(double)));
        for (size_t i = 0; i < points.size(); ++i)
            std::memcpy(points[i].data(), bytes.data() + i * 2 * sizeof(double), 2 * sizeof(double));
        return points;
    }
    array(v, p);
    std::vector<Vec2> points;
    points.reserve(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        points.push_back(vector<2>(v[i], p[i], "a number pair [x, y]"));
    return points;
}

Stroke readStroke(const json &v, const Path &p)
{
    object(v, p);
    Stroke s;
    const json &kind = required(v, p, "kind");
    const auto k = kind.is_string() ? strokeKindFromId(kind.get<std::string>()) : std::nullopt;
    if (!k)
        fail(p["kind"].str(), "expected one of line_of_action, secondary" + got(kind));
    s.kind = *k;
    if (const json *b = optional(v, "body_line"))
        s.bodyLine = string(*b, p["body_line"]);
    const Vec2 viewport = vector<2>(required(v, p, "viewport"), p["viewport"], "[width, height] in pixels");
    s.viewport = {viewport.x(), viewport.y()};
    s.camera = readCamera(required(v, p, "camera"), p["camera"]);
    s.points = readPoints(required(v, p, "points"), p["points"]);
    if (const json *pins = optional(v, "pins"))
        s.pins = readJointPins(*pins, p["pins"]);
    if (const json *r = optional(v, "result"))
        s.result = readResult(*r, p["result"]);
    return s;
}

PoseData readPose(const json &v, const Path &p)
{
    object(v, p);
    PoseData pose;
    pose.root = vector<3>(required(v, p, "root"), p["root"], "a number triple [x, y, z]");
    if (const json *r = optional(v, "rotations")) {
        const Path rp = p["rotations"];
        for (const auto &[name, q] : object(*r, rp).items()) {
            const Vec4 wxyz = vector<4>(q, rp[name], "a quaternion [w, x, y, z]");
            pose.rotations.emplace(name, Quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]));
        }
    }
    return pose;
}

Interpolation readInterpolation(const json &v, const Path &p)
{
    const auto i = v.is_string() ? interpolationFromId(v.get<std::string>()) : std::nullopt;
    if (!i)
        fail(p.str(), "expected one of smooth, linear, step, ease_in, ease_out, ease_in_out" + got(v));
    return *i;
}

std::vector<Stroke> readStrokes(const json &v, const Path &p)
{
    array(v, p);
    std::vector<Stroke> strokes;
    strokes.reserve(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        strokes.push_back(readStroke(v[i], p[i]));
    return strokes;
}

ReplacedHistory readReplacedHistory(const json &v, const Path &p)
{
    object(v, p);
    ReplacedHistory h;
    h.replacedBy = string(required(v, p, "replaced_by"), p["replaced_by"]);
    if (const json *s = optional(v, "strokes"))
        h.strokes = readStrokes(*s, p["strokes"]);
    if (const json *b = optional(v, "base_pose"))
        h.basePose = readPose(*b, p["base_pose"]);
    return h;
}

Keyframe readKeyframe(const json &v, const Path &p)
{
    object(v, p);
    Keyframe k;
    k.frame = integer(required(v, p, "frame"), p["frame"]);
    if (const json *i = optional(v, "interpolation"))
        k.interpolation = readInterpolation(*i, p["interpolation"]);
    if (const json *s = optional(v, "strokes"))
        k.strokes = readStrokes(*s, p["strokes"]);
    if (const json *b = optional(v, "base_pose"))
        k.basePose = readPose(*b, p["base_pose"]);
    if (const json *q = optional(v, "pose"))
        k.pose = readPose(*q, p["pose"]);
    if (const json *pins = optional(v, "pins"))
        k.pins = readJointPins(*pins, p["pins"]);
    if (const json *c = optional(v, "contacts"))
        k.contacts = readJointPins(*c, p["contacts"]);
    if (const json *b = optional(v, "breakdown"))
        k.breakdown = boolean(*b, p["breakdown"]);
    if (const json *h = optional(v, "replaced_history")) {
        const Path hp = p["replaced_history"];
        array(*h, hp);
        for (size_t i = 0; i < h->size(); ++i)
            k.replaced.push_back(readReplacedHistory((*h)[i], hp[i]));
    }
    return k;
}

ReferenceImage readReferenceImage(const json &v, const Path &p)
{
    object(v, p);
    ReferenceImage r;
    r.path = string(required(v, p, "path"), p["path"]);
    if (const json *o = optional(v, "opacity"))
        r.opacity = number(*o, p["opacity"]);
    if (const json *f = optional(v, "frame"))
        r.frame = integer(*f, p["frame"]);
    return r;
}

ShotCamera readShotCamera(const json &v, const Path &p)
{
    object(v, p);
    ShotCamera shot;
    shot.camera = readCamera(required(v, p, "camera"), p["camera"]);
    const Vec2 viewport = vector<2>(required(v, p, "viewport"), p["viewport"], "[width, height] in pixels");
    shot.viewport = {viewport.x(), viewport.y()};
    return shot;
}

CharacterPlacement readCharacterPlacement(const json &v, const Path &p)
{
    object(v, p);
    return {number(required(v, p, "floor_offset"), p["floor_offset"]), number(required(v, p, "height"), p["height"])};
}

void readHeader(const json &doc, const Path &root)
{
    const json *format = optional(doc, "format");
    if (!format)
        fail("format", "missing; this is not a Linea project");
    if (!format->is_string() || format->get<std::string>() != "linea-project")
        fail("format", "expected \"linea-project\"" + got(*format) + "; this is not a Linea project");
    const json &versionValue = required(doc, root, "version");
    const int version = integer(versionValue, root["version"]);
    if (version > kProjectFormatVersion)
        fail("", "version " + std::to_string(version) + " is newer than this Linea understands (" +
                     std::to_string(kProjectFormatVersion) + "); update Linea");
    if (version < 1)
        fail("version", "expected " + std::to_string(kProjectFormatVersion) + got(versionValue));
}

Project readProject(const json &doc)
{
    const Path root;
    if (!doc.is_object())
        fail("", "expected a JSON object at the top level" + got(doc));
    readHeader(doc, root);
    Project p;
    p.character = string(required(doc, root, "character"), root["character"]);
    if (const json *h = optional(doc, "humanoid"))
        for (const auto &[key, joint] : object(*h, root["humanoid"]).items())
            p.humanoid[key] = string(joint, root["humanoid"][key]);
    if (const json *placement = optional(doc, "character_placement"))
        p.characterPlacement = readCharacterPlacement(*placement, root["character_placement"]);
    p.fps = number(required(doc, root, "fps"), root["fps"]);
    p.length = integer(required(doc, root, "length"), root["length"]);
    if (const json *f = optional(doc, "floor"))
        p.floor = boolean(*f, root["floor"]);
    if (const json *shot = optional(doc, "shot_camera"))
        p.shotCamera = readShotCamera(*shot, root["shot_camera"]);
    const json &keys = array(required(doc, root, "keyframes"), root["keyframes"]);
    p.keyframes.reserve(keys.size());
    for (size_t i = 0; i < keys.size(); ++i)
        p.keyframes.push_back(readKeyframe(keys[i], root["keyframes"][i]));
    if (const json *refs = optional(doc, "reference_images")) {
        const Path rp = root["reference_images"];
        array(*refs, rp);
        for (size_t i = 0; i < refs->size(); ++i)
            p.referenceImages.push_back(readReferenceImage((*refs)[i], rp[i]));
    }
    return p;
}

void normalizeRotations(Project &p)
{
    for (Keyframe &k : p.keyframes) {
        std::vector<std::optional<PoseData> *> poses{&k.basePose, &k.pose};
        for (ReplacedHistory &h : k.replaced)
            poses.push_back(&h.basePose);
        for (std::optional<PoseData> *pose : poses)
            if (*pose)
                for (auto &[name, q] : (*pose)->rotations)
                    q = normalizedRotation(q);
    }
}

} // namespace

Expected<Project> parseProject(std::string_view text)
{
    // Well-formed files take the fast reader; anything it declines is read again by the
    // reference parser, which alone writes the error messages.
    std::optional<json> fast = projectjson::parseFast(text);
    Expected<json> parsed = fast ? Expected<json>(std::move(*fast)) : projectdom::parse(text);
    if (!parsed)
        return parsed.error();
    json doc = std::move(parsed).value();
    try {
        Project project = readProject(doc);
        doc = json(); // the DOM is the larger copy; free it before the project grows further
        if (Status valid = validateProject(project); !valid)
            return valid.error();
        normalizeRotations(project);
        std::stable_sort(project.keyframes.begin(), project.keyframes.end(),
                         [](const Keyframe &a, const Keyframe &b) { return a.frame < b.frame; });
        return project;
    } catch (const jsonpath::FieldError &e) {
        return makeError(e.message);
    }
}

} // namespace linea
