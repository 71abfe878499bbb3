#include "solve/bodylinechoice.h"
#include "solvetestutil.h"

#include <catch2/catch.hpp>

using namespace linea;
using namespace linea::test;

namespace {
std::vector<Vec2> strokeFor(const Character &ch, const Pose &p, const char *line, const Camera &cam)
{
    return drawThrough(test::linePixels(ch.skeleton, p, *ch.findBodyLine(line), cam, testViewport()), {});
}
} // namespace

TEST_CASE("a side-view bend of the spine survives a later front-view stroke (paper section 5)", "[solver]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Camera side = sideCamera(), front = frontCamera();
    StrokeSolver solver;
    Pose bent, after;
    const Pose sideTarget = viewPlanePose(sk, viewingPlaneAxis(side), {{"Spine", 0.3}, {"Spine1", 0.3}, {"Neck", 0.2}});
    REQUIRE(solver.solve(ch, makeStroke(strokeFor(ch, sideTarget, "head-left_foot", side), side, testViewport(), "head-left_foot"),
                         Pose::rest(sk), "", bent).ok());
    const auto w1 = worldPositions(sk, bent);
    const int head = sk.find("Head"), hips = sk.find("Hips");
    const double bendZ = w1[head].z() - w1[hips].z();
    REQUIRE(std::abs(bendZ) > 0.1); // the side stroke bent the spine in depth
    const Pose frontTarget = viewPlanePose(sk, viewingPlaneAxis(front), {{"Spine", 0.15}, {"Spine1", 0.15}});
    REQUIRE(solver.solve(ch, makeStroke(strokeFor(ch, frontTarget, "head-left_foot", front), front, testViewport(), "head-left_foot"),
                         bent, "", after).ok());
    const auto w2 = worldPositions(sk, after);
    // Rotations about the front axis (z) keep every bone's z extent, and the root moves in x-y.
    CHECK(w2[head].z() - w2[hips].z() == Approx(bendZ).margin(1e-9));
    CHECK(w2[hips].z() == Approx(w1[hips].z()).margin(1e-9));
    CHECK((w2[head] - w1[head]).norm() > 0.01); // and the front stroke did move the body
}

TEST_CASE("a secondary hand-to-hand line after a head-to-foot line moves arms, not the spine or root", "[solver]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Camera cam = frontCamera();
    const Vec3 axis = viewingPlaneAxis(cam);
    StrokeSolver solver;
    Pose first, second;
    const Pose loa = viewPlanePose(sk, axis, {{"Spine", 0.15}, {"Spine1", 0.15}, {"LeftLeg", 0.2}});
    auto r1 = solver.solve(ch, makeStroke(strokeFor(ch, loa, "head-left_foot", cam), cam, testViewport(), "head-left_foot"),
                           Pose::rest(sk), "", first);
    REQUIRE(r1.ok());
    const Pose arms = viewPlanePose(sk, axis, {{"Spine", 0.15}, {"Spine1", 0.15}, {"LeftLeg", 0.2},
                                                {"LeftArm", 0.9}, {"RightArm", -0.9}, {"LeftForeArm", 0.3}});
    auto r2 = solver.solve(ch, makeStroke(strokeFor(ch, arms, "left_hand-right_hand", cam), cam, testViewport(), "auto",
                                          StrokeKind::Secondary),
                           first, r1->result.bodyLine, second);
    REQUIRE(r2.ok());
    CHECK(r2->result.bodyLine == "left_hand-right_hand");
    CHECK((second.root - first.root).norm() < 1e-12);
    for (const char *j : {"Hips", "Spine", "Spine1", "Neck", "Head", "LeftUpLeg", "LeftLeg"})
        CHECK(second.rotations[sk.find(j)].angularDistance(first.rotations[sk.find(j)]) < 1e-12);
    CHECK(second.rotations[sk.find("LeftArm")].angularDistance(first.rotations[sk.find("LeftArm")]) > 0.2);
    CHECK(allUnit(second));
}
