#include "util/childprocess.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define LINEA_SANITIZED_BUILD 1
#endif
#endif

namespace linea {

namespace {

void writeAll(int fd, const std::string &bytes)
{
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return; // the parent gave up on us (timeout): nothing left to tell
        done += static_cast<size_t>(n);
    }
}

[[noreturn]] void runChild(int fd, const std::function<std::string()> &job)
{
    // The parent's crash handlers (a test framework's, a crash reporter's) must not run here:
    // a crash of the job is the child's death, which the parent reports.
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGPIPE})
        std::signal(sig, SIG_DFL);
    std::string bytes;
    try {
        bytes = job();
    } catch (...) { // a throwing job is a failed job, as a crash is; exit code 3 says which
        ::_exit(3);
    }
    writeAll(fd, bytes);
    ::close(fd);
    ::_exit(0);
}

enum class Reading { Closed, TimedOut, Cancelled };

/** Reads until end of file, the deadline or the cancel flag, whichever comes first. */
Reading readUntilClosed(int fd, std::chrono::steady_clock::time_point deadline,
                        const std::atomic<bool> *cancel, std::string &out)
{
    char buffer[1 << 16];
    for (;;) {
        if (cancel && cancel->load())
            return Reading::Cancelled;
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0)
            return Reading::TimedOut;
        pollfd p{fd, POLLIN, 0};
        const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 50)));
        if (ready < 0 && errno != EINTR)
            return Reading::Closed; // cannot wait on the pipe: let waitpid tell what happened
        if (ready <= 0)
            continue;
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return Reading::Closed;
        out.append(buffer, static_cast<size_t>(n));
    }
}

int waitFor(pid_t pid)
{
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

std::string describeDeath(int status)
{
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        const char *name = sigdescr_np(sig);
        return "signal " + std::to_string(sig) + (name ? std::string(", ") + name : "");
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 3)
        return "an unexpected exception";
    return "exit code " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
           ": a memory error caught by a sanitizer, or out of memory";
}

} // namespace

ChildJobResult runInChildProcess(const std::function<std::string()> &job, const ChildJobOptions &options)
{
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        return {ChildOutcome::NotStarted, {}, std::strerror(errno)};
    const pid_t pid = ::fork();
    if (pid < 0) {
        const int error = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        return {ChildOutcome::NotStarted, {}, std::strerror(error)};
    }
    if (pid == 0) {
        ::close(fds[0]);
        runChild(fds[1], job);
    }
    ::close(fds[1]);
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<long long>(options.timeoutSeconds * 1000));
    std::string bytes;
    const Reading reading = readUntilClosed(fds[0], deadline, options.cancel, bytes);
    ::close(fds[0]);
    if (reading != Reading::Closed)
        ::kill(pid, SIGKILL);
    const int status = waitFor(pid);
    if (reading == Reading::Cancelled)
        return {ChildOutcome::Cancelled, {}, "cancelled"};
    if (reading == Reading::TimedOut) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%g s", options.timeoutSeconds);
        return {ChildOutcome::TimedOut, {}, seconds};
    }
#ifdef LINEA_SANITIZED_BUILD
    // A sanitizer's report in the child (its exit code 1) is a bug of ours or Assimp's that the
    // same code run in-process would have failed on: fail here too, or a sanitized test expecting
    // an error value would pass over it. Crash signals are the child's own (defaulted), not this.
    if (WIFEXITED(status) && WEXITSTATUS(status) == 1) {
        std::fprintf(stderr, "linea: a sanitizer reported an error in the child process (above)\n");
        std::abort();
    }
#endif
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return {ChildOutcome::Crashed, {}, describeDeath(status)};
    return {ChildOutcome::Finished, std::move(bytes), {}};
}

} // namespace linea
