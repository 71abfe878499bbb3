// linea-cli bench: prints the performance figures the issues set targets for (medians).
#include "cli/args.h"
#include "cli/bench.h"
#include "cli/commands.h"

#include <iostream>

namespace linea::cli {

namespace {
const char *kUsage = R"(usage: linea-cli bench [--json] [--quick] [--cases N] [--only SECTION] [--verbose]

Measures the solver, curve fitting, pose sampling, exporters and a 2,000-keyframe project on
generated data and prints median figures, and the motion figures of the shipped examples.
--json prints one JSON object; otherwise one "name: value" line each.
  --cases N   strokes (or samples) per figure, default 200
  --quick     fewer repetitions (a smoke run, not for quoting)
  --only S    one section: solver, accuracy, rigs, animation, project or motion
              (rigs: the accuracy figures per rig of the zoo, with Blender's Rigify
              metarigs from the folder LINEA_RIGZOO_DIR names, when set;
              motion: the worst of linea-cli check's figures per example, floor on
              and off, for the .linea files of LINEA_EXAMPLES_DIR, else of the
              source tree's resources/examples)
  --verbose   per-rig accuracy figures on stderr
)";
} // namespace

int runBench(const std::vector<std::string> &argv)
{
    Args args({"--cases", "--only"}, {"--json", "--quick", "--verbose", "--project-figures"});
    if (!args.parse(argv))
        return badInput(args.error());
    if (args.has("--help") || args.has("-h")) {
        std::cout << kUsage;
        return kExitOk;
    }
    if (!args.positionals().empty())
        return badInput("bench takes no positional arguments (see --help)");
    BenchOptions options;
    options.quick = args.has("--quick");
    options.verbose = args.has("--verbose");
    const std::string only = args.value("--only").value_or("");
    if (!only.empty() && only != "solver" && only != "accuracy" && only != "rigs" && only != "animation" &&
        only != "project" && only != "motion")
        return badInput("--only takes solver, accuracy, rigs, animation, project or motion");
    if (auto cases = args.value("--cases")) {
        try {
            options.cases = std::stoi(*cases);
        } catch (...) {
            options.cases = 0;
        }
        if (options.cases < 1 || options.cases > 100000)
            return badInput("--cases must be a whole number between 1 and 100000");
    }
    if (args.has("--project-figures")) { // benchProject's measuring process (not in --help)
        printProjectFigures(options);
        return kExitOk;
    }
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    auto wanted = [&](const char *section) { return only.empty() || only == section; };
    if (wanted("solver"))
        benchSolver(options, out);
    if (wanted("accuracy"))
        benchAccuracy(options, out);
    if (wanted("rigs"))
        benchRigs(options, out);
    if (wanted("animation"))
        benchAnimation(options, out);
    if (wanted("project"))
        benchProject(options, out);
    if (wanted("motion"))
        benchMotion(options, out);
    if (args.has("--json")) {
        std::cout << out.dump(2) << '\n';
    } else {
        for (const auto &[key, value] : out.items())
            std::cout << key << ": " << value.dump() << '\n';
    }
    return kExitOk;
}

} // namespace linea::cli
