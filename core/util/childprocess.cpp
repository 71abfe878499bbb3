#include "util/childprocess.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define LINEA_SANITIZED_BUILD 1
#endif
#endif

namespace linea {

namespace {

/** posix_spawn's attributes and file actions, released on every path out. */
class SpawnSetup
{
public:
    SpawnSetup(int outputFd)
    {
        posix_spawnattr_init(&mAttr);
        posix_spawn_file_actions_init(&mActions);
        // Signals at their defaults, none blocked: an ignored SIGPIPE or SIGXFSZ of ours (a
        // test's, a shell's) must not change how the child ends.
        sigset_t all, none;
        sigfillset(&all);
        sigemptyset(&none);
        posix_spawnattr_setsigdefault(&mAttr, &all);
        posix_spawnattr_setsigmask(&mAttr, &none);
        posix_spawnattr_setflags(&mAttr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
        posix_spawn_file_actions_addopen(&mActions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_adddup2(&mActions, outputFd, STDOUT_FILENO);
        // Nothing else of ours stays open there (an X connection, a half-written save).
        posix_spawn_file_actions_addclosefrom_np(&mActions, STDERR_FILENO + 1);
    }
    ~SpawnSetup()
    {
        posix_spawn_file_actions_destroy(&mActions);
        posix_spawnattr_destroy(&mAttr);
    }
    SpawnSetup(const SpawnSetup &) = delete;
    SpawnSetup &operator=(const SpawnSetup &) = delete;

    const posix_spawnattr_t *attr() const { return &mAttr; }
    const posix_spawn_file_actions_t *actions() const { return &mActions; }

private:
    posix_spawnattr_t mAttr;
    posix_spawn_file_actions_t mActions;
};

enum class Reading { Closed, TimedOut, Cancelled, TooLong };

/** Reads until end of file, the deadline, the cancel flag or the size limit, whichever comes first. */
Reading readUntilClosed(int fd, std::chrono::steady_clock::time_point deadline, const ChildJobOptions &options,
                        std::string &out)
{
    char buffer[1 << 16];
    for (;;) {
        if (options.cancel && options.cancel->load())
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
        if (out.size() + static_cast<size_t>(n) > options.maxOutputBytes)
            return Reading::TooLong;
        out.append(buffer, static_cast<size_t>(n));
    }
}

int waitFor(pid_t pid, rusage &usage)
{
    int status = 0;
    while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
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
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 3)
        return "an unexpected exception";
    return "exit code " + std::to_string(code);
}

std::string seconds(double s)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g s", s);
    return text;
}

} // namespace

ChildJobResult runChildProgram(const std::filesystem::path &program, const std::vector<std::string> &args,
                               const ChildJobOptions &options)
{
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        return {ChildOutcome::NotStarted, {}, std::strerror(errno)};
    std::vector<std::string> words{program.string()};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char *> argv;
    for (std::string &w : words)
        argv.push_back(w.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    int error = 0;
    {
        const SpawnSetup setup(fds[1]);
        error = ::posix_spawn(&pid, words[0].c_str(), setup.actions(), setup.attr(), argv.data(), environ);
    }
    ::close(fds[1]);
    if (error != 0) {
        ::close(fds[0]);
        return {ChildOutcome::NotStarted, {}, program.string() + ": " + std::strerror(error)};
    }
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(static_cast<long long>(options.timeoutSeconds * 1000));
    ChildJobResult result;
    const Reading reading = readUntilClosed(fds[0], deadline, options, result.bytes);
    ::close(fds[0]);
    if (reading != Reading::Closed)
        ::kill(pid, SIGKILL);
    rusage usage{};
    const int status = waitFor(pid, usage);
    result.peakMemoryMb = usage.ru_maxrss / 1024.0;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (reading != Reading::Closed)
        result.bytes.clear();
    switch (reading) {
    case Reading::Cancelled:
        result.outcome = ChildOutcome::Cancelled;
        result.detail = "cancelled";
        return result;
    case Reading::TimedOut:
        result.outcome = ChildOutcome::TimedOut;
        result.detail = seconds(options.timeoutSeconds);
        return result;
    case Reading::TooLong:
        result.outcome = ChildOutcome::Crashed;
        result.detail = "more than " + std::to_string(options.maxOutputBytes >> 20) + " MB of output";
        return result;
    case Reading::Closed: break;
    }
#ifdef LINEA_SANITIZED_BUILD
    // A sanitizer's report in the child (its exit code 1; the child is built as we are) is a bug
    // of ours or Assimp's that the same code run in-process would have failed on: fail here too,
    // or a sanitized test expecting an error value would pass over it.
    if (WIFEXITED(status) && WEXITSTATUS(status) == 1) {
        std::fprintf(stderr, "linea: a sanitizer reported an error in %s (above)\n", program.c_str());
        std::abort();
    }
#endif
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        result.outcome = ChildOutcome::Crashed;
        result.detail = describeDeath(status);
        result.bytes.clear();
        return result;
    }
    result.outcome = ChildOutcome::Finished;
    return result;
}

std::filesystem::path runningExecutable()
{
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path() : self;
}

std::filesystem::path runningExecutableDir()
{
    return runningExecutable().parent_path();
}

} // namespace linea
