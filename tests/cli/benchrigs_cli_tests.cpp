// linea-cli bench --only rigs (issue 26): every accuracy figure per rig of the zoo, and the worst rig's.
#include "clirunner.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>

using linea::test::runCli;

TEST_CASE("bench --only rigs prints the figures of every rig of the zoo and its worst rig", "[bench]")
{
    const auto run = runCli({"bench", "--only", "rigs", "--quick", "--json"});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    const auto j = nlohmann::json::parse(run.out);
    REQUIRE(j.contains("rigs"));
    // The mannequin and the 20 generated rigs at least (the mocap and Blender rigs when present).
    CHECK(j["rigs"].size() >= 21);
    CHECK(j["rigs"].contains("mannequin"));
    int heldOut = 0;
    for (const auto &[name, rig] : j["rigs"].items()) {
        INFO(name);
        for (const char *key :
             {"joints", "err_median", "err_p90", "tangent_excess", "detail_err", "auto_right",
              "worse_than_rest", "solve_fixed_ms", "solve_auto_ms", "ref_err_median", "ref_err_p90"})
            CHECK(rig.contains(key));
        heldOut += rig["held_out"].get<bool>() ? 1 : 0;
    }
    CHECK(heldOut >= 8);
    for (const char *figure : {"err_median", "err_p90", "tangent_excess", "detail_err", "auto_right",
                               "worse_than_rest", "solve_fixed_ms", "solve_auto_ms"}) {
        INFO(figure);
        for (const std::string set : {"acc_worst_", "acc_tuned_worst_", "acc_heldout_worst_"}) {
            CHECK(j.contains(set + figure));
            CHECK(j[set + figure + "_rig"].is_string());
        }
    }
    // The worst rig's median is the largest of the rigs' medians.
    double largest = 0;
    for (const auto &[name, rig] : j["rigs"].items())
        largest = std::max(largest, rig["err_median"].get<double>());
    CHECK(j["acc_worst_err_median"].get<double>() == Approx(largest));
    CHECK(j.contains("acc_detail_err"));
}

TEST_CASE("bench --only takes the rigs section by name and names it in its error", "[bench]")
{
    const auto run = runCli({"bench", "--only", "zoo"});
    CHECK(run.exitCode == 2);
    CHECK(run.err.find("rigs") != std::string::npos);
}
