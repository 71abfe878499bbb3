// linea-cli check: the motion figures of a project (issue 27, item 5). The example's numbers are
// not asserted: it does not meet the bars yet (issue 27 lists its faults).
#include "clirunner.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using linea::test::runCli;

namespace {

const std::string kJump = LINEA_SOURCE_DIR "/resources/examples/jump.linea";

void checkFigureFields(const nlohmann::json &worst, bool percent)
{
    CHECK(worst["value"].is_number());
    CHECK(worst["value"].get<double>() >= 0);
    CHECK(worst.contains("pct") == percent);
    CHECK(worst["frame"].is_number_integer());
    CHECK((worst["joint"].is_string() || worst["joint"].is_null()));
}

} // namespace

TEST_CASE("check --json prints every frame of the example jump, the worst of each figure and the bars")
{
    for (const char *floor : {"on", "off"}) {
        const auto run = runCli({"check", kJump, "--json", "--floor", floor});
        INFO(floor << ": " << run.err);
        REQUIRE(run.exitCode == 0);
        CHECK(run.err.empty());
        const auto j = nlohmann::json::parse(run.out);
        CHECK(j["floor"] == (std::string(floor) == "on"));
        CHECK(j["character"] == "builtin:mannequin");
        CHECK(j["height"].get<double>() == Approx(1.75).epsilon(0.01));
        REQUIRE(j["frames"].size() == 41); // keys at 0 and 40
        for (size_t i = 0; i < j["frames"].size(); ++i) {
            const auto &f = j["frames"][i];
            CHECK(f["frame"] == int(i));
            for (const char *field : {"floor_depth", "floor_depth_pct", "planted_slide", "planted_slide_pct",
                                      "flip_deg", "limit_excess_deg"}) {
                INFO(field);
                REQUIRE(f[field].is_number());
                CHECK(f[field].get<double>() >= 0);
            }
            for (const char *joint : {"floor_joint", "slide_joint", "flip_joint", "limit_joint"})
                CHECK((f[joint].is_string() || f[joint].is_null()));
        }
        checkFigureFields(j["worst"]["floor_depth"], true);
        checkFigureFields(j["worst"]["planted_slide"], true);
        checkFigureFields(j["worst"]["flip_deg"], false);
        checkFigureFields(j["worst"]["limit_excess_deg"], false);
        for (const char *bar : {"floor_depth", "planted_slide", "flip_deg", "limit_excess_deg"}) {
            INFO(bar);
            CHECK(j["bars"][bar]["pass"].is_boolean());
            CHECK(j["bars"][bar]["tolerance"].get<double>() > 0);
        }
        CHECK(j["bars"]["planted_slide"]["tolerance"].get<double>() == Approx(0.005)); // 1 unit = 1 m
        CHECK(j["bars"]["pass"].is_boolean());
    }
}

TEST_CASE("check without --json prints a short summary, each figure with its bar")
{
    const auto run = runCli({"check", kJump});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    CHECK(run.out.find("floor on") != std::string::npos); // the project's own setting
    for (const char *figure : {"floor depth", "planted slide", "flip", "beyond limits", "bars:"})
        CHECK(run.out.find(figure) != std::string::npos);
}

TEST_CASE("check refuses a missing file, a bad --floor and a second file with exit code 2")
{
    for (const std::vector<std::string> &args :
         {std::vector<std::string>{"check", "/nonexistent/nothing.linea"},
          std::vector<std::string>{"check", kJump, "--floor", "maybe"},
          std::vector<std::string>{"check", kJump, kJump}, std::vector<std::string>{"check"}}) {
        const auto run = runCli(args);
        INFO(run.err);
        CHECK(run.exitCode == 2);
        CHECK(run.err.rfind("error: ", 0) == 0);
        CHECK(run.out.empty());
    }
}

TEST_CASE("bench --only motion prints the worst figures of every example, floor on and off, as check does",
          "[bench]")
{
    const auto run = runCli({"bench", "--only", "motion", "--json"});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    const auto j = nlohmann::json::parse(run.out);
    CHECK(j["motion_examples"].get<int>() >= 1);
    for (const char *floor : {"on", "off"}) {
        const std::string prefix = std::string("motion_jump_floor_") + floor + "_";
        INFO(prefix);
        for (const char *figure : {"depth_pct", "slide_cm", "flip_deg", "limit_deg"})
            REQUIRE(j[prefix + figure].is_number());
        CHECK(j[prefix + "pass"].is_boolean());
        const auto check = nlohmann::json::parse(runCli({"check", kJump, "--json", "--floor", floor}).out);
        CHECK(j[prefix + "depth_pct"].get<double>() ==
              Approx(check["worst"]["floor_depth"]["pct"].get<double>()));
        CHECK(j[prefix + "slide_cm"].get<double>() ==
              Approx(100 * check["worst"]["planted_slide"]["value"].get<double>()));
        CHECK(j[prefix + "flip_deg"].get<double>() ==
              Approx(check["worst"]["flip_deg"]["value"].get<double>()));
        CHECK(j[prefix + "limit_deg"].get<double>() ==
              Approx(check["worst"]["limit_excess_deg"]["value"].get<double>()));
        CHECK(j[prefix + "pass"] == check["bars"]["pass"]);
    }
}
