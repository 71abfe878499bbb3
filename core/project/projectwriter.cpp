// serializeProject: Project -> pretty JSON with the key order of docs/project-format.md.
#include "project/projectio.h"

#include "project/jsonpath.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <numeric>

namespace linea {

namespace {

// Appends to one string; nlohmann's own pretty printer puts every number of a point on its own
// line and sorts keys, which is neither readable nor the documented order.
class Writer
{
public:
    explicit Writer(size_t reserve) { mOut.reserve(reserve); }
    std::string take() { return std::move(mOut); }

    void raw(std::string_view s) { mOut += s; }
    void newline(int depth)
    {
        mOut += '\n';
        mOut.append(static_cast<size_t>(depth) * 2, ' ');
    }
    void key(std::string_view k)
    {
        string(k);
        mOut += ": ";
    }
    void string(std::string_view s)
    {
        // Invalid UTF-8 cannot come from a loaded file; for a hand-built project it becomes U+FFFD
        // rather than an exception.
        mOut += nlohmann::json(std::string(s)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    void number(double v) { jsonpath::appendNumber(mOut, v); }
    void integer(long long v) { mOut += std::to_string(v); }
    void boolean(bool v) { mOut += v ? "true" : "false"; }
    template <typename V> void vector(const V &v)
    {
        mOut += '[';
        for (int i = 0; i < v.size(); ++i) {
            if (i)
                mOut += ", ";
            number(v[i]);
        }
        mOut += ']';
    }

private:
    std::string mOut;
};

void writeCamera(Writer &w, const Camera &c)
{
    w.raw("{\"eye\": ");
    w.vector(c.eye);
    w.raw(", \"target\": ");
    w.vector(c.target);
    w.raw(", \"up\": ");
    w.vector(c.up);
    w.raw(", \"fov_deg\": ");
    w.number(c.fovDeg);
    w.raw("}");
}

void writePoints(Writer &w, const std::vector<Vec2> &points, int depth)
{
    w.raw("[");
    for (size_t i = 0; i < points.size(); ++i) {
        w.raw(i ? "," : "");
        w.newline(depth + 1);
        w.vector(points[i]);
    }
    if (!points.empty())
        w.newline(depth);
    w.raw("]");
}

// One pin a line: [{"joint": name, "position": [x, y, z]}, ...], after `"key": `.
void writeJointPins(Writer &w, const char *key, const std::vector<JointPin> &pins, int depth)
{
    w.raw(",");
    w.newline(depth);
    w.key(key);
    w.raw("[");
    for (size_t i = 0; i < pins.size(); ++i) {
        w.raw(i ? "," : "");
        w.newline(depth + 1);
        w.raw("{\"joint\": ");
        w.string(pins[i].joint);
        w.raw(", \"position\": ");
        w.vector(pins[i].position);
        w.raw("}");
    }
    w.newline(depth);
    w.raw("]");
}

void writeResult(Writer &w, const StrokeResult &r)
{
    w.raw("{\"body_line\": ");
    w.string(r.bodyLine);
    w.raw(", \"reversed\": ");
    w.boolean(r.reversed);
    w.raw(", \"energy\": ");
    w.number(r.energy);
    if (!r.contacts.empty()) {
        w.raw(", \"contacts\": [");
        for (size_t i = 0; i < r.contacts.size(); ++i) {
            w.raw(i ? ", " : "");
            w.string(r.contacts[i]);
        }
        w.raw("]");
    }
    w.raw("}");
}

void writeStroke(Writer &w, const Stroke &s, int depth)
{
    w.raw("{");
    w.newline(depth + 1);
    w.raw("\"kind\": ");
    w.string(strokeKindId(s.kind));
    w.raw(",");
    w.newline(depth + 1);
    w.raw("\"body_line\": ");
    w.string(s.bodyLine);
    w.raw(",");
    w.newline(depth + 1);
    w.raw("\"viewport\": ");
    w.vector(Vec2(s.viewport.width, s.viewport.height));
    w.raw(",");
    w.newline(depth + 1);
    w.raw("\"camera\": ");
    writeCamera(w, s.camera);
    w.raw(",");
    w.newline(depth + 1);
    w.raw("\"points\": ");
    writePoints(w, s.points, depth + 1);
    if (!s.pins.empty())
        writeJointPins(w, "pins", s.pins, depth + 1);
    if (s.result) {
        w.raw(",");
        w.newline(depth + 1);
        w.raw("\"result\": ");
        writeResult(w, *s.result);
    }
    w.newline(depth);
    w.raw("}");
}

void writePose(Writer &w, const PoseData &pose, int depth)
{
    w.raw("{");
    w.newline(depth + 1);
    w.raw("\"root\": ");
    w.vector(pose.root);
    w.raw(",");
    w.newline(depth + 1);
    w.raw("\"rotations\": {");
    bool first = true;
    for (const auto &[name, q] : pose.rotations) {
        w.raw(first ? "" : ",");
        first = false;
        w.newline(depth + 2);
        w.key(name);
        w.vector(Vec4(q.w(), q.x(), q.y(), q.z()));
    }
    if (!pose.rotations.empty())
        w.newline(depth + 1);
    w.raw("}");
    w.newline(depth);
    w.raw("}");
}

void writeStrokes(Writer &w, const std::vector<Stroke> &strokes, int depth)
{
    w.raw("[");
    for (size_t i = 0; i < strokes.size(); ++i) {
        w.raw(i ? "," : "");
        w.newline(depth + 1);
        writeStroke(w, strokes[i], depth + 1);
    }
    if (!strokes.empty())
        w.newline(depth);
    w.raw("]");
}

/** ",\n "replaced_history": [{"replaced_by": …, "base_pose": …, "strokes": […]}, …]" */
void writeReplacedHistory(Writer &w, const std::vector<ReplacedHistory> &replaced, int depth)
{
    w.raw(",");
    w.newline(depth);
    w.raw("\"replaced_history\": [");
    for (size_t i = 0; i < replaced.size(); ++i) {
        const ReplacedHistory &h = replaced[i];
        w.raw(i ? "," : "");
        w.newline(depth + 1);
        w.raw("{");
        w.newline(depth + 2);
        w.raw("\"replaced_by\": ");
        w.string(h.replacedBy);
        w.raw(",");
        w.newline(depth + 2);
        w.raw("\"strokes\": ");
        writeStrokes(w, h.strokes, depth + 2);
        if (h.basePose) {
            w.raw(",");
            w.newline(depth + 2);
            w.raw("\"base_pose\": ");
            writePose(w, *h.basePose, depth + 2);
        }
        w.newline(depth + 1);
        w.raw("}");
    }
    w.newline(depth);
    w.raw("]");
}

void writeKeyframe(Writer &w, const Keyframe &k, int depth)
{
    w.raw("{");
    w.newline(depth + 1);
    w.raw("\"frame\": ");
    w.integer(k.frame);
    w.raw(",");
    w.newline(depth + 1);
    w.raw("\"interpolation\": ");
    w.string(interpolationId(k.interpolation));
    w.raw(",");
    w.newline(depth + 1);
    w.raw("\"strokes\": ");
    writeStrokes(w, k.strokes, depth + 1);
    if (k.basePose) {
        w.raw(",");
        w.newline(depth + 1);
        w.raw("\"base_pose\": ");
        writePose(w, *k.basePose, depth + 1);
    }
    if (k.pose) {
        w.raw(",");
        w.newline(depth + 1);
        w.raw("\"pose\": ");
        writePose(w, *k.pose, depth + 1);
    }
    if (!k.pins.empty())
        writeJointPins(w, "pins", k.pins, depth + 1);
    if (!k.contacts.empty())
        writeJointPins(w, "contacts", k.contacts, depth + 1);
    if (k.breakdown) {
        w.raw(",");
        w.newline(depth + 1);
        w.raw("\"breakdown\": true");
    }
    if (!k.replaced.empty())
        writeReplacedHistory(w, k.replaced, depth + 1);
    w.newline(depth);
    w.raw("}");
}

void writeHumanoid(Writer &w, const std::map<std::string, std::string> &humanoid)
{
    w.raw("\"humanoid\": {");
    bool first = true;
    for (const auto &[key, joint] : humanoid) {
        w.raw(first ? "" : ",");
        first = false;
        w.newline(2);
        w.key(key);
        w.string(joint);
    }
    w.newline(1);
    w.raw("},");
    w.newline(1);
}

void writeReferenceImages(Writer &w, const std::vector<ReferenceImage> &images)
{
    w.raw("\"reference_images\": [");
    for (size_t i = 0; i < images.size(); ++i) {
        const ReferenceImage &r = images[i];
        w.raw(i ? "," : "");
        w.newline(2);
        w.raw("{\"path\": ");
        w.string(r.path);
        w.raw(", \"opacity\": ");
        w.number(r.opacity);
        if (r.frame) {
            w.raw(", \"frame\": ");
            w.integer(*r.frame);
        }
        w.raw("}");
    }
    w.newline(1);
    w.raw("],");
    w.newline(1);
}

void writeShotCamera(Writer &w, const ShotCamera &shot)
{
    w.raw("\"shot_camera\": {\"camera\": ");
    writeCamera(w, shot.camera);
    w.raw(", \"viewport\": ");
    w.vector(Vec2(shot.viewport.width, shot.viewport.height));
    w.raw("},");
    w.newline(1);
}

void writeCharacterPlacement(Writer &w, const CharacterPlacement &placement)
{
    w.raw("\"character_placement\": {\"floor_offset\": ");
    w.number(placement.floorOffset);
    w.raw(", \"height\": ");
    w.number(placement.height);
    w.raw("},");
    w.newline(1);
}

// About 40 bytes a point and 1 KB a keyframe's other fields: one allocation for typical files.
size_t estimateSize(const Project &p)
{
    size_t points = 0, strokes = 0;
    for (const Keyframe &k : p.keyframes)
        for (const Stroke &s : k.strokes) {
            points += s.points.size();
            ++strokes;
        }
    return 1024 + p.keyframes.size() * 1024 + strokes * 512 + points * 48;
}

} // namespace

std::string serializeProject(const Project &project)
{
    Writer w(estimateSize(project));
    w.raw("{");
    w.newline(1);
    w.raw("\"format\": \"linea-project\",");
    w.newline(1);
    w.raw("\"version\": ");
    w.integer(kProjectFormatVersion);
    w.raw(",");
    w.newline(1);
    w.raw("\"character\": ");
    w.string(project.character);
    w.raw(",");
    w.newline(1);
    if (!project.humanoid.empty())
        writeHumanoid(w, project.humanoid);
    if (project.characterPlacement)
        writeCharacterPlacement(w, *project.characterPlacement);
    w.raw("\"fps\": ");
    w.number(project.fps);
    w.raw(",");
    w.newline(1);
    w.raw("\"length\": ");
    w.integer(project.length);
    w.raw(",");
    w.newline(1);
    if (!project.floor) { // the default (on) is not written
        w.raw("\"floor\": false,");
        w.newline(1);
    }
    if (project.shotCamera)
        writeShotCamera(w, *project.shotCamera);
    if (!project.referenceImages.empty())
        writeReferenceImages(w, project.referenceImages);
    w.raw("\"keyframes\": [");
    // By frame, whatever the vector's order, so that files are canonical.
    std::vector<size_t> order(project.keyframes.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return project.keyframes[a].frame < project.keyframes[b].frame;
    });
    for (size_t i = 0; i < order.size(); ++i) {
        w.raw(i ? "," : "");
        w.newline(2);
        writeKeyframe(w, project.keyframes[order[i]], 2);
    }
    if (!order.empty())
        w.newline(1);
    w.raw("]");
    w.newline(0);
    w.raw("}\n");
    return w.take();
}

} // namespace linea
