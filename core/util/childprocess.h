#pragma once
// util/: running a job that may crash (a third-party parser) in a forked child process.

#include "util/expected.h"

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

/**
 * Runs `job` in a forked child and returns the bytes it produced. If the child dies (a signal,
 * a sanitizer's exit, a timeout) the caller gets an error saying how ("crashed (signal 11, Segmentation fault)"), never the crash:
 * the calling process and its documents are untouched. The child only runs `job`, writes its
 * result to a pipe and leaves with _exit, so no atexit handler or stdio buffer of the parent runs
 * twice. POSIX only (fork, pipe, poll).
 */
Expected<std::string> runInChildProcess(const std::function<std::string()> &job,
                                        const ChildJobOptions &options = {});

} // namespace linea
