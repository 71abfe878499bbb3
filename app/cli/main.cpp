// linea-cli: headless front end to core (chains, info, solve, export, check, bench).
#include "cli/commands.h"

#include <exception>
#include <iostream>
#include <string>
#include <vector>

using namespace linea::cli;

namespace {

const Command kCommands[] = {
    {"chains", "print a character's extremities and body lines as JSON", runChains},
    {"info", "print a JSON summary of a .linea project", runInfo},
    {"solve", "replay every keyframe's strokes and write the solved project", runSolve},
    {"export", "sample the sequence and write BVH, FBX or glTF", runExport},
    {"check", "per-frame motion figures: depth under the floor, planted-foot slide, flips", runCheck},
    {"bench", "measure solver, sampling and export speed", runBench},
};

void printUsage(std::ostream &out)
{
    out << "usage: linea-cli COMMAND [OPTIONS]\n\nCommands:\n";
    for (const Command &c : kCommands)
        out << "  " << c.name << std::string(10 - std::string(c.name).size(), ' ') << c.summary << '\n';
    out << "\nRun 'linea-cli COMMAND --help' for a command's options.\n";
}

} // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        printUsage(std::cerr);
        return kExitBadInput;
    }
    const std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        printUsage(std::cout);
        return kExitOk;
    }
    const std::vector<std::string> args(argv + 2, argv + argc);
    for (const Command &c : kCommands) {
        if (name != c.name)
            continue;
        try {
            return c.run(args);
        } catch (const std::exception &e) {
            std::cerr << "error: internal failure: " << e.what() << '\n';
            return kExitInternal;
        }
    }
    return badInput("unknown command '" + name + "' (see linea-cli --help)");
}
