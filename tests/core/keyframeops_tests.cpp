#include "anim/keyframeops.h"

#include <catch2/catch.hpp>

using namespace linea;

namespace {

Keyframe keyAt(int frame, double marker)
{
    Keyframe k;
    k.frame = frame;
    PoseData pose;
    pose.root = Vec3(marker, 0, 0);
    k.pose = pose;
    return k;
}

Project threeKeys()
{
    Project p;
    p.length = 48;
    p.keyframes = {keyAt(0, 0), keyAt(10, 10), keyAt(20, 20)};
    return p;
}

std::vector<int> frames(const Project &p)
{
    std::vector<int> f;
    for (const Keyframe &k : p.keyframes)
        f.push_back(k.frame);
    return f;
}

double marker(const Project &p, int frame)
{
    return keyframeAt(p, frame)->pose->root.x();
}

} // namespace

TEST_CASE("adding a keyframe keeps frames sorted and unique")
{
    Project p = threeKeys();
    auto r = addKeyframe(p, keyAt(5, 5));
    REQUIRE(r.ok());
    CHECK(*r == 1);
    CHECK(frames(p) == std::vector<int>{0, 5, 10, 20});
    CHECK(addKeyframe(p, keyAt(47, 47)).ok());

    auto taken = addKeyframe(p, keyAt(10, 99));
    REQUIRE_FALSE(taken.ok());
    CHECK(taken.message() == "frame 10 already has a keyframe; pick a free frame");
    CHECK(marker(p, 10) == 10); // the existing keyframe is untouched
    CHECK_FALSE(addKeyframe(p, keyAt(48, 0)).ok());
    CHECK(addKeyframe(p, keyAt(-1, 0)).message().find("outside the sequence (0 to 47)") != std::string::npos);
    CHECK(frames(p) == std::vector<int>{0, 5, 10, 20, 47});
    CHECK(validateKeyframes(p).ok());
}

TEST_CASE("removing a keyframe returns it so that undo can put it back")
{
    Project p = threeKeys();
    auto removed = removeKeyframe(p, 10);
    REQUIRE(removed.ok());
    CHECK(removed->frame == 10);
    CHECK(removed->pose->root.x() == 10);
    CHECK(frames(p) == std::vector<int>{0, 20});
    CHECK(removeKeyframe(p, 10).message() == "there is no keyframe at frame 10");
    REQUIRE(addKeyframe(p, *removed).ok());
    CHECK(frames(p) == std::vector<int>{0, 10, 20});
}

TEST_CASE("moving a keyframe retimes it and only it")
{
    Project p = threeKeys();
    auto r = moveKeyframe(p, 0, 15);
    REQUIRE(r.ok());
    CHECK(*r == 1);
    CHECK(frames(p) == std::vector<int>{10, 15, 20});
    CHECK(marker(p, 15) == 0);
    CHECK(marker(p, 10) == 10);
    CHECK(marker(p, 20) == 20);

    const Project before = p;
    auto collision = moveKeyframe(p, 15, 20);
    REQUIRE_FALSE(collision.ok());
    CHECK(collision.message().find("frame 20 already has a keyframe") != std::string::npos);
    CHECK(frames(p) == frames(before));
    CHECK(marker(p, 20) == 20);
    CHECK_FALSE(moveKeyframe(p, 15, 48).ok());
    CHECK_FALSE(moveKeyframe(p, 15, -3).ok());
    CHECK_FALSE(moveKeyframe(p, 16, 30).ok());
    CHECK(frames(p) == frames(before));
    CHECK(moveKeyframe(p, 15, 15).ok()); // a no-op move is fine
    // Undo of a move is the move back.
    REQUIRE(moveKeyframe(p, 15, 47).ok());
    REQUIRE(moveKeyframe(p, 47, 15).ok());
    CHECK(frames(p) == frames(before));
}

TEST_CASE("duplicating a keyframe copies it to a free frame and leaves the source alone")
{
    Project p = threeKeys();
    p.keyframes[1].interpolation = Interpolation::Step;
    auto r = duplicateKeyframe(p, 10, 30);
    REQUIRE(r.ok());
    CHECK(frames(p) == std::vector<int>{0, 10, 20, 30});
    CHECK(marker(p, 30) == 10);
    CHECK(keyframeAt(p, 30)->interpolation == Interpolation::Step);
    keyframeAt(p, 30); // the copy is independent of its source
    p.keyframes[3].pose->root.x() = 99;
    CHECK(marker(p, 10) == 10);
    CHECK_FALSE(duplicateKeyframe(p, 10, 20).ok());
    CHECK_FALSE(duplicateKeyframe(p, 11, 25).ok());
    CHECK(frames(p) == std::vector<int>{0, 10, 20, 30});
}

TEST_CASE("setting a keyframe's interpolation returns the old mode and changes no other keyframe")
{
    Project p = threeKeys();
    auto old = setKeyframeInterpolation(p, 10, Interpolation::Linear);
    REQUIRE(old.ok());
    CHECK(*old == Interpolation::Smooth);
    CHECK(p.keyframes[1].interpolation == Interpolation::Linear);
    CHECK(p.keyframes[0].interpolation == Interpolation::Smooth);
    CHECK(p.keyframes[2].interpolation == Interpolation::Smooth);
    CHECK_FALSE(setKeyframeInterpolation(p, 11, Interpolation::Step).ok());
}

TEST_CASE("sequence length and fps changes are validated and never drop a keyframe")
{
    Project p = threeKeys();
    auto old = setSequenceLength(p, 21);
    REQUIRE(old.ok());
    CHECK(*old == 48);
    CHECK(p.length == 21);
    auto tooShort = setSequenceLength(p, 20);
    REQUIRE_FALSE(tooShort.ok());
    CHECK(tooShort.message().find("keyframe at frame 20") != std::string::npos);
    CHECK(p.length == 21);
    CHECK(frames(p) == std::vector<int>{0, 10, 20});
    CHECK_FALSE(setSequenceLength(p, 0).ok());
    CHECK_FALSE(setSequenceLength(p, kMaxSequenceLength + 1).ok());

    auto oldFps = setSequenceFps(p, 30);
    REQUIRE(oldFps.ok());
    CHECK(*oldFps == 24);
    CHECK(p.fps == 30);
    CHECK(frames(p) == std::vector<int>{0, 10, 20});
    for (double bad : {0.0, -24.0, 0.5, 5000.0, std::nan("")})
        CHECK_FALSE(setSequenceFps(p, bad).ok());
    CHECK(p.fps == 30);
    CHECK(validateKeyframes(p).ok());
}

TEST_CASE("validateKeyframes finds unsorted, duplicate and out-of-range keyframes")
{
    Project p = threeKeys();
    CHECK(validateKeyframes(p).ok());
    p.keyframes[1].frame = 20;
    CHECK(validateKeyframes(p).message().find("sorted with unique frames") != std::string::npos);
    p = threeKeys();
    p.keyframes[2].frame = 60;
    CHECK(validateKeyframes(p).message().find("keyframe 2") != std::string::npos);
    CHECK(findKeyframe(threeKeys(), 20) == 2);
    CHECK(findKeyframe(threeKeys(), 21) == -1);
}
