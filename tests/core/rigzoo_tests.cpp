#include "eval/rigzoo.h"

#include <catch2/catch.hpp>

#include <set>

using namespace linea;

namespace {

std::string foundName(const ZooRig &rig, int joint)
{
    return joint >= 0 ? rig.character.skeleton.names[joint] : std::string("(none)");
}

void checkFound(const ZooRig &rig)
{
    INFO(rig.name);
    REQUIRE(rig.character.humanoid);
    const HumanoidMap &map = *rig.character.humanoid;
    CHECK(foundName(rig, map.root) == rig.root);
    for (int e = 0; e < kExtremityCount; ++e) {
        INFO(extremityId(static_cast<Extremity>(e)));
        CHECK(foundName(rig, map.extremities[e]) == rig.expected[e]);
    }
}

} // namespace

TEST_CASE("every tuning rig of the zoo finds its root and five extremities")
{
    for (const ZooRig &rig : makeRigZoo())
        if (!rig.heldOut)
            checkFound(rig);
}

TEST_CASE("every held-out rig of the zoo finds its root and five extremities")
{
    for (const ZooRig &rig : makeRigZoo())
        if (rig.heldOut)
            checkFound(rig);
}

TEST_CASE("the zoo is the same from the same seeds")
{
    const std::vector<ZooRig> a = makeRigZoo(), b = makeRigZoo();
    REQUIRE(a.size() == b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        CHECK(a[i].name == b[i].name);
        CHECK(a[i].character.skeleton.names == b[i].character.skeleton.names);
        CHECK(a[i].character.skeleton.restTranslations == b[i].character.skeleton.restTranslations);
    }
}

TEST_CASE("a twist leaf is never a hand, on any rig of the zoo")
{
    int twisted = 0;
    for (const ZooRig &rig : makeRigZoo()) {
        INFO(rig.name);
        REQUIRE(rig.character.humanoid);
        const Skeleton &s = rig.character.skeleton;
        const auto children = s.children();
        for (Extremity e : {Extremity::LeftHand, Extremity::RightHand}) {
            const int hand = rig.character.humanoid->joint(e);
            CHECK(children[hand].size() > 0); // a leaf (a twist, an End Site) is not a wrist
            CHECK(s.names[hand].find("wist") == std::string::npos);
        }
        twisted += rig.spec.twistLeaves;
    }
    CHECK(twisted >= 6);
}

TEST_CASE("the zoo holds the variety issue 26 asks for")
{
    const std::vector<ZooRig> zoo = makeRigZoo();
    std::set<int> spines, necks, fingers, namings;
    std::set<double> scales;
    int tuning = 0, heldOut = 0, face = 0, headEnd = 0, clavicles = 0, noClavicles = 0, twist = 0,
        noTwist = 0, toes = 0, heels = 0, heelOnly = 0, aPose = 0, tPose = 0, unnamed = 0;
    std::set<std::string> names;
    for (const ZooRig &rig : zoo) {
        const ZooSpec &s = rig.spec;
        names.insert(rig.name);
        (rig.heldOut ? heldOut : tuning)++;
        spines.insert(s.spineBones);
        necks.insert(s.neckBones);
        fingers.insert(s.fingers);
        namings.insert(static_cast<int>(s.naming));
        scales.insert(s.scale);
        face += s.faceBones;
        headEnd += !s.faceBones;
        (s.clavicles ? clavicles : noClavicles)++;
        (s.twistLeaves ? twist : noTwist)++;
        toes += s.toes;
        heels += s.heel;
        heelOnly += s.heel && !s.toes;
        (s.aPose ? aPose : tPose)++;
        unnamed += s.naming == ZooNaming::Numbered || s.naming == ZooNaming::BareNumbers;
        CHECK(s.spineBones >= 2);
        CHECK(s.spineBones <= 7);
        CHECK(s.neckBones >= 1);
        CHECK(s.neckBones <= 3);
        CHECK((s.toes || s.heel));
        for (double p : s.proportions) {
            CHECK(p >= 0.8);
            CHECK(p <= 1.2);
        }
    }
    CHECK(names.size() == zoo.size()); // each rig has its own name for the bench's figures
    CHECK(tuning >= 12);
    CHECK(heldOut >= 6);
    CHECK(spines == std::set<int>{2, 3, 4, 5, 6, 7});
    CHECK(necks == std::set<int>{1, 2, 3});
    CHECK(fingers == std::set<int>{0, 3, 5});
    CHECK(namings.size() == static_cast<size_t>(kZooNamingCount));
    CHECK(scales == std::set<double>{1.0, 100.0});
    CHECK(face >= 3);
    CHECK(headEnd >= 3);
    CHECK(clavicles >= 3);
    CHECK(noClavicles >= 2);
    CHECK(twist >= 3);
    CHECK(noTwist >= 3);
    CHECK(toes >= 3);
    CHECK(heels >= 3);
    CHECK(heelOnly >= 1);
    CHECK(aPose >= 3);
    CHECK(tPose >= 3);
    CHECK(unnamed >= 3);
}

TEST_CASE("zoo rigs stand in the conventions' world: Y up, facing +Z, their left on +X")
{
    for (const ZooRig &rig : makeRigZoo()) {
        INFO(rig.name);
        const Skeleton &s = rig.character.skeleton;
        const auto world = worldPositions(s, Pose::rest(s));
        const auto at = [&](const std::string &name) { return world[s.find(name)]; };
        CHECK(at(rig.expected[1]).x() > 0);
        CHECK(at(rig.expected[2]).x() < 0);
        CHECK(at(rig.expected[3]).x() > 0);
        CHECK(at(rig.expected[0]).y() > at(rig.root).y());
        CHECK(rig.character.height == Approx(rig.spec.scale * 1.75).epsilon(0.3));
    }
}
