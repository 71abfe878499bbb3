#include "clirunner.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>

using linea::test::runCli;
using nlohmann::json;

namespace {

const std::string kModels = LINEA_ASSIMP_MODELS;

json chains(const std::string &spec)
{
    const auto run = runCli({"chains", "--character", spec});
    INFO(run.err);
    REQUIRE(run.exitCode == 0);
    CHECK(run.err.empty());
    return json::parse(run.out);
}

std::vector<std::string> ids(const json &j)
{
    std::vector<std::string> out;
    for (const auto &line : j["body_lines"])
        out.push_back(line["id"]);
    return out;
}

const std::vector<std::string> kTen{"head-left_hand",       "head-right_hand",      "head-left_foot",
                                    "head-right_foot",      "left_hand-right_hand", "left_hand-left_foot",
                                    "left_hand-right_foot", "right_hand-left_foot", "right_hand-right_foot",
                                    "left_foot-right_foot"};

} // namespace

TEST_CASE("chains on the mannequin prints its extremities and ten body lines")
{
    const json j = chains("builtin:mannequin");
    CHECK(j["character"] == "builtin:mannequin");
    CHECK(j["humanoid"] == true);
    CHECK(j["extremities"] == json{{"root", "Hips"},
                                   {"head", "Head"},
                                   {"left_hand", "LeftHand"},
                                   {"right_hand", "RightHand"},
                                   {"left_foot", "LeftFoot"},
                                   {"right_foot", "RightFoot"}});
    CHECK(ids(j) == kTen);
    CHECK(j["body_lines"][2]["joints"] == json{"HeadTop_End", "Head", "Neck", "Spine1", "Spine", "Hips",
                                               "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase",
                                               "LeftToe_End"});
    // Its ends are end sites: no tips of their own, nothing riding (issue 26).
    CHECK(j["body_lines"][2]["tips"] == json::array({nullptr, nullptr}));
    CHECK(j["body_lines"][2]["riders"].empty());
}

TEST_CASE("chains on 01_01.bvh finds the CMU extremities")
{
    const json j = chains(kModels + "/BVH/01_01.bvh");
    CHECK(j["humanoid"] == true);
    CHECK(j["extremities"]["left_hand"] == "LeftHand");
    CHECK(j["extremities"]["right_foot"] == "RightFoot");
    CHECK(ids(j) == kTen);
    // The hand carries fingers and a thumb: its line ends at its own tip, the fingers ride.
    CHECK(j["body_lines"][4]["joints"].front() == "LeftHand");
    CHECK(j["body_lines"][4]["tips"][0]["joint"] == "LeftHand");
    const json riders = j["body_lines"][4]["riders"];
    CHECK(std::find(riders.begin(), riders.end(), "EndSite_LFingers") != riders.end());
}

TEST_CASE("chains on Boxing_Toes.bvh finds wrists and ankles")
{
    const json j = chains(kModels + "/BVH/Boxing_Toes.bvh");
    CHECK(j["humanoid"] == true);
    CHECK(j["extremities"]["head"] == "Head");
    CHECK(j["extremities"]["left_hand"] == "LeftWrist");
    CHECK(j["extremities"]["right_foot"] == "RightAnkle");
    CHECK(ids(j) == kTen);
}

TEST_CASE("chains on animation_with_skeleton.fbx prints leaf-to-leaf lines and no extremities")
{
    const json j = chains(kModels + "/FBX/animation_with_skeleton.fbx");
    CHECK(j["humanoid"] == false);
    CHECK_FALSE(j.contains("extremities"));
    CHECK(ids(j) == std::vector<std::string>{"Bone-Bone.006_end", "Bone.007-Bone.013_end"});
}

TEST_CASE("chains --help prints usage and exits 0")
{
    const auto run = runCli({"chains", "--help"});
    CHECK(run.exitCode == 0);
    CHECK(run.out.find("usage: linea-cli chains") != std::string::npos);
}

TEST_CASE("chains with bad input exits 2 with one error line and no output")
{
    for (const std::vector<std::string> &args :
         {std::vector<std::string>{"chains", "--character", "builtin:robot"},
          {"chains", "--character", "/no/such/rig.bvh"},
          {"chains", "--character", kModels + "/FBX/box.fbx"},
          {"chains"},
          {"chains", "--frobnicate"}}) {
        const auto run = runCli(args);
        INFO(args.back());
        CHECK(run.exitCode == 2);
        CHECK(run.out.empty());
        CHECK(run.err.rfind("error: ", 0) == 0);
        CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    }
    const auto run = runCli({"chains", "--character", "/no/such/rig.bvh"});
    CHECK(run.err.find("/no/such/rig.bvh") != std::string::npos);
}
