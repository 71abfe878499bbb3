// linea-import: reads one rig file with Assimp and writes what it holds to standard output in
// Linea's own form (core/character/characterwire.h). Linea and linea-cli start it for every
// character import (core/character/importprocess.h), so that when Assimp crashes or hangs on a
// damaged file only this process ends, and the app reports an error with the user's work intact.
#include "character/importprocess.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include <pthread.h>
#include <sys/resource.h>
#include <unistd.h>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LINEA_ASAN 1
#endif
#endif

namespace {

constexpr const char *kUsage =
    "usage: linea-import [--] RIGFILE\n\n"
    "Reads a rig (BVH, FBX, glTF/GLB, Collada, .x) with Assimp and writes it to standard output\n"
    "in Linea's internal binary form. Linea runs it for each import; it is not meant to be run by hand.\n";

bool writeAll(const std::string &bytes)
{
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(STDOUT_FILENO, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false; // the app stopped reading (a cancel, a timeout): nothing left to tell
        done += static_cast<size_t>(n);
    }
    return true;
}

// A rig that makes Assimp allocate without end fails here (bad_alloc, reported as an error)
// instead of pushing the machine into swap. AddressSanitizer reserves terabytes of shadow
// address space, so sanitizer builds go without.
void limitMemory()
{
#ifndef LINEA_ASAN
    const rlimit limit{linea::kImportMemoryLimitBytes, linea::kImportMemoryLimitBytes};
    ::setrlimit(RLIMIT_AS, &limit);
#endif
}

struct Job {
    const char *path;
    bool written = false;
    bool failed = false;
};

void *runJob(void *arg)
{
    Job &job = *static_cast<Job *>(arg);
    try {
        job.written = writeAll(linea::importRigForPipe(job.path));
    } catch (const std::exception &) { // out of memory while encoding: a failed import, as a crash is
        job.failed = true;
    }
    return nullptr;
}

// Assimp's readers and its scene's destructor recurse once per level of the node tree: on the
// main thread's 8 MB a file of 100,000 nested joints overflowed the stack. On this one such a
// file is read, then refused with a message (sceneSkeleton's nesting check). Only the pages used
// are ever touched.
constexpr size_t kStackBytes = size_t(512) << 20;

bool runWithLargeStack(Job &job)
{
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, kStackBytes);
    pthread_t thread;
    const bool started = pthread_create(&thread, &attr, runJob, &job) == 0;
    pthread_attr_destroy(&attr);
    if (!started)
        runJob(&job); // no thread (out of memory): try on this stack
    else
        pthread_join(thread, nullptr);
    return !job.failed;
}

} // namespace

int main(int argc, char **argv)
{
    int first = 1;
    if (argc > 1 && std::strcmp(argv[1], "--") == 0)
        first = 2;
    else if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    if (argc != first + 1 || (first == 1 && argv[1][0] == '-')) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    limitMemory();
    Job job{argv[first]};
    if (!runWithLargeStack(job))
        ::_exit(3);
    // _exit, not return: no leak check at exit in sanitizer builds (Assimp leaks on malformed
    // input, in a library we cannot fix; our conversion code is leak-checked in-process by the
    // sanitized tests and fuzz_import) and no static destructors of Assimp's to run.
    ::_exit(job.written ? 0 : 4);
}
