// linea-cli bench, motion section (issue 27, item 5): the motion figures of the shipped examples,
// the worst of each over every frame, with the floor on and off (`linea-cli check` per frame).
#include "cli/bench.h"

#include "anim/projectcharacter.h"
#include "eval/motioncheck.h"
#include "project/projectio.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace linea::cli {

namespace {

/** resources/examples: LINEA_EXAMPLES_DIR when set, else the source tree linea-cli was built from. */
std::filesystem::path examplesDir()
{
    if (const char *env = std::getenv("LINEA_EXAMPLES_DIR"))
        return env;
    return LINEA_EXAMPLES_DIR;
}

std::vector<std::filesystem::path> examples()
{
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto &entry : std::filesystem::directory_iterator(examplesDir(), ec))
        if (entry.path().extension() == ".linea")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

/** motion_<name>_floor_<on|off>_*: depth under the floor (% of the height), slide, flip, limits. */
void addFigures(const std::string &prefix, const Character &c, const MotionFigures &m,
                nlohmann::ordered_json &out)
{
    const MotionBars bars = motionBars(c, m);
    out[prefix + "depth_pct"] = c.height > 0 ? 100 * m.floorDepth.value / c.height : 0.0;
    if (bars.slideUnitless) // no unit in the file: a share of the height, as the bar is
        out[prefix + "slide_pct"] = c.height > 0 ? 100 * m.plantedSlide.value / c.height : 0.0;
    else
        out[prefix + "slide_cm"] = 100 * m.plantedSlide.value * c.metresPerUnit;
    out[prefix + "flip_deg"] = m.flip.value;
    out[prefix + "limit_deg"] = m.limitExcess.value;
    out[prefix + "pass"] = bars.pass();
}

} // namespace

void benchMotion(const BenchOptions &, nlohmann::ordered_json &out)
{
    const auto files = examples();
    out["motion_examples"] = files.size();
    for (const auto &file : files) {
        const std::string name = "motion_" + file.stem().string() + "_";
        auto project = loadProject(file);
        if (!project) {
            out[name + "error"] = project.message();
            continue;
        }
        auto character = loadProjectCharacter(*project, file.parent_path());
        if (!character) {
            out[name + "error"] = character.message();
            continue;
        }
        for (bool floor : {true, false}) {
            auto figures = checkMotion(*character, *project, floor);
            if (figures)
                addFigures(name + (floor ? "floor_on_" : "floor_off_"), *character, *figures, out);
            else
                out[name + "error"] = figures.message();
        }
    }
}

} // namespace linea::cli
