// Contacts with the floor and the foot lock between keys (issue 13, items 3 and 5).
#include "anim/contacts.h"
#include "anim/footlock.h"
#include "anim/posedata.h"
#include "anim/sampler.h"
#include "project/projectio.h"
#include "solve/strokehistory.h"
#include "../support/stancepose.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

using namespace linea;
using linea::test::shiftedStance;

namespace {

std::set<std::string> names(const std::vector<JointPin> &pins)
{
    std::set<std::string> out;
    for (const JointPin &p : pins)
        out.insert(p.joint);
    return out;
}

Quat turn(double angle, const Vec3 &axis)
{
    return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

/** A project: key 0 at rest, key 24 in `pose`, contacts filled by the stroke-history replay. */
Project twoKeys(const Character &c, const Pose &pose)
{
    Project p;
    p.length = 48;
    Keyframe a, b;
    a.frame = 0;
    b.frame = 24;
    b.pose = toPoseData(c.skeleton, pose);
    p.keyframes = {a, b};
    REQUIRE(solveKeyframes(p, c).ok());
    return p;
}

/** The largest distance over frames 0..24 (quarter frames) of either foot from where it is at frame 0. */
double worstFootDrift(const Character &c, const BakedSequence &seq)
{
    const int feet[] = {c.humanoid->joint(Extremity::LeftFoot), c.humanoid->joint(Extremity::RightFoot)};
    const auto start = worldPositions(c.skeleton, samplePose(seq, 0));
    double worst = 0;
    for (double f = 0; f <= 24; f += 0.25) {
        const auto now = worldPositions(c.skeleton, samplePose(seq, f));
        for (int j : feet)
            worst = std::max(worst, (now[j] - start[j]).norm());
    }
    return worst;
}

} // namespace

TEST_CASE("at rest both feet are planted, toes and all, and the hands are not")
{
    const Character c = makeMannequin();
    const auto planted = names(plantedContacts(c, Pose::rest(c.skeleton), kContactTolerance));
    CHECK(planted == std::set<std::string>{"LeftFoot", "LeftToeBase", "LeftToe_End", "RightFoot", "RightToeBase",
                                           "RightToe_End"});
    for (const JointPin &pin : plantedContacts(c, Pose::rest(c.skeleton), kContactTolerance)) {
        const int j = c.skeleton.find(pin.joint);
        CHECK((pin.position - worldPositions(c.skeleton, Pose::rest(c.skeleton))[j]).norm() < 1e-12);
    }
}

TEST_CASE("a raised heel plants only the toes, a foot in the air plants nothing")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    Pose tiptoe = Pose::rest(s);
    // On tiptoe: the ankle turns the foot toes-down, then the body rises until the toe is back
    // where it stood; the right knee comes up.
    tiptoe.rotations[s.find("LeftFoot")] = turn(0.6, Vec3::UnitX());
    const Vec3 toeRest = worldPositions(s, Pose::rest(s))[s.find("LeftToe_End")];
    const Vec3 toeNow = worldPositions(s, tiptoe)[s.find("LeftToe_End")];
    REQUIRE(toeNow.y() < toeRest.y() - 0.03 * c.height); // +X turns it toes-down
    tiptoe.root.y() += toeRest.y() - toeNow.y();
    tiptoe.rotations[s.find("RightUpLeg")] = turn(-0.5, Vec3::UnitX());
    const auto planted = names(plantedContacts(c, tiptoe, kContactTolerance));
    CHECK(planted.count("LeftToe_End"));
    CHECK_FALSE(planted.count("LeftFoot")); // the ankle rose with the heel
    CHECK_FALSE(planted.count("RightFoot"));
    CHECK_FALSE(planted.count("RightToe_End"));

    Pose jump = Pose::rest(s);
    jump.root.y() += 0.05 * c.height;
    CHECK(plantedContacts(c, jump, kContactTolerance).empty());
}

TEST_CASE("a hand flat on the floor is planted, a rig that is not a humanoid has no contacts")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    Pose bend = Pose::rest(s);
    // Drop the whole body until the left hand's lowest joint touches the floor.
    const auto world = worldPositions(s, bend);
    double lowestHand = 1e9;
    for (const Limb &limb : humanoidLimbs(c))
        if (limb.extremity == Extremity::LeftHand)
            for (int j : limb.joints)
                lowestHand = std::min(lowestHand, world[j].y());
    double sole = 1e9; // the rest pose's lowest joint: where a sole touches the floor
    for (const Vec3 &q : world)
        sole = std::min(sole, q.y());
    bend.root.y() -= lowestHand - sole;
    bool handPlanted = false;
    for (const JointPin &pin : plantedContacts(c, bend, kContactTolerance))
        handPlanted = handPlanted || pin.joint.rfind("LeftHand", 0) == 0;
    CHECK(handPlanted);

    Character rod;
    rod.spec = "rod";
    rod.skeleton.addJoint("a", -1, Vec3::Zero());
    rod.skeleton.addJoint("b", 0, Vec3(0, 1, 0));
    rod.skeleton.addJoint("c", 1, Vec3(0, 1, 0));
    REQUIRE(finishCharacter(rod).ok());
    CHECK(plantedContacts(rod, Pose::rest(rod.skeleton), 0.5).empty());
}

TEST_CASE("the stroke-history replay fills every keyframe's contacts from its pose")
{
    const Character c = makeMannequin();
    Pose lifted = Pose::rest(c.skeleton);
    lifted.rotations[c.skeleton.find("RightUpLeg")] = turn(-0.8, Vec3::UnitX());
    const Project p = twoKeys(c, lifted);
    CHECK(names(p.keyframes[0].contacts).count("RightFoot"));
    CHECK(names(p.keyframes[1].contacts).count("LeftFoot"));
    CHECK_FALSE(names(p.keyframes[1].contacts).count("RightFoot"));
}

TEST_CASE("key 0 at rest, key 24 with the hips moved and the feet planted: the feet stay put in between")
{
    const Character c = makeMannequin();
    const Pose stance = shiftedStance(c, Pose::rest(c.skeleton));
    const Project p = twoKeys(c, stance);
    REQUIRE(names(p.keyframes[1].contacts).count("LeftFoot"));
    REQUIRE(names(p.keyframes[1].contacts).count("RightFoot"));

    const auto plain = bakeProject(c.skeleton, p); // no lock
    const auto locked = bakeProject(c, p);
    REQUIRE(plain.ok());
    REQUIRE(locked.ok());
    CHECK(locked->limbLocks().size() == 2);
    const double before = worstFootDrift(c, *plain) / c.height;
    const double after = worstFootDrift(c, *locked) / c.height;
    INFO("worst foot drift over frames 0-24: " << 100 * before << " % of the height without the lock, "
                                                << 100 * after << " % with it");
    CHECK(before > 0.02); // the test can fail: interpolated legs do slide
    CHECK(after <= 0.01);
    CHECK(after < 1e-6);

    // The keys themselves are untouched, and the upper body still interpolates.
    const Pose mid = samplePose(*locked, 12), midPlain = samplePose(*plain, 12);
    const int head = c.skeleton.find("Head");
    CHECK((worldPositions(c.skeleton, mid)[head] - worldPositions(c.skeleton, midPlain)[head]).norm() < 1e-12);
    CHECK((worldPositions(c.skeleton, samplePose(*locked, 24))[head] - worldPositions(c.skeleton, stance)[head])
              .norm() < 1e-9);
}

TEST_CASE("the locked foot keeps its planted orientation and the knee bends in the pose's own plane")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    const Pose stance = shiftedStance(c, Pose::rest(s));
    const Project p = twoKeys(c, stance);
    const auto locked = bakeProject(c, p);
    REQUIRE(locked.ok());
    const int foot = s.find("LeftFoot"), knee = s.find("LeftLeg"), hip = s.find("LeftUpLeg");
    const Quat planted = worldTransforms(s, Pose::rest(s))[foot].rotation;
    for (double f = 1; f < 24; f += 1) {
        const auto w = worldTransforms(s, samplePose(*locked, f));
        INFO("frame " << f);
        CHECK(w[foot].rotation.angularDistance(planted) < 1e-9);
        // Knees forward: the bend normal points to the character's left (+X) for its left leg.
        const Vec3 n = (w[knee].translation - w[hip].translation).cross(w[foot].translation - w[knee].translation);
        CHECK(n.x() >= 0);
    }
}

TEST_CASE("no lock where a neighbour does not plant the foot at the same place, or the segment is a step")
{
    const Character c = makeMannequin();
    Pose stepped = Pose::rest(c.skeleton);
    stepped.root.z() += 0.05 * c.height; // both feet 5 % forward: a different place
    Project p = twoKeys(c, stepped);
    auto seq = bakeProject(c, p);
    REQUIRE(seq.ok());
    CHECK(seq->limbLocks().empty());

    Project step = twoKeys(c, shiftedStance(c, Pose::rest(c.skeleton)));
    step.keyframes[0].interpolation = Interpolation::Step;
    seq = bakeProject(c, step);
    REQUIRE(seq.ok());
    CHECK(seq->limbLocks().empty());
}

TEST_CASE("a limb too short for its planted place points straight at it, without NaN")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    LimbLock lock;
    lock.upper = s.find("LeftUpLeg");
    lock.middle = s.find("LeftLeg");
    lock.end = lock.anchor = s.find("LeftFoot");
    lock.anchorA = lock.anchorB = Vec3(0.5, -1.0, 0.3); // far out of reach
    Pose pose = Pose::rest(s);
    pose.rotations[lock.middle] = turn(0.8, Vec3::UnitX()); // a bent knee to straighten
    applyLimbLock(s, lock, 0.5, pose);
    REQUIRE(pose.isFinite());
    const auto w = worldPositions(s, pose);
    const Vec3 toTarget = (lock.anchorA - w[lock.upper]).normalized();
    CHECK((w[lock.middle] - w[lock.upper]).normalized().dot(toTarget) > 0.9999);
    CHECK((w[lock.end] - w[lock.middle]).normalized().dot(toTarget) > 0.9999);
}

namespace {

/** Over every quarter frame of the sequence, how far the lowest foot joint goes under its standing height. */
double worstSink(const Character &c, const BakedSequence &seq, int length)
{
    const std::vector<double> standing = footStandingHeights(c);
    double worst = 0;
    for (double f = 0; f <= length - 1; f += 0.25) {
        const auto w = worldPositions(c.skeleton, samplePose(seq, f));
        for (const Limb &limb : humanoidLimbs(c))
            if (limb.extremity == Extremity::LeftFoot || limb.extremity == Extremity::RightFoot)
                for (int j : limb.joints)
                    worst = std::max(worst, standing[size_t(j)] - w[size_t(j)].y());
    }
    return worst;
}

} // namespace

TEST_CASE("between keys no foot goes through the floor: the example jump's take-off and landing")
{
    // Both keys of a segment stand on the floor, yet the frames between swung the take-off's
    // toes 9 cm under it (a crouch blended with a foot pointing down) and the landing-to-stand
    // ankles 5.8 cm (a crouch blended with a stand straightens the legs late).
    const Character c = makeMannequin();
    auto project = loadProject(LINEA_SOURCE_DIR "/resources/examples/jump.linea");
    REQUIRE(project.ok());
    REQUIRE(project->floor);
    auto seq = bakeProject(c, *project);
    REQUIRE(seq.ok());
    INFO("worst sink " << worstSink(c, *seq, project->length) << " m");
    CHECK(worstSink(c, *seq, project->length) < 2e-4 * c.height); // the slack and IK rounding

    // With the floor off the sequence is the keys' blend alone, through the floor as drawn.
    project->floor = false;
    auto free = bakeProject(c, *project);
    REQUIRE(free.ok());
    CHECK(free->footGuards().empty());
    CHECK(worstSink(c, *free, project->length) > 0.05);
}

TEST_CASE("a foot the floor guard lifts keeps its ankle and heading, and a foot on the floor is left alone")
{
    const Character c = makeMannequin();
    const Skeleton &sk = c.skeleton;
    const std::vector<FootGuard> guards = footGuards(c);
    REQUIRE(guards.size() == 2);
    const FootGuard &g = guards[0];
    // Rest stands on the floor: nothing to do.
    Pose rest = Pose::rest(sk), guarded = rest;
    applyFootGuard(sk, g, guarded);
    for (int j = 0; j < sk.size(); ++j)
        CHECK(guarded.rotations[size_t(j)].angularDistance(rest.rotations[size_t(j)]) < 1e-12);
    // The foot pointed 50 degrees down about its own lateral axis, ankle where it stands: toes under.
    Pose pointed = rest;
    const auto world = worldTransforms(sk, rest);
    const Vec3 across = world[size_t(g.ankle)].rotation.conjugate() * Vec3::UnitX();
    pointed.rotations[size_t(g.ankle)] = Quat(Eigen::AngleAxisd(0.87, across));
    const auto before = worldPositions(sk, pointed);
    const std::vector<double> standing = footStandingHeights(c);
    double under = 0;
    for (int t = 0; t < g.toeCount; ++t)
        under = std::max(under, standing[size_t(g.toes[size_t(t)])] - before[size_t(g.toes[size_t(t)])].y());
    REQUIRE(under > 0.02);
    applyFootGuard(sk, g, pointed);
    const auto after = worldPositions(sk, pointed);
    CHECK((after[size_t(g.ankle)] - before[size_t(g.ankle)]).norm() < 1e-9);
    double lowest = 1e9;
    for (int t = 0; t < g.toeCount; ++t)
        lowest = std::min(lowest, after[size_t(g.toes[size_t(t)])].y() - standing[size_t(g.toes[size_t(t)])]);
    CHECK(lowest > -1e-6);
    CHECK(lowest < 1e-3); // lifted onto the floor, not above it
    const Vec3 toe = after[size_t(g.toes[size_t(g.toeCount - 1)])] - after[size_t(g.ankle)];
    const Vec3 toeBefore = before[size_t(g.toes[size_t(g.toeCount - 1)])] - before[size_t(g.ankle)];
    CHECK(Vec3(toe.x(), 0, toe.z()).normalized().dot(Vec3(toeBefore.x(), 0, toeBefore.z()).normalized()) > 0.999);
}
