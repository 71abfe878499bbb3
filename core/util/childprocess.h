#pragma once
// util/: running a job that may crash (a third-party parser) in a forked child process.

#include <atomic>
#include <functional>
#include <string>

namespace linea {

struct ChildJobOptions {
    /// Wall-clock limit; past it the child is killed and the call returns an error.
    double timeoutSeconds = 120.0;
    /// Polled about every 50 ms while the child runs; set, the child is killed ("was cancelled").
    const std::atomic<bool> *cancel = nullptr;
};

enum class ChildOutcome {
    Finished,   ///< the job returned; `bytes` holds what it produced
    NotStarted, ///< no pipe or no fork (out of processes or memory)
    Crashed,    ///< killed by a signal, a sanitizer's exit, out of memory, or the job threw
    TimedOut,   ///< still running at the time limit; killed
    Cancelled,  ///< the cancel flag was set; killed
};

struct ChildJobResult {
    ChildOutcome outcome = ChildOutcome::NotStarted;
    std::string bytes;  ///< the job's output (Finished only)
    std::string detail; ///< how it ended otherwise: "signal 11, Segmentation fault", "120 s", ...
};

/**
 * Runs `job` in a forked child and returns the bytes it produced. If the child dies (a signal,
 * a sanitizer's exit, a timeout, a cancel) the caller gets the outcome and a detail, never the
 * crash: the calling process and its documents are untouched. The child only runs `job`, writes
 * its result to a pipe and leaves with _exit, so no atexit handler or stdio buffer of the parent
 * runs twice. POSIX only (fork, pipe, poll).
 */
ChildJobResult runInChildProcess(const std::function<std::string()> &job,
                                 const ChildJobOptions &options = {});

} // namespace linea
