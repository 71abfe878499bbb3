// linea-cli info: a JSON summary of a .linea project, for scripts and for checking a file.
#include "cli/args.h"
#include "cli/commands.h"

#include "project/projectio.h"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <iostream>
#include <optional>
#include <vector>

namespace linea::cli {

namespace {

constexpr const char *kUsage = R"(usage: linea-cli info FILE.linea

Validates a project and prints a JSON summary on stdout: format version, character, fps,
length, whether the floor is a limit of the solve, the shot camera (its eye, target, up,
vertical field of view and viewport, as the file stores it; null when none is set), keyframe and
stroke counts, and per keyframe
its frame, interpolation, stroke count, whether it has a pose and a base pose, the body line each
stroke was solved to (null for a stroke the solver has not resolved yet), the joints pinned
and planted on the floor (contacts), whether it is a breakdown, and how many strokes a pasted,
mirrored or broken-down pose replaced (kept in the file, not replayed).

Exit status: 0 on success, 2 when the file is missing or not a valid project (one line
"error: <message>" on stderr).
)";

nlohmann::ordered_json pinNames(const std::vector<JointPin> &pins)
{
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    for (const JointPin &pin : pins)
        names.push_back(pin.joint);
    return names;
}

size_t replacedStrokes(const Keyframe &k)
{
    size_t n = 0;
    for (const ReplacedHistory &h : k.replaced)
        n += h.strokes.size();
    return n;
}

nlohmann::ordered_json keyframeSummary(const Keyframe &k)
{
    nlohmann::ordered_json lines = nlohmann::ordered_json::array();
    for (const Stroke &s : k.strokes)
        lines.push_back(s.result ? nlohmann::ordered_json(s.result->bodyLine) : nlohmann::ordered_json());
    return {{"frame", k.frame},
            {"interpolation", interpolationId(k.interpolation)},
            {"strokes", k.strokes.size()},
            {"has_pose", k.pose.has_value()},
            {"has_base_pose", k.basePose.has_value()},
            {"body_lines", lines},
            {"pins", pinNames(k.pins)},
            {"contacts", pinNames(k.contacts)},
            {"breakdown", k.breakdown},
            {"replaced_strokes", replacedStrokes(k)}};
}

nlohmann::ordered_json vec(std::initializer_list<double> values)
{
    return nlohmann::ordered_json(std::vector<double>(values));
}

/** The shot camera as the file stores it (project-format.md), flattened; null without one. */
nlohmann::ordered_json shotCameraSummary(const std::optional<ShotCamera> &shot)
{
    if (!shot)
        return nullptr;
    const Camera &c = shot->camera;
    return {{"eye", vec({c.eye.x(), c.eye.y(), c.eye.z()})},
            {"target", vec({c.target.x(), c.target.y(), c.target.z()})},
            {"up", vec({c.up.x(), c.up.y(), c.up.z()})},
            {"fov_deg", c.fovDeg},
            {"viewport", vec({shot->viewport.width, shot->viewport.height})}};
}

nlohmann::ordered_json summary(const Project &p)
{
    size_t strokes = 0;
    nlohmann::ordered_json keys = nlohmann::ordered_json::array();
    for (const Keyframe &k : p.keyframes) {
        strokes += k.strokes.size();
        keys.push_back(keyframeSummary(k));
    }
    return {{"format", "linea-project"}, {"version", kProjectFormatVersion},
            {"character", p.character},  {"fps", p.fps},
            {"length", p.length},        {"floor", p.floor},
            {"shot_camera", shotCameraSummary(p.shotCamera)},
            {"keyframe_count", p.keyframes.size()},
            {"stroke_count", strokes},   {"keyframes", keys}};
}

} // namespace

int runInfo(const std::vector<std::string> &argv)
{
    Args args({}, {});
    if (!args.parse(argv))
        return badInput(args.error());
    if (args.has("--help") || args.has("-h")) {
        std::cout << kUsage;
        return kExitOk;
    }
    if (args.positionals().size() != 1)
        return badInput("info needs exactly one project file (see linea-cli info --help)");
    const auto project = loadProject(args.positionals().front());
    if (!project)
        return badInput(project.message());
    std::cout << summary(*project).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
              << '\n';
    return kExitOk;
}

} // namespace linea::cli
