// linea-cli solve: replays every keyframe's stroke history and writes the solved project.
#include "cli/args.h"
#include "cli/commands.h"

#include "anim/projectcharacter.h"
#include "character/character.h"
#include "project/projectio.h"
#include "solve/strokehistory.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace linea::cli {

namespace {
const char *kUsage = R"(usage: linea-cli solve IN.linea -o OUT.linea [--trace]

Loads the project and its character, replays every keyframe's strokes in order (each starting
from the pose the previous one left), writes each stroke's result and each keyframe's base_pose
and pose, and saves OUT atomically. On bad input nothing is written and the exit code is 2.
  -o, --output OUT   where to write the solved project (required)
  --trace            print every solver iteration's energy on stderr
)";
} // namespace

int runSolve(const std::vector<std::string> &argv)
{
    Args args({"-o", "--output"}, {"--trace"});
    if (!args.parse(argv))
        return badInput(args.error());
    if (args.has("--help") || args.has("-h")) {
        std::cout << kUsage;
        return kExitOk;
    }
    if (args.positionals().size() != 1)
        return badInput("solve takes one input project (see --help)");
    const auto output = args.value("-o") ? args.value("-o") : args.value("--output");
    if (!output || output->empty())
        return badInput("solve needs -o OUT.linea (see --help)");
    const std::filesystem::path input = args.positionals()[0];

    auto project = loadProject(input);
    if (!project)
        return badInput(project.message());
    const std::filesystem::path baseDir = input.has_parent_path() ? input.parent_path() : std::filesystem::path(".");
    auto character = loadProjectCharacter(*project, baseDir);
    if (!character)
        return badInput(input.string() + ": " + character.message());

    ProgressFn progress;
    if (args.has("--trace"))
        progress = [](const SolveProgress &p) {
            if (p.done)
                std::fprintf(stderr, "frame %d stroke %d: %s%s energy %.6g (%d iterations, %d candidates)\n",
                             p.frame, p.stroke, p.done->result.bodyLine.c_str(),
                             p.done->result.reversed ? " reversed" : "", p.energy, p.done->iterations,
                             p.done->candidates);
            else
                std::fprintf(stderr, "frame %d stroke %d iteration %d energy %.6g\n", p.frame, p.stroke,
                             p.iteration, p.energy);
        };
    if (Status s = solveKeyframes(*project, *character, SolveOptions{}, progress); !s)
        return badInput(input.string() + ": " + s.message());
    if (Status s = saveProject(*project, *output); !s)
        return badInput(s.message());
    return kExitOk;
}

} // namespace linea::cli
