#include "clirunner.h"

#include <catch2/catch.hpp>

using linea::test::runCli;

TEST_CASE("linea-cli without a command prints usage and exits 2")
{
    const auto run = runCli({});
    CHECK(run.exitCode == 2);
    CHECK(run.err.find("usage: linea-cli") != std::string::npos);
}

TEST_CASE("linea-cli --help lists every command and exits 0")
{
    const auto run = runCli({"--help"});
    CHECK(run.exitCode == 0);
    for (const char *cmd : {"chains", "info", "solve", "export", "check", "bench"})
        CHECK(run.out.find(cmd) != std::string::npos);
}

TEST_CASE("an unknown command is one error line and exit 2")
{
    const auto run = runCli({"frobnicate"});
    CHECK(run.exitCode == 2);
    CHECK(run.err.rfind("error: ", 0) == 0);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
}
