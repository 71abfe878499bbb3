#include "character/character.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace linea;

namespace {

std::vector<std::string> names(const Skeleton &s, const std::vector<int> &joints)
{
    std::vector<std::string> out;
    for (int j : joints)
        out.push_back(s.names[j]);
    return out;
}

bool isParentChildPath(const Skeleton &s, const std::vector<int> &path)
{
    for (size_t i = 0; i + 1 < path.size(); ++i)
        if (s.parents[path[i]] != path[i + 1] && s.parents[path[i + 1]] != path[i])
            return false;
    return true;
}

/** The line starts with the extremity's own bones: from its tip up to the extremity joint. */
bool startsWithOwnBones(const Skeleton &s, const std::vector<int> &line, int extremity)
{
    const std::vector<int> own = jointPath(s, extremityTip(s, extremity), extremity);
    return own.size() >= 2 && line.size() > own.size() && std::equal(own.begin(), own.end(), line.begin());
}

/** A quadruped: hind legs and a tail on the pelvis, front legs and a neck on the chest. */
Skeleton quadruped()
{
    Skeleton s;
    const int pelvis = s.addJoint("pelvis", -1, {0, 0.7, 0});
    s.addJoint("hindL", s.addJoint("thighL", pelvis, {0.1, 0, 0}), {0, -0.7, 0});
    s.addJoint("hindR", s.addJoint("thighR", pelvis, {-0.1, 0, 0}), {0, -0.7, 0});
    s.addJoint("tailTip", s.addJoint("tail", pelvis, {0, 0, -0.3}), {0, 0, -0.3});
    const int chest = s.addJoint("chest", pelvis, {0, 0, 0.8});
    s.addJoint("frontL", chest, {0.1, -0.7, 0});
    s.addJoint("frontR", chest, {-0.1, -0.7, 0});
    s.addJoint("head", chest, {0, 0.3, 0.2});
    return s;
}

} // namespace

TEST_CASE("the mannequin has the ten body lines in conventions.md order")
{
    const Character c = makeMannequin();
    const std::vector<std::string> expected{
        "head-left_hand",        "head-right_hand",     "head-left_foot",       "head-right_foot",
        "left_hand-right_hand",  "left_hand-left_foot", "left_hand-right_foot", "right_hand-left_foot",
        "right_hand-right_foot", "left_foot-right_foot"};
    REQUIRE(c.bodyLines.size() == expected.size());
    for (size_t i = 0; i < expected.size(); ++i)
        CHECK(c.bodyLines[i].id == expected[i]);
    CHECK(c.findBodyLine("left_foot-right_foot") == &c.bodyLines[9]);
    CHECK(c.findBodyLine("right_foot-left_foot") == nullptr);
}

TEST_CASE("head-left_foot on the mannequin runs from the head top to the toe tip")
{
    const Character c = makeMannequin();
    const BodyLine *line = c.findBodyLine("head-left_foot");
    REQUIRE(line);
    // Each end is one unbranched chain down to an end site: its joints are the line's own, and
    // no tip of its own is needed (issue 26).
    CHECK(names(c.skeleton, line->joints) ==
          std::vector<std::string>{"HeadTop_End", "Head", "Neck", "Spine1", "Spine", "Hips", "LeftUpLeg",
                                   "LeftLeg", "LeftFoot", "LeftToeBase", "LeftToe_End"});
    CHECK_FALSE(line->tips[0].present());
    CHECK_FALSE(line->tips[1].present());
    CHECK(lineRiders(c.skeleton, *line).empty());
    CHECK(linePoints(*line, restWorldTransforms(c.skeleton)).size() == line->joints.size());
}

TEST_CASE("every humanoid body line is a parent-child path from one extremity's own tip to the other's")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    for (const BodyLine &line : c.bodyLines) {
        INFO(line.id);
        CHECK(isParentChildPath(s, line.joints));
        const auto dash = line.id.find('-');
        const auto first = extremityFromId(line.id.substr(0, dash));
        const auto second = extremityFromId(line.id.substr(dash + 1));
        REQUIRE(first);
        REQUIRE(second);
        const int a = c.humanoid->joint(*first), b = c.humanoid->joint(*second);
        // An end is the extremity with a tip of its own, or the end site below it.
        auto atOrBelow = [&](int j, int extremity) {
            for (; j >= 0; j = s.parents[j])
                if (j == extremity)
                    return true;
            return false;
        };
        CHECK((line.tips[0].present() ? line.joints.front() == a : atOrBelow(line.joints.front(), a)));
        CHECK((line.tips[1].present() ? line.joints.back() == b : atOrBelow(line.joints.back(), b)));
        CHECK((!line.tips[0].present() || line.tips[0].joint == a));
        CHECK((!line.tips[1].present() || line.tips[1].joint == b));
    }
}

TEST_CASE("an extremity's tip follows the child that reaches farthest")
{
    Skeleton s;
    const int hand = s.addJoint("hand", -1, {0, 0, 0});
    const int thumb = s.addJoint("thumb", hand, {0.02, 0, 0.02});
    s.addJoint("thumbTip", thumb, {0.03, 0, 0.01});
    const int middle = s.addJoint("middle", hand, {0.05, 0, 0});
    s.addJoint("middleTip", s.addJoint("middle2", middle, {0.04, 0, 0}), {0.03, 0, 0});
    const int pinky = s.addJoint("pinky", hand, {0.04, 0, -0.02});
    s.addJoint("pinkyTip", pinky, {0.03, 0, 0});
    CHECK(s.names[extremityTip(s, hand)] == "middleTip");
    CHECK(extremityTip(s, s.find("pinkyTip")) == s.find("pinkyTip")); // a leaf is its own tip
}

TEST_CASE("jointPath goes up to the common ancestor and down again")
{
    const Skeleton s = makeMannequin().skeleton;
    CHECK(names(s, jointPath(s, s.find("LeftHand"), s.find("RightArm"))) ==
          std::vector<std::string>{"LeftHand", "LeftForeArm", "LeftArm", "LeftShoulder", "Spine1",
                                   "RightShoulder", "RightArm"});
    CHECK(jointPath(s, 3, 3) == std::vector<int>{3});
}

TEST_CASE("jointPath is empty between separate trees")
{
    Skeleton s;
    s.addJoint("a", -1, {0, 0, 0});
    s.addJoint("b", 0, {0, 1, 0});
    s.addJoint("c", -1, {1, 0, 0});
    CHECK(jointPath(s, 1, 2).empty());
}

TEST_CASE("a quadruped gets leaf-to-leaf body lines and no humanoid lines")
{
    Character c;
    c.spec = "quadruped";
    c.skeleton = quadruped();
    REQUIRE(finishCharacter(c));
    CHECK_FALSE(c.humanoid);
    // Ends: hindL, hindR, tailTip, frontL, frontR, head -> 6 choose 2 lines, ids in skeleton order.
    REQUIRE(c.bodyLines.size() == 15);
    CHECK(c.bodyLines.front().id == "hindL-hindR");
    CHECK(c.bodyLines.back().id == "frontR-head");
    const BodyLine *tailToHead = c.findBodyLine("tailTip-head");
    REQUIRE(tailToHead);
    CHECK(names(c.skeleton, tailToHead->joints) ==
          std::vector<std::string>{"tailTip", "tail", "pelvis", "chest", "head"});
    for (const BodyLine &line : c.bodyLines)
        CHECK(isParentChildPath(c.skeleton, line.joints));
}

TEST_CASE("a root with a single child is an end of a leaf line")
{
    Skeleton s;
    int p = s.addJoint("tail0", -1, {0, 1, 0});
    for (int i = 1; i < 5; ++i)
        p = s.addJoint("tail" + std::to_string(i), p, {0, 0, -0.2});
    const auto lines = leafBodyLines(s);
    REQUIRE(lines.size() == 1);
    CHECK(lines[0].id == "tail0-tail4");
    CHECK(lines[0].joints == std::vector<int>{0, 1, 2, 3, 4});
}

TEST_CASE("leaf lines stay inside each connected tree")
{
    Skeleton s;
    s.addJoint("a1", s.addJoint("a0", -1, {0, 0, 0}), {0, 1, 0});
    const int b0 = s.addJoint("b0", -1, {1, 0, 0});
    s.addJoint("b1", b0, {0, 1, 0});
    s.addJoint("b2", b0, {1, 0, 0});
    const auto lines = leafBodyLines(s);
    std::vector<std::string> ids;
    for (const auto &l : lines)
        ids.push_back(l.id);
    CHECK(ids == std::vector<std::string>{"a0-a1", "b1-b2"});
}
