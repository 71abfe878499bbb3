// Motion figures (issue 27, item 5) on small sequences whose answer is known by construction.
#include "anim/contacts.h"
#include "anim/jointlimits.h"
#include "anim/sampler.h"
#include "character/character.h"
#include "eval/motioncheck.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace linea;

namespace {

Quat turn(double degrees, const Vec3 &axis)
{
    return Quat(Eigen::AngleAxisd(degrees * std::numbers::pi / 180, axis.normalized()));
}

SequenceKey key(double frame, Pose pose, Interpolation interpolation = Interpolation::Linear)
{
    return {frame, interpolation, std::move(pose)};
}

BakedSequence baked(const Skeleton &s, std::vector<SequenceKey> keys)
{
    auto seq = BakedSequence::bake(s, AnimationTrack{std::move(keys)});
    REQUIRE(seq.ok());
    return std::move(seq.value());
}

MotionFigures measure(const Character &c, const BakedSequence &sequence, const BakedSequence &blend)
{
    MotionFigures figures;
    const MotionCheckJob job{&c, &sequence, &blend, &figures};
    REQUIRE(job.validate());
    REQUIRE(job.run());
    return figures;
}

/** Rest moved by `by`: every joint shifts rigidly with the root. */
Pose shifted(const Skeleton &s, const Vec3 &by)
{
    Pose p = Pose::rest(s);
    p.root += by;
    return p;
}

/** A lock holding `anchor` (an ankle) on the straight line from a to b, turned as at rest. */
LimbLock ankleLock(const Character &c, Extremity foot, int segment, const Vec3 &a, const Vec3 &b)
{
    const Skeleton &s = c.skeleton;
    const auto rest = worldTransforms(s, Pose::rest(s));
    LimbLock lock;
    lock.segment = segment;
    lock.extremity = foot;
    lock.end = lock.anchor = c.humanoid->joint(foot);
    lock.middle = s.parents[lock.end];
    lock.upper = s.parents[lock.middle];
    lock.anchorA = a;
    lock.anchorB = b;
    lock.endA = lock.endB = rest[lock.end].rotation;
    lock.bendAxis = rest[lock.upper].rotation.conjugate() * Vec3::UnitX();
    return lock;
}

} // namespace

TEST_CASE("a body lowered 3 cm into the floor measures 3 cm under at its feet, half of it half way")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    const BakedSequence seq = baked(s, {key(0, Pose::rest(s)), key(10, shifted(s, {0, -0.03, 0}))});
    const MotionFigures m = measure(c, seq, seq);
    REQUIRE(m.frames.size() == 11);
    CHECK(m.frames[0].floorDepth == 0); // the rest pose stands on the floor
    CHECK(m.frames[0].floorJoint == -1);
    CHECK(m.frames[5].floorDepth == Approx(0.015).margin(1e-9));
    CHECK(m.frames[10].floorDepth == Approx(0.03).margin(1e-9));
    CHECK(m.floorDepth.value == Approx(0.03).margin(1e-9));
    CHECK(m.floorDepth.frame == 10);
    // A foot joint, measured from its standing height, not from y = 0.
    REQUIRE(m.floorDepth.joint >= 0);
    CHECK(footStandingHeights(c)[size_t(m.floorDepth.joint)] >= 0);
    const Limb *foot = nullptr;
    const auto limbs = humanoidLimbs(c);
    for (const Limb &l : limbs)
        if (std::find(l.joints.begin(), l.joints.end(), m.floorDepth.joint) != l.joints.end())
            foot = &l;
    REQUIRE(foot);
    CHECK((foot->extremity == Extremity::LeftFoot || foot->extremity == Extremity::RightFoot));
    // Nothing turns beyond the blend when the sequence is its own blend.
    CHECK(m.flip.value == 0);
    CHECK(!motionBars(c, m).floorPass);
}

TEST_CASE("an ankle the lock carries 5 cm along the floor slides 5 cm, two segments of it 10 cm")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    const Vec3 step(0, 0, 0.05);
    // The whole body walks forward rigidly and the lock carries the ankle along with it, so the
    // lock's IK has nothing to bend and the ankle's slide is exactly the root's travel.
    BakedSequence seq =
        baked(s, {key(0, Pose::rest(s)), key(10, shifted(s, step)), key(20, shifted(s, 2 * step))});
    const BakedSequence blend = seq;
    const int ankle = c.humanoid->joint(Extremity::LeftFoot);
    const Vec3 at = worldPositions(s, Pose::rest(s))[size_t(ankle)];
    seq.setLimbLocks(s, {ankleLock(c, Extremity::LeftFoot, 0, at, at + step),
                         ankleLock(c, Extremity::LeftFoot, 1, at + step, at + 2 * step)});

    const auto spans = plantedSpans(seq);
    REQUIRE(spans.size() == 1); // both segments plant the same ankle: one span
    CHECK(spans[0].anchor == ankle);
    CHECK(spans[0].firstFrame == 0);
    CHECK(spans[0].lastFrame == 20);

    const MotionFigures m = measure(c, seq, blend);
    CHECK(m.frames[5].plantedSlide == Approx(0.025).margin(1e-6));
    CHECK(m.frames[10].plantedSlide == Approx(0.05).margin(1e-6));
    CHECK(m.frames[10].slideJoint == ankle);
    CHECK(m.plantedSlide.value == Approx(0.1).margin(1e-6));
    CHECK(m.plantedSlide.frame == 20);
    CHECK(m.plantedSlide.joint == ankle);
    CHECK(!motionBars(c, m).slidePass);
}

TEST_CASE("a lock that holds its ankle still slides nothing, and frames outside any span measure 0")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    BakedSequence seq =
        baked(s, {key(0, Pose::rest(s)), key(10, Pose::rest(s)), key(20, shifted(s, {0, 0, 0.3}))});
    const BakedSequence blend = seq;
    const int ankle = c.humanoid->joint(Extremity::RightFoot);
    const Vec3 at = worldPositions(s, Pose::rest(s))[size_t(ankle)];
    seq.setLimbLocks(s, {ankleLock(c, Extremity::RightFoot, 0, at, at)});
    const MotionFigures m = measure(c, seq, blend);
    CHECK(m.plantedSlide.value < 1e-9);
    CHECK(m.frames[15].plantedSlide == 0); // the body moves on, but nothing is planted there
    CHECK(m.frames[15].slideJoint == -1);
    CHECK(motionBars(c, m).slidePass);
}

TEST_CASE("a joint that flips 180 degrees in one frame while the keys turn it 1 degree a frame flips 179")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    const int knee = s.find("LeftLeg");
    REQUIRE(knee >= 0);
    auto posed = [&](const Quat &q) {
        Pose p = Pose::rest(s);
        p.rotations[size_t(knee)] = q;
        return p;
    };
    // The blend bends the knee 1 degree a frame; the sampled sequence holds it, then spins it
    // half a turn about the leg at frame 5 (a step), where the blend turns it 1 degree.
    const BakedSequence blend =
        baked(s, {key(0, posed(Quat::Identity())), key(5, posed(turn(5, Vec3::UnitX()))),
                  key(10, posed(turn(10, Vec3::UnitX())))});
    const BakedSequence sampled =
        baked(s, {key(0, posed(Quat::Identity()), Interpolation::Step),
                  key(5, posed(turn(180, Vec3::UnitY()))), key(10, posed(turn(180, Vec3::UnitY())))});
    const MotionFigures m = measure(c, sampled, blend);
    CHECK(m.frames[0].flipDeg == 0); // no frame before the first
    CHECK(m.frames[4].flipDeg == 0); // turning less than the blend is not a flip
    CHECK(m.frames[5].flipDeg == Approx(179).margin(1e-6));
    CHECK(m.frames[5].flipJoint == knee);
    CHECK(m.flip.value == Approx(179).margin(1e-6));
    CHECK(m.flip.frame == 5);
    CHECK(m.flip.joint == knee);
    CHECK(!motionBars(c, m).flipPass);
}

TEST_CASE("a knee bent backwards 10 degrees past straight is 10 degrees beyond its limit")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    const JointLimits limits = humanoidJointLimits(c);
    const JointLimit *knee = nullptr;
    for (const JointLimit &l : limits.joints)
        if (l.kind == LimitKind::Knee && l.limb == Extremity::LeftFoot)
            knee = &l;
    REQUIRE(knee);
    // A world turn about along x bend swings the shin towards `bend` (flexion); past the range's
    // straight end by 10 degrees the other way is a knee bent backwards.
    const double angle = knee->range.minFlex - degrees(10);
    const Quat world(Eigen::AngleAxisd(angle, knee->along.cross(knee->bend).normalized()));
    Pose bent = Pose::rest(s);
    bent.rotations[size_t(knee->joint)] = knee->restWorld.conjugate() * world * knee->restWorld;
    const BakedSequence seq = baked(s, {key(0, Pose::rest(s)), key(10, bent)});
    const MotionFigures m = measure(c, seq, seq);
    CHECK(m.frames[0].limitExcessDeg == 0);
    CHECK(m.frames[0].limitJoint == -1);
    CHECK(m.frames[10].limitExcessDeg == Approx(10).margin(1e-6));
    CHECK(m.frames[10].limitJoint == knee->joint);
    CHECK(m.limitExcess.value == Approx(10).margin(1e-6));
    CHECK(m.limitExcess.frame == 10);
    CHECK(m.limitExcess.joint == knee->joint);
    CHECK(!motionBars(c, m).limitPass);
    CHECK(!motionBars(c, m).pass());
}

TEST_CASE("the planted-slide bar is 0.5 cm in metres, and 0.29 percent of the height for a rig without units")
{
    Character c = makeMannequin();
    MotionFigures none;
    MotionBars bars = motionBars(c, none);
    CHECK(!bars.slideUnitless);
    CHECK(bars.slideTolerance == Approx(0.005));
    CHECK(bars.floorTolerance == Approx(1e-4 * c.height));
    CHECK(bars.pass());
    c.metresPerUnit = 0.01; // centimetres
    CHECK(motionBars(c, none).slideTolerance == Approx(0.5));
    c.metresPerUnit = 0;
    c.height = 170;
    bars = motionBars(c, none);
    CHECK(bars.slideUnitless);
    CHECK(bars.slideTolerance == Approx(0.005 / 1.75 * 170));
}

TEST_CASE("sequences of different keys are refused")
{
    const Character c = makeMannequin();
    const Skeleton &s = c.skeleton;
    const BakedSequence a = baked(s, {key(0, Pose::rest(s)), key(10, Pose::rest(s))});
    const BakedSequence b = baked(s, {key(0, Pose::rest(s)), key(12, Pose::rest(s))});
    MotionFigures out;
    CHECK(!MotionCheckJob{&c, &a, &b, &out}.validate());
    CHECK(!MotionCheckJob{&c, &a, &b, &out}.run());
    CHECK(!MotionCheckJob{&c, &a, nullptr, &out}.validate());
}
