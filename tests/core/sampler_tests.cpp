#include "anim/sampler.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

using namespace linea;

// Counts heap allocations so the tests can check that SamplingJob::run() allocates nothing.
namespace {
std::atomic<long> gAllocations{0};
}
void *operator new(std::size_t size)
{
    ++gAllocations;
    if (void *p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
// Every form of new that delete may see must come from malloc too (Catch uses the nothrow one;
// AddressSanitizer reports a new/free mismatch otherwise).
void *operator new(std::size_t size, const std::nothrow_t &) noexcept
{
    ++gAllocations;
    return std::malloc(size ? size : 1);
}
void *operator new[](std::size_t size)
{
    return operator new(size);
}
void *operator new[](std::size_t size, const std::nothrow_t &tag) noexcept
{
    return operator new(size, tag);
}
void operator delete(void *p) noexcept
{
    std::free(p);
}
void operator delete(void *p, std::size_t) noexcept
{
    std::free(p);
}
void operator delete(void *p, const std::nothrow_t &) noexcept
{
    std::free(p);
}
void operator delete[](void *p) noexcept
{
    std::free(p);
}
void operator delete[](void *p, std::size_t) noexcept
{
    std::free(p);
}
void operator delete[](void *p, const std::nothrow_t &) noexcept
{
    std::free(p);
}

namespace {

Skeleton chain()
{
    Skeleton s;
    s.addJoint("root", -1, Vec3(0, 1, 0));
    s.addJoint("a", 0, Vec3(0, 0.5, 0));
    s.addJoint("b", 1, Vec3(0.3, 0, 0), Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ())));
    s.addJoint("c", 2, Vec3(0.3, 0, 0));
    return s;
}

Quat axisAngle(double angle, const Vec3 &axis)
{
    return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

SequenceKey key(double frame, Interpolation mode, const Vec3 &root, std::vector<Quat> rotations)
{
    return {frame, mode, Pose{root, std::move(rotations)}};
}

/** Four keys with unequal spacing and rotations about different axes. */
AnimationTrack fourKeys(Interpolation mode)
{
    AnimationTrack t;
    t.keys.push_back(
        key(0, mode, Vec3(0, 1, 0),
            {Quat::Identity(), axisAngle(0.3, Vec3::UnitX()), Quat::Identity(), Quat::Identity()}));
    t.keys.push_back(key(10, mode, Vec3(1, 1.2, 0),
                         {axisAngle(0.5, Vec3::UnitY()), axisAngle(1.2, Vec3(1, 1, 0)),
                          axisAngle(-0.4, Vec3::UnitZ()), axisAngle(0.2, Vec3::UnitY())}));
    t.keys.push_back(key(14, mode, Vec3(1.5, 0.9, -0.5),
                         {axisAngle(1.4, Vec3(0, 1, 1)), axisAngle(2.0, Vec3(1, 0, 1)),
                          axisAngle(0.8, Vec3::UnitZ()), axisAngle(0.9, Vec3::UnitX())}));
    t.keys.push_back(key(30, mode, Vec3(3, 1, -1),
                         {axisAngle(0.1, Vec3::UnitY()), axisAngle(-1.0, Vec3(1, 2, 0)),
                          axisAngle(2.5, Vec3::UnitX()), Quat::Identity()}));
    return t;
}

BakedSequence bake(const Skeleton &s, const AnimationTrack &t)
{
    auto baked = BakedSequence::bake(s, t);
    REQUIRE(baked.ok());
    return *baked;
}

bool samePose(const Pose &a, const Pose &b, double tol)
{
    if ((a.root - b.root).norm() > tol)
        return false;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        if (a.rotations[j].angularDistance(b.rotations[j]) > tol)
            return false;
    return true;
}

/** Body angular velocity per frame, one-sided, at frame t (direction = +1 right, -1 left). */
Vec3 angularVelocity(const BakedSequence &seq, int joint, double t, double h, int direction)
{
    const Quat q0 = samplePose(seq, t).rotations[joint];
    const Quat q1 = samplePose(seq, t + direction * h).rotations[joint];
    return rotationLog(q0.conjugate() * q1) / (direction * h);
}

Vec3 rootVelocity(const BakedSequence &seq, double t, double h, int direction)
{
    return (samplePose(seq, t + direction * h).root - samplePose(seq, t).root) / (direction * h);
}

} // namespace

TEST_CASE("a sequence without keyframes holds the rest pose")
{
    const Skeleton s = chain();
    const BakedSequence seq = bake(s, AnimationTrack{});
    for (double t : {-5.0, 0.0, 3.7, 1000.0})
        CHECK(samePose(samplePose(seq, t), Pose::rest(s), 0));
}

TEST_CASE("sampling is exact at keys in every interpolation mode")
{
    const Skeleton s = chain();
    for (Interpolation mode : kInterpolations) {
        const AnimationTrack t = fourKeys(mode);
        const BakedSequence seq = bake(s, t);
        for (const SequenceKey &k : t.keys)
            CHECK(samePose(samplePose(seq, k.frame), k.pose, 1e-12));
    }
}

TEST_CASE("the sequence holds before the first and after the last key")
{
    const Skeleton s = chain();
    const AnimationTrack t = fourKeys(Interpolation::Smooth);
    const BakedSequence seq = bake(s, t);
    CHECK(samePose(samplePose(seq, -100), t.keys.front().pose, 0));
    CHECK(samePose(samplePose(seq, -0.001), t.keys.front().pose, 0));
    CHECK(samePose(samplePose(seq, 30.5), t.keys.back().pose, 0));
    CHECK(samePose(samplePose(seq, 1e9), t.keys.back().pose, 0));
}

TEST_CASE("step holds a key until the next, and linear is lerp and slerp at midpoints")
{
    const Skeleton s = chain();
    const AnimationTrack stepTrack = fourKeys(Interpolation::Step);
    const BakedSequence step = bake(s, stepTrack);
    CHECK(samePose(samplePose(step, 5), stepTrack.keys[0].pose, 0));
    CHECK(samePose(samplePose(step, 13.999), stepTrack.keys[1].pose, 0));
    CHECK(samePose(samplePose(step, 14), stepTrack.keys[2].pose, 1e-12));

    const AnimationTrack linTrack = fourKeys(Interpolation::Linear);
    const BakedSequence lin = bake(s, linTrack);
    const Pose mid = samplePose(lin, 12); // halfway between frames 10 and 14
    const Pose &a = linTrack.keys[1].pose, &b = linTrack.keys[2].pose;
    CHECK((mid.root - 0.5 * (a.root + b.root)).norm() < 1e-12);
    for (int j = 0; j < s.size(); ++j)
        CHECK(mid.rotations[j].angularDistance(a.rotations[j].slerp(0.5, b.rotations[j])) < 1e-9);
    const Pose quarter = samplePose(lin, 1000.0 / 400 * 1); // a quarter of the way from 0 to 10
    CHECK((quarter.root - (0.75 * linTrack.keys[0].pose.root + 0.25 * a.root)).norm() < 1e-12);
}

TEST_CASE("a key's interpolation governs the segment towards the next key")
{
    const Skeleton s = chain();
    AnimationTrack t = fourKeys(Interpolation::Linear);
    t.keys[1].interpolation = Interpolation::Step;
    const BakedSequence seq = bake(s, t);
    CHECK(samePose(samplePose(seq, 12), t.keys[1].pose, 0));    // step segment 10..14
    CHECK(!samePose(samplePose(seq, 5), t.keys[0].pose, 1e-3)); // 0..10 still moves
    CHECK((samplePose(seq, 5).root - 0.5 * (t.keys[0].pose.root + t.keys[1].pose.root)).norm() < 1e-12);
}

TEST_CASE("smooth interpolation is C1 across keys: root velocity and angular velocity")
{
    const Skeleton s = chain();
    const BakedSequence smooth = bake(s, fourKeys(Interpolation::Smooth));
    const double h = 1e-5;
    for (double key : {10.0, 14.0}) {
        const Vec3 left = rootVelocity(smooth, key, h, -1), right = rootVelocity(smooth, key, h, +1);
        CHECK(left.norm() > 0.01);
        CHECK((left - right).norm() < 1e-3);
        for (int j = 0; j < s.size(); ++j) {
            const Vec3 wl = angularVelocity(smooth, j, key, h, -1),
                       wr = angularVelocity(smooth, j, key, h, +1);
            CHECK((wl - wr).norm() < 1e-3);
        }
    }
    // Zero velocity at the end keys, so holding outside the range is C1 as well.
    CHECK(rootVelocity(smooth, 0, h, +1).norm() < 1e-3);
    CHECK(angularVelocity(smooth, 1, 30, h, -1).norm() < 1e-3);

    // The same check fails for linear interpolation (the test can tell the difference).
    const BakedSequence lin = bake(s, fourKeys(Interpolation::Linear));
    CHECK((rootVelocity(lin, 10, h, -1) - rootVelocity(lin, 10, h, +1)).norm() > 0.01);
    CHECK((angularVelocity(lin, 1, 10, h, -1) - angularVelocity(lin, 1, 10, h, +1)).norm() > 0.01);
}

TEST_CASE("a smooth segment next to a linear one joins it with the same speed")
{
    const Skeleton s = chain();
    AnimationTrack t = fourKeys(Interpolation::Smooth);
    t.keys[0].interpolation = Interpolation::Linear; // 0..10 linear, then smooth
    const BakedSequence seq = bake(s, t);
    const double h = 1e-5;
    CHECK((rootVelocity(seq, 10, h, -1) - rootVelocity(seq, 10, h, +1)).norm() < 1e-3);
    for (int j = 0; j < s.size(); ++j)
        CHECK((angularVelocity(seq, j, 10, h, -1) - angularVelocity(seq, j, 10, h, +1)).norm() < 1e-3);
}

/** How far along segment 0..10 of a two-key track of mode the root is at frame f (0 to 1). */
static double rootProgress(Interpolation mode, double f)
{
    const Skeleton s = chain();
    AnimationTrack t;
    t.keys.push_back(key(0, mode, Vec3(0, 1, 0), std::vector<Quat>(4, Quat::Identity())));
    t.keys.push_back(key(10, mode, Vec3(2, 1, 0), std::vector<Quat>(4, axisAngle(1.0, Vec3::UnitZ()))));
    const BakedSequence seq = bake(s, t);
    const Pose p = samplePose(seq, f);
    // The rotations follow the same timing as the root.
    CHECK(p.rotations[1].angularDistance(Quat::Identity()) == Approx(p.root.x() / 2).margin(1e-9));
    return p.root.x() / 2;
}

TEST_CASE("ease in starts at rest, ease out ends at rest, ease in-out does both")
{
    using I = Interpolation;
    // A lone segment: ease in is u², ease out 2u - u², ease in-out the smoothstep 3u² - 2u³.
    for (double u : {0.1, 0.25, 0.5, 0.8}) {
        CHECK(rootProgress(I::EaseIn, 10 * u) == Approx(u * u).margin(1e-12));
        CHECK(rootProgress(I::EaseOut, 10 * u) == Approx(2 * u - u * u).margin(1e-12));
        CHECK(rootProgress(I::EaseInOut, 10 * u) == Approx(3 * u * u - 2 * u * u * u).margin(1e-12));
        CHECK(rootProgress(I::Linear, 10 * u) == Approx(u).margin(1e-12));
    }
    // Slow where it says: behind linear early for ease in, ahead for ease out.
    CHECK(rootProgress(I::EaseIn, 2) < 0.5 * rootProgress(I::Linear, 2));
    CHECK(rootProgress(I::EaseOut, 8) > rootProgress(I::Linear, 8) + 0.1);

    const Skeleton s = chain();
    const double h = 1e-5;
    const AnimationTrack base = fourKeys(I::Smooth);
    for (I mode : {I::EaseIn, I::EaseOut, I::EaseInOut}) {
        AnimationTrack t = base;
        t.keys[1].interpolation = mode; // the segment 10..14
        const BakedSequence seq = bake(s, t);
        const bool slowStart = mode != I::EaseOut, slowEnd = mode != I::EaseIn;
        INFO(interpolationId(mode));
        CHECK((rootVelocity(seq, 10, h, +1).norm() < 1e-3) == slowStart);
        CHECK((rootVelocity(seq, 14, h, -1).norm() < 1e-3) == slowEnd);
        for (int j = 0; j < s.size(); ++j) {
            CHECK((angularVelocity(seq, j, 10, h, +1).norm() < 1e-3) == slowStart);
            CHECK((angularVelocity(seq, j, 14, h, -1).norm() < 1e-3) == slowEnd);
        }
        // C1 at both keys: the smooth neighbours leave and arrive with the ease's speed.
        for (double k : {10.0, 14.0}) {
            CHECK((rootVelocity(seq, k, h, -1) - rootVelocity(seq, k, h, +1)).norm() < 1e-3);
            for (int j = 0; j < s.size(); ++j)
                CHECK((angularVelocity(seq, j, k, h, -1) - angularVelocity(seq, j, k, h, +1)).norm() < 1e-3);
        }
    }
}

TEST_CASE("an ease's fast end joins a smooth neighbour and keeps its speed before a hold")
{
    using I = Interpolation;
    const Skeleton s = chain();
    const double h = 1e-5;
    AnimationTrack t = fourKeys(I::Smooth);
    t.keys[0].interpolation = I::EaseIn; // 0..10 eases in, then smooth
    t.keys[2].interpolation = I::Step;   // 14..30 holds
    t.keys[1].interpolation = I::EaseIn; // 10..14 eases in and arrives at speed before the hold
    BakedSequence seq = bake(s, t);
    // Key 10 is the start of an ease in: at rest on both sides.
    CHECK(rootVelocity(seq, 10, h, -1).norm() < 1e-3);
    const Vec3 natural = 2 * (t.keys[2].pose.root - t.keys[1].pose.root) / 4.0;
    CHECK((rootVelocity(seq, 14, h, -1) - natural).norm() < 1e-3);

    t = fourKeys(I::Smooth);
    t.keys[0].interpolation = I::EaseIn; // 0..10 then smooth 10..14: C1 at 10, not at rest
    seq = bake(s, t);
    const Vec3 left = rootVelocity(seq, 10, h, -1);
    CHECK(left.norm() > 0.01);
    CHECK((left - rootVelocity(seq, 10, h, +1)).norm() < 1e-3);
    CHECK(rootVelocity(seq, 0, h, +1).norm() < 1e-3);
}

TEST_CASE("quaternion neighbours are kept in one hemisphere: q and -q do not spin")
{
    const Skeleton s = chain();
    const Quat q = axisAngle(0.7, Vec3(1, 2, 3));
    const Quat minusQ(-q.w(), -q.x(), -q.y(), -q.z());
    for (Interpolation mode : {Interpolation::Smooth, Interpolation::Linear}) {
        AnimationTrack t;
        t.keys.push_back(key(0, mode, Vec3::Zero(), {q, q, q, q}));
        t.keys.push_back(key(10, mode, Vec3::Zero(), {minusQ, minusQ, q, minusQ}));
        t.keys.push_back(key(20, mode, Vec3::Zero(), {q, minusQ, minusQ, q}));
        const BakedSequence seq = bake(s, t);
        for (double f = 0; f <= 20; f += 0.25)
            for (const Quat &r : samplePose(seq, f).rotations)
                CHECK(r.angularDistance(q) < 1e-9);
    }
}

TEST_CASE("keys 20 degrees apart across 180 degrees take the short way")
{
    const Skeleton s = chain();
    const Quat a = axisAngle(170 * M_PI / 180, Vec3::UnitY());
    const Quat b = axisAngle(-170 * M_PI / 180, Vec3::UnitY()); // = 190 degrees
    for (Interpolation mode : {Interpolation::Smooth, Interpolation::Linear}) {
        AnimationTrack t;
        t.keys.push_back(key(0, mode, Vec3::Zero(), {a, a, a, a}));
        t.keys.push_back(key(10, mode, Vec3::Zero(), {b, b, b, b}));
        const BakedSequence seq = bake(s, t);
        for (double f = 0; f <= 10; f += 0.5) {
            const Quat r = samplePose(seq, f).rotations[1];
            CHECK(r.angularDistance(a) <= 20 * M_PI / 180 + 1e-9);
            CHECK(r.angularDistance(b) <= 20 * M_PI / 180 + 1e-9);
        }
        CHECK(samplePose(seq, 5).rotations[0].angularDistance(axisAngle(M_PI, Vec3::UnitY())) < 1e-9);
    }
}

TEST_CASE("SamplingJob validates its inputs and does not allocate while running")
{
    const Skeleton s = chain();
    const BakedSequence seq = bake(s, fourKeys(Interpolation::Smooth));
    Pose out;
    SamplingJob job{&seq, 3.5, &out};
    CHECK_FALSE(job.validate()); // output not sized
    CHECK_FALSE(job.run());
    out.rotations.resize(s.size());
    CHECK(job.validate());
    job.frame = std::nan("");
    CHECK_FALSE(job.validate());
    job.sequence = nullptr;
    job.frame = 1;
    CHECK_FALSE(job.validate());

    job.sequence = &seq;
    const long before = gAllocations.load();
    bool ok = true;
    for (double f = -2; f < 33; f += 0.37) {
        job.frame = f;
        ok = ok && job.run();
    }
    const long allocations = gAllocations.load() - before;
    CHECK(ok);
    CHECK(allocations == 0);
    // The counter works: a vector allocates.
    const long before2 = gAllocations.load();
    std::vector<int> v(10);
    CHECK(gAllocations.load() - before2 >= 1);
}

TEST_CASE("baking rejects unsorted keys and poses of the wrong size")
{
    const Skeleton s = chain();
    AnimationTrack t = fourKeys(Interpolation::Smooth);
    std::swap(t.keys[1], t.keys[2]);
    auto r = BakedSequence::bake(s, t);
    REQUIRE_FALSE(r.ok());
    CHECK(r.message().find("sorted") != std::string::npos);
    t = fourKeys(Interpolation::Smooth);
    t.keys[2].pose.rotations.pop_back();
    r = BakedSequence::bake(s, t);
    REQUIRE_FALSE(r.ok());
    CHECK(r.message().find("joint rotations") != std::string::npos);
}
