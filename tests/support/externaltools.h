#pragma once
// Finds and runs the independent readers the exporters are checked against (Blender, python3).

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sys/wait.h>
#include <unistd.h>
#include <string>
#include <vector>

namespace linea::test {

inline std::optional<std::filesystem::path> findProgram(const std::string &name)
{
    const char *path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/bin:/bin";
    size_t start = 0;
    while (start <= dirs.size()) {
        const size_t end = dirs.find(':', start);
        const std::filesystem::path candidate =
            std::filesystem::path(dirs.substr(start, end == std::string::npos ? std::string::npos : end - start)) /
            name;
        std::error_code ec;
        if (std::filesystem::is_regular_file(candidate, ec))
            return candidate;
        if (end == std::string::npos)
            break;
        start = end + 1;
    }
    return std::nullopt;
}

struct ToolRun {
    int exitCode = -1;
    std::string output; ///< stdout and stderr together
};

inline ToolRun runTool(const std::vector<std::string> &argv)
{
    std::string cmd;
    for (const auto &a : argv) {
        std::string q = "'";
        for (char c : a)
            q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
        cmd += q + "' ";
    }
    // ctest runs test processes in parallel: the log name must be unique across processes.
    static int counter = 0;
    const auto out = std::filesystem::temp_directory_path() /
                     ("linea_tool_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".log");
    cmd += "> '" + out.string() + "' 2>&1 </dev/null";
    const int status = std::system(cmd.c_str());
    ToolRun run;
    run.exitCode = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
    FILE *f = std::fopen(out.c_str(), "rb");
    if (f) {
        char buf[4096];
        size_t n;
        while ((n = std::fread(buf, 1, sizeof buf, f)) > 0)
            run.output.append(buf, n);
        std::fclose(f);
    }
    std::filesystem::remove(out);
    return run;
}

/** Runs a Blender check script headless: blender -b --factory-startup -P script -- args. */
inline ToolRun runBlenderScript(const std::filesystem::path &blender, const std::string &script,
                                const std::vector<std::string> &args)
{
    std::vector<std::string> argv{blender.string(), "-b", "--factory-startup", "--python-exit-code", "1",
                                  "-P", script, "--"};
    argv.insert(argv.end(), args.begin(), args.end());
    return runTool(argv);
}

} // namespace linea::test
