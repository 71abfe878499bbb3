#pragma once
// util/: running a helper program that may crash (linea-import, which runs Assimp) and reading
// what it writes to its standard output.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace linea {

struct ChildJobOptions {
    /// Wall-clock limit; past it the child is killed and the call returns an error.
    double timeoutSeconds = 120.0;
    /// Polled about every 50 ms while the child runs; set, the child is killed ("was cancelled").
    const std::atomic<bool> *cancel = nullptr;
    /// More output than this kills the child (Crashed): this process's memory stays bounded.
    std::size_t maxOutputBytes = std::size_t(1) << 30;
};

enum class ChildOutcome {
    Finished,   ///< the program exited with status 0; `bytes` holds what it wrote
    NotStarted, ///< no pipe, no such program, or no process (out of processes or memory)
    Crashed,    ///< killed by a signal, a sanitizer's exit, out of memory, any other exit status
    TimedOut,   ///< still running at the time limit; killed
    Cancelled,  ///< the cancel flag was set; killed
};

struct ChildJobResult {
    ChildOutcome outcome = ChildOutcome::NotStarted;
    std::string bytes;  ///< the program's standard output (Finished only)
    std::string detail; ///< how it ended otherwise: "signal 11, Segmentation fault", "120 s", ...
    int exitCode = -1;  ///< its exit status when it exited
    double peakMemoryMb = 0; ///< its peak resident memory
};

/**
 * Starts `program` with `args` (posix_spawn: the child runs nothing of this process's code, so a
 * lock another thread of ours held cannot deadlock it, as it could in a forked copy), reads its
 * standard output until it exits, and returns that. Its standard input is /dev/null, its
 * standard error this process's; no other descriptor of ours is open in it, and signals start
 * at their defaults. If it dies (a signal, a sanitizer's exit, a timeout, a cancel) the caller
 * gets the outcome and a detail, never the crash: this process and its documents are untouched.
 */
ChildJobResult runChildProgram(const std::filesystem::path &program, const std::vector<std::string> &args,
                               const ChildJobOptions &options = {});

/** The running executable (/proc/self/exe); empty if it cannot be read. */
std::filesystem::path runningExecutable();
/** Its folder. */
std::filesystem::path runningExecutableDir();

} // namespace linea
