#pragma once

#include <iostream>
#include <string>
#include <vector>

namespace linea::cli {

/** Exit codes of every linea-cli command. */
enum ExitCode { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2 };

/** Prints "error: <message>" as one line on stderr and returns kExitBadInput. */
inline int badInput(const std::string &message)
{
    std::cerr << "error: " << message << '\n';
    return kExitBadInput;
}

struct Command {
    const char *name;
    const char *summary;
    int (*run)(const std::vector<std::string> &args);
};

int runChains(const std::vector<std::string> &args);
int runInfo(const std::vector<std::string> &args);
int runSolve(const std::vector<std::string> &args);
int runExport(const std::vector<std::string> &args);
int runBench(const std::vector<std::string> &args);
int runCheck(const std::vector<std::string> &args);

} // namespace linea::cli
