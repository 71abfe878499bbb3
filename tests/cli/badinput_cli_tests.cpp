// linea-cli solve and export writing into a missing folder, a read-only folder and a full disk:
// exit 2, one "error:" line naming the file and the reason, and the previous file left as it was
// (docs/robustness.md).
#include "clirunner.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
using linea::test::CliRun;
using linea::test::shellQuote;
using linea::test::slurp;

namespace {

const fs::path kExample = fs::path(LINEA_TEST_DATA_DIR) / "two_keyframes.linea";

struct Scratch {
    fs::path path;
    Scratch()
    {
        static int n = 0;
        path = fs::temp_directory_path() / ("linea_badcli_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
        fs::create_directories(path);
        fs::copy_file(kExample, path / "in.linea");
        ::chmod(path.c_str(), 0755);
    }
    ~Scratch()
    {
        ::chmod(path.c_str(), 0755);
        fs::remove_all(path);
    }
};

// Runs linea-cli through sh: `prefix` sets limits or changes user, and ends in exec.
CliRun runCliVia(const std::string &prefix, const std::vector<std::string> &args)
{
    const fs::path err = fs::temp_directory_path() / ("linea_badcli_err_" + std::to_string(::getpid()));
    std::string cmd = prefix + " " + shellQuote(LINEA_CLI);
    for (const auto &a : args)
        cmd += " " + shellQuote(a);
    cmd = "sh -c " + shellQuote(cmd) + " >/dev/null 2>" + shellQuote(err.string()) + " </dev/null";
    const int status = std::system(cmd.c_str());
    CliRun run;
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.err = slurp(err);
    fs::remove(err);
    return run;
}

// The commands that write a file: solve writes a project, export each format.
std::vector<std::vector<std::string>> writers(const fs::path &in, const fs::path &dir)
{
    return {{"solve", in.string(), "-o", (dir / "out.linea").string()},
            {"export", in.string(), "-o", (dir / "out.bvh").string()},
            {"export", in.string(), "-o", (dir / "out.fbx").string()},
            {"export", in.string(), "-o", (dir / "out.glb").string()}};
}

void checkRefused(const CliRun &run, const std::string &path, const std::string &reason)
{
    INFO(run.err);
    CHECK(run.exitCode == 2);
    CHECK(run.err.rfind("error: ", 0) == 0);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    CHECK(run.err.find(path) != std::string::npos);
    CHECK(run.err.find(reason) != std::string::npos);
}

} // namespace

TEST_CASE("linea-cli solve and export into a missing folder name it and write nothing", "[badinput]")
{
    Scratch s;
    for (const auto &args : writers(s.path / "in.linea", s.path / "no" / "such")) {
        INFO(args[0] << " " << args.back());
        checkRefused(runCliVia("exec", args), args.back(), "No such file or directory");
        CHECK_FALSE(fs::exists(s.path / "no"));
    }
}

TEST_CASE("linea-cli solve and export into a read-only folder keep the previous file", "[badinput]")
{
    Scratch s;
    // Permission bits do not stop root: as root, linea-cli runs as "nobody".
    const std::string asUser =
        ::geteuid() == 0 ? "exec setpriv --reuid=65534 --regid=65534 --clear-groups" : "exec";
    for (const auto &args : writers(s.path / "in.linea", s.path)) {
        INFO(args[0] << " " << args.back());
        std::ofstream(args.back(), std::ios::binary) << "the previous file";
        ::chmod(args.back().c_str(), 0644);
        ::chmod(s.path.c_str(), 0555);
        const CliRun run = runCliVia(asUser, args);
        ::chmod(s.path.c_str(), 0755);
        checkRefused(run, args.back(), "Permission denied");
        CHECK(slurp(args.back()) == "the previous file");
        fs::remove(args.back());
    }
}

TEST_CASE("linea-cli solve and export on a full disk (file-size limit) keep the previous file", "[badinput]")
{
    Scratch s;
    // SIGXFSZ ignored (inherited through exec) turns the limit into write() failing with EFBIG,
    // as a full disk fails with ENOSPC; ulimit -f counts 512-byte blocks in sh.
    const std::string fullDisk = "trap '' XFSZ; ulimit -f 1; exec";
    for (const auto &args : writers(s.path / "in.linea", s.path)) {
        INFO(args[0] << " " << args.back());
        std::ofstream(args.back(), std::ios::binary) << "the previous file";
        checkRefused(runCliVia(fullDisk, args), args.back(), "File too large");
        CHECK(slurp(args.back()) == "the previous file");
        std::vector<std::string> left;
        for (const auto &e : fs::directory_iterator(s.path))
            left.push_back(e.path().filename().string());
        std::sort(left.begin(), left.end());
        CHECK(left == std::vector<std::string>{"in.linea", args.back().substr(args.back().rfind('/') + 1)});
        fs::remove(args.back());
    }
}
