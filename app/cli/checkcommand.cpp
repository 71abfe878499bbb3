// linea-cli check: the motion figures of a project's playback, frame by frame (issue 27, item 5).
#include "cli/args.h"
#include "cli/commands.h"

#include "anim/projectcharacter.h"
#include "eval/motioncheck.h"
#include "project/projectio.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace linea::cli {

namespace {

constexpr const char *kUsage = R"(usage: linea-cli check FILE.linea [--floor on|off] [--json]

Samples the project as playback and every export do, at every frame from the first key to the
last, and measures what no animator would ship. Per frame, the worst joint of each figure:
  floor_depth       how far a joint is under the lowest it may go (a foot joint its standing
                    height, any other the floor), in the character's units and % of its height
  planted_slide     how far a planted joint (the foot lock's) is from where it was at the
                    first frame it was planted
  flip_deg          the largest turn of a joint in one frame beyond the keys' own blend over it
  limit_excess_deg  how far a knee, elbow or ankle is beyond its anatomical range (humanoids)
Bars: no joint under the floor (1e-4 of the height), planted joints within 0.5 cm, no flip
beyond 2 degrees, no joint beyond its limits.
  --floor on|off  keep feet on the floor between keys or not, in place of the project's setting
  --json          one JSON object: "frames", "worst" and "bars"

Exit status: 0 whether the bars pass or not (it is a report), 2 when the file is missing, is not
a valid project or its character cannot be loaded (one line "error: <message>" on stderr).
)";

using Json = nlohmann::ordered_json;

Json jointName(const Character &c, int joint)
{
    return joint >= 0 ? Json(c.skeleton.names[static_cast<size_t>(joint)]) : Json();
}

double percent(const Character &c, double value)
{
    return c.height > 0 ? 100 * value / c.height : 0;
}

Json frameJson(const Character &c, const MotionFrame &f)
{
    return {{"frame", f.frame},
            {"floor_depth", f.floorDepth},
            {"floor_depth_pct", percent(c, f.floorDepth)},
            {"floor_joint", jointName(c, f.floorJoint)},
            {"planted_slide", f.plantedSlide},
            {"planted_slide_pct", percent(c, f.plantedSlide)},
            {"slide_joint", jointName(c, f.slideJoint)},
            {"flip_deg", f.flipDeg},
            {"flip_joint", jointName(c, f.flipJoint)},
            {"limit_excess_deg", f.limitExcessDeg},
            {"limit_joint", jointName(c, f.limitJoint)}};
}

Json worstJson(const Character &c, const MotionWorst &w, bool withPercent)
{
    Json out{{"value", w.value}};
    if (withPercent)
        out["pct"] = percent(c, w.value);
    out["frame"] = w.frame;
    out["joint"] = jointName(c, w.joint);
    return out;
}

std::string slideBarText(const MotionBars &bars)
{
    char text[160];
    if (bars.slideUnitless)
        std::snprintf(
            text, sizeof text,
            "0.5 cm of a 1.75 m character: 0.29 %% of the height (%.4g units; the rig's file gives no unit)",
            bars.slideTolerance);
    else
        std::snprintf(text, sizeof text, "0.5 cm (%.4g units)", bars.slideTolerance);
    return text;
}

Json report(const Character &c, const MotionFigures &m, const MotionBars &bars, bool floor)
{
    Json frames = Json::array();
    for (const MotionFrame &f : m.frames)
        frames.push_back(frameJson(c, f));
    Json worst{{"floor_depth", worstJson(c, m.floorDepth, true)},
               {"planted_slide", worstJson(c, m.plantedSlide, true)},
               {"flip_deg", worstJson(c, m.flip, false)},
               {"limit_excess_deg", worstJson(c, m.limitExcess, false)}};
    Json barsJson{
        {"floor_depth", {{"pass", bars.floorPass}, {"tolerance", bars.floorTolerance}}},
        {"planted_slide",
         {{"pass", bars.slidePass}, {"tolerance", bars.slideTolerance}, {"note", slideBarText(bars)}}},
        {"flip_deg", {{"pass", bars.flipPass}, {"tolerance", bars.flipSlackDeg}}},
        {"limit_excess_deg", {{"pass", bars.limitPass}, {"tolerance", bars.limitToleranceDeg}}},
        {"pass", bars.pass()}};
    return {{"character", c.spec}, {"height", c.height}, {"metres_per_unit", c.metresPerUnit},
            {"floor", floor},      {"frames", frames},   {"worst", worst},
            {"bars", barsJson}};
}

void printSummary(const std::string &file, const Character &c, const MotionFigures &m, const MotionBars &bars,
                  bool floor)
{
    const int first = m.frames.empty() ? 0 : m.frames.front().frame;
    const int last = m.frames.empty() ? 0 : m.frames.back().frame;
    std::printf("%s: frames %d-%d, floor %s, height %.4g\n", file.c_str(), first, last, floor ? "on" : "off",
                c.height);
    auto line = [&](const char *name, const MotionWorst &w, const char *unit, bool pct, bool pass,
                    const std::string &bar) {
        std::printf("  %-14s %.4g%s", name, w.value, unit);
        if (pct)
            std::printf(" (%.3g %% of the height)", percent(c, w.value));
        if (w.joint >= 0)
            std::printf(" at frame %d, %s", w.frame, c.skeleton.names[static_cast<size_t>(w.joint)].c_str());
        std::printf("  %s (bar %s)\n", pass ? "pass" : "FAIL", bar.c_str());
    };
    char floorBar[64], flipBar[32];
    std::snprintf(floorBar, sizeof floorBar, "%.3g units", bars.floorTolerance);
    std::snprintf(flipBar, sizeof flipBar, "%.3g deg", bars.flipSlackDeg);
    line("floor depth", m.floorDepth, "", true, bars.floorPass, floorBar);
    line("planted slide", m.plantedSlide, "", true, bars.slidePass, slideBarText(bars));
    line("flip", m.flip, " deg", false, bars.flipPass, flipBar);
    line("beyond limits", m.limitExcess, " deg", false, bars.limitPass, "0 deg");
    std::printf("  bars: %s\n", bars.pass() ? "all pass" : "some fail");
}

} // namespace

int runCheck(const std::vector<std::string> &argv)
{
    Args args({"--floor"}, {"--json"});
    if (!args.parse(argv))
        return badInput(args.error());
    if (args.has("--help") || args.has("-h")) {
        std::cout << kUsage;
        return kExitOk;
    }
    if (args.positionals().size() != 1)
        return badInput("check needs exactly one project file (see linea-cli check --help)");
    std::optional<bool> floor;
    if (auto value = args.value("--floor")) {
        if (*value != "on" && *value != "off")
            return badInput("--floor takes on or off, not '" + *value + "'");
        floor = *value == "on";
    }
    const std::filesystem::path input = args.positionals().front();
    const auto project = loadProject(input);
    if (!project)
        return badInput(project.message());
    const std::filesystem::path baseDir =
        input.has_parent_path() ? input.parent_path() : std::filesystem::path(".");
    const auto character = loadProjectCharacter(*project, baseDir);
    if (!character)
        return badInput(input.string() + ": " + character.message());
    const auto figures = checkMotion(*character, *project, floor);
    if (!figures)
        return badInput(input.string() + ": " + figures.message());
    const MotionBars bars = motionBars(*character, *figures);
    const bool floorOn = floor.value_or(project->floor);
    if (args.has("--json"))
        std::cout
            << report(*character, *figures, bars, floorOn).dump(2, ' ', false, Json::error_handler_t::replace)
            << '\n';
    else
        printSummary(input.filename().string(), *character, *figures, bars, floorOn);
    return kExitOk;
}

} // namespace linea::cli
