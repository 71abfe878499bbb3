#include "anim/posedata.h"
#include "solve/bodylinechoice.h"
#include "solve/strokehistory.h"
#include "solvetestutil.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace linea;
using namespace linea::test;

namespace {

// A C-curve of the head-to-left-foot line, made of view-plane rotations.
Pose bentPose(const Skeleton &sk, const Vec3 &axis, double k = 1)
{
    return viewPlanePose(sk, axis,
                         {{"Hips", 0.10 * k}, {"Spine", 0.15 * k}, {"Spine1", 0.15 * k}, {"Neck", 0.10 * k},
                          {"Head", 0.05 * k}, {"LeftUpLeg", -0.20 * k}, {"LeftLeg", 0.25 * k}, {"LeftFoot", -0.1 * k}},
                         Vec3(0.1, 0.05, 0));
}

struct Run {
    StrokeSolveSummary summary;
    Pose pose;
    double jointError = 0; ///< mean px against the generating pose
    double lineLength = 0; ///< px, of the generating line
};

Run solveThrough(const Character &ch, const Pose &target, const std::string &lineId, const Camera &cam,
                 const StrokeStyle &style, const std::string &request, const SolveOptions &options = lineOnly())
{
    const Viewport vp = testViewport();
    const BodyLine *line = ch.findBodyLine(lineId);
    REQUIRE(line);
    const auto targetPx = test::linePixels(ch.skeleton, target, *line, cam, vp);
    StrokeSolver solver(options);
    Run run;
    auto s = solver.solve(ch, makeStroke(drawThrough(targetPx, style), cam, vp, request), Pose::rest(ch.skeleton),
                          "", run.pose);
    REQUIRE(s.ok());
    run.summary = *s;
    run.jointError = meanPixelError(test::linePixels(ch.skeleton, run.pose, *line, cam, vp), targetPx);
    run.lineLength = polylineLength(targetPx);
    return run;
}

} // namespace

TEST_CASE("a stroke through a bent head-to-foot line is matched from rest", "[solver]")
{
    const Character ch = makeMannequin();
    const Camera cam = frontCamera();
    const Pose target = bentPose(ch.skeleton, viewingPlaneAxis(cam));
    const Run run = solveThrough(ch, target, "head-left_foot", cam, {}, "head-left_foot");
    CHECK(run.summary.result.bodyLine == "head-left_foot");
    CHECK_FALSE(run.summary.result.reversed);
    INFO("error " << run.jointError << " px over " << run.lineLength << " px");
    CHECK(run.jointError < 0.02 * run.lineLength);
    CHECK(allUnit(run.pose));
}

TEST_CASE("a stroke drawn foot to head is solved as reversed with the same accuracy", "[solver]")
{
    const Character ch = makeMannequin();
    const Camera cam = frontCamera();
    const Pose target = bentPose(ch.skeleton, viewingPlaneAxis(cam));
    StrokeStyle style;
    style.reversed = true;
    const Run run = solveThrough(ch, target, "head-left_foot", cam, style, "head-left_foot");
    CHECK(run.summary.result.reversed);
    CHECK(run.jointError < 0.02 * run.lineLength);
}

TEST_CASE("noisy strokes from an oblique camera still match the generating pose", "[solver]")
{
    const Character ch = makeMannequin();
    const Camera cam = lookAt({1.5, 0.9, 3.9}, {0, 0.9, 0});
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const Pose target = bentPose(ch.skeleton, viewingPlaneAxis(cam), seed % 2 ? 1.0 : -0.8);
        StrokeStyle style;
        style.noisePx = 1.5;
        style.seed = seed;
        style.reversed = seed % 3 == 0;
        const Run run = solveThrough(ch, target, "head-left_foot", cam, style, "head-left_foot");
        INFO("seed " << seed << " error " << run.jointError << " px over " << run.lineLength);
        CHECK(run.summary.result.reversed == style.reversed);
        CHECK(run.jointError < 0.03 * run.lineLength);
        CHECK(allUnit(run.pose));
    }
}

TEST_CASE("strokes scaled by 15 percent are followed as closely as rigid bones allow", "[solver]")
{
    const Character ch = makeMannequin();
    const Camera cam = frontCamera();
    const Viewport vp = testViewport();
    const Pose target = bentPose(ch.skeleton, viewingPlaneAxis(cam));
    for (double scale : {0.85, 1.15}) {
        StrokeStyle style;
        style.scale = scale;
        const Run run = solveThrough(ch, target, "head-left_foot", cam, style, "head-left_foot");
        const BodyLine *line = ch.findBodyLine("head-left_foot");
        const auto stroke = drawThrough(test::linePixels(ch.skeleton, target, *line, cam, vp), style);
        const double dist = meanDistanceToStroke(test::linePixels(ch.skeleton, run.pose, *line, cam, vp), stroke);
        INFO("scale " << scale << " distance to stroke " << dist);
        CHECK(dist < 0.03 * run.lineLength);
        // The shape survives: within a scale-sized error of the generating pose.
        CHECK(run.jointError < 0.09 * run.lineLength);
    }
}

TEST_CASE("a stroke drawn 12 percent larger or smaller than the body poses the body at its size in the stroke's shape",
          "[solver]")
{
    const Character ch = makeMannequin();
    const Camera cam = frontCamera();
    SolveOptions bodySize = lineOnly();
    bodySize.rescaleBeyond = std::numeric_limits<double>::infinity();
    for (double bend : {1.0, 2.0})
        for (double scale : {0.88, 1.12})
            for (bool reversed : {false, true}) {
                const Pose target = bentPose(ch.skeleton, viewingPlaneAxis(cam), bend);
                StrokeStyle style;
                style.scale = scale;
                style.reversed = reversed;
                const Run run = solveThrough(ch, target, "head-left_foot", cam, style, "head-left_foot");
                const Run stretched = solveThrough(ch, target, "head-left_foot", cam, style, "head-left_foot", bodySize);
                INFO("bend x" << bend << ", scale " << scale << (reversed ? ", reversed" : "") << ": error "
                              << run.jointError << " px, without the rescale " << stretched.jointError << " px, over "
                              << run.lineLength << " px");
                CHECK(run.jointError < 0.015 * run.lineLength);
                CHECK(run.jointError < 0.8 * stretched.jointError);
                CHECK(allUnit(run.pose));
            }
}

TEST_CASE("wild strokes never give a NaN or a non-unit quaternion", "[solver]")
{
    const Character ch = makeMannequin();
    const Camera cam = frontCamera();
    const Viewport vp = testViewport();
    StrokeSolver solver;
    std::vector<std::vector<Vec2>> strokes;
    std::vector<Vec2> loop, zigzag, huge;
    for (int i = 0; i < 400; ++i) {
        const double t = i / 400.0 * 4 * M_PI;
        loop.push_back({640 + 150 * std::cos(t), 360 + 150 * std::sin(t)});
        zigzag.push_back({300 + 2 * i, 360 + (i % 2 ? 200 : -200)});
    }
    for (int i = 0; i < 100000; ++i)
        huge.push_back({640 + 300 * std::sin(i * 0.001), 100 + i * 0.005});
    strokes = {loop, zigzag, huge, {{0, 0}, {1280, 720}}, {{-5000, 300}, {9000, 310}}};
    for (const auto &pts : strokes) {
        for (const char *line : {"auto", "left_hand-right_foot"}) {
            Pose out;
            const auto r = solver.solve(ch, makeStroke(pts, cam, vp, line), Pose::rest(ch.skeleton), "", out);
            REQUIRE(r.ok());
            CHECK(std::isfinite(r->result.energy));
            CHECK(allUnit(out));
        }
    }
}

TEST_CASE("a stroke with one point or a bad camera is an error, not a pose", "[solver]")
{
    const Character ch = makeMannequin();
    StrokeSolver solver;
    Pose out;
    auto r = solver.solve(ch, makeStroke({{3, 3}}, frontCamera(), testViewport()), Pose::rest(ch.skeleton), "", out);
    REQUIRE_FALSE(r.ok());
    CHECK(r.message() == "stroke has 1 point; draw a longer line");
    Camera bad = frontCamera();
    bad.target = bad.eye;
    r = solver.solve(ch, makeStroke({{3, 3}, {300, 300}}, bad, testViewport()), Pose::rest(ch.skeleton), "", out);
    CHECK_FALSE(r.ok());
    r = solver.solve(ch, makeStroke({{3, 3}, {300, 300}}, frontCamera(), testViewport(), "tail-ear"),
                     Pose::rest(ch.skeleton), "", out);
    CHECK_FALSE(r.ok());
}

namespace {

double poseDistance(const Pose &a, const Pose &b)
{
    double d = (a.root - b.root).norm();
    for (size_t j = 0; j < a.rotations.size(); ++j)
        d = std::max(d, a.rotations[j].angularDistance(b.rotations[j]));
    return d;
}

Stroke strokeThrough(const Character &ch, const Pose &target, const char *line, const char *request,
                     StrokeKind kind = StrokeKind::LineOfAction)
{
    const Camera cam = frontCamera();
    const auto px = test::linePixels(ch.skeleton, target, *ch.findBodyLine(line), cam, testViewport());
    return makeStroke(drawThrough(px, {}), cam, testViewport(), request, kind);
}

} // namespace

TEST_CASE("solveKeyframes replays strokes in order and starts each keyframe from the previous one", "[solver]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Vec3 axis = viewingPlaneAxis(frontCamera());
    const Pose bend = bentPose(sk, axis);
    const Pose arms = viewPlanePose(sk, axis, {{"LeftArm", 0.9}, {"RightArm", -0.9}, {"LeftForeArm", 0.3}});
    const Pose lean = bentPose(sk, axis, -0.6);
    Project project;
    Keyframe k0, k1;
    k0.frame = 0;
    k0.strokes = {strokeThrough(ch, bend, "head-left_foot", "head-left_foot"),
                  strokeThrough(ch, arms, "left_hand-right_hand", "left_hand-right_hand", StrokeKind::Secondary)};
    k1.frame = 12;
    k1.strokes = {strokeThrough(ch, lean, "head-left_foot", "head-left_foot")};
    project.keyframes = {k0, k1};
    REQUIRE(solveKeyframes(project, ch).ok());

    // The same strokes solved by hand, in history order, each from the previous result.
    StrokeSolver solver;
    Pose first, second, third;
    REQUIRE(solver.solve(ch, k0.strokes[0], Pose::rest(sk), "", first).ok());
    REQUIRE(solver.solve(ch, k0.strokes[1], first, "head-left_foot", second).ok());
    REQUIRE(solver.solve(ch, k1.strokes[0], second, "", third).ok());

    const Keyframe &r0 = project.keyframes[0], &r1 = project.keyframes[1];
    REQUIRE(r0.basePose);
    REQUIRE(r0.pose);
    REQUIRE(r1.basePose);
    REQUIRE(r1.pose);
    CHECK(poseDistance(toPose(sk, *r0.basePose), Pose::rest(sk)) < 1e-9);
    CHECK(poseDistance(toPose(sk, *r0.pose), second) < 1e-9);
    CHECK(poseDistance(toPose(sk, *r1.basePose), second) < 1e-9); // the previous keyframe's final pose
    CHECK(poseDistance(toPose(sk, *r1.pose), third) < 1e-9);
    // Each stroke's result is written; the secondary line stayed off the spine.
    REQUIRE(r0.strokes[0].result);
    REQUIRE(r0.strokes[1].result);
    CHECK(r0.strokes[0].result->bodyLine == "head-left_foot");
    CHECK(r0.strokes[1].result->bodyLine == "left_hand-right_hand");
    CHECK(r1.strokes[0].result->bodyLine == "head-left_foot");

    // Order matters: the arms stroke first, then the line of action, is a different pose.
    Pose armsFirst, thenLine;
    Stroke armsAsPrimary = k0.strokes[1];
    armsAsPrimary.kind = StrokeKind::LineOfAction;
    REQUIRE(solver.solve(ch, armsAsPrimary, Pose::rest(sk), "", armsFirst).ok());
    REQUIRE(solver.solve(ch, k0.strokes[0], armsFirst, "", thenLine).ok());
    CHECK(poseDistance(thenLine, second) > 1e-3);
}

TEST_CASE("solveKeyframes starts from a stored base_pose instead of the previous keyframe", "[solver]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Vec3 axis = viewingPlaneAxis(frontCamera());
    const Pose base = viewPlanePose(sk, axis, {{"RightArm", -1.0}}, Vec3(0.2, 0, 0));
    Project project;
    Keyframe k0, k1;
    k0.frame = 0;
    k0.strokes = {strokeThrough(ch, bentPose(sk, axis), "head-left_foot", "head-left_foot")};
    k1.frame = 10;
    k1.basePose = toPoseData(sk, base);
    k1.strokes = {strokeThrough(ch, bentPose(sk, axis, -0.5), "head-left_foot", "head-left_foot")};
    project.keyframes = {k0, k1};
    REQUIRE(solveKeyframes(project, ch).ok());
    StrokeSolver solver;
    Pose expected;
    REQUIRE(solver.solve(ch, k1.strokes[0], base, "", expected).ok());
    CHECK(poseDistance(toPose(sk, *project.keyframes[1].basePose), base) < 1e-9);
    CHECK(poseDistance(toPose(sk, *project.keyframes[1].pose), expected) < 1e-9);
    // The right arm is off the line: it keeps the base pose's rotation.
    const int arm = sk.find("RightArm");
    CHECK(toPose(sk, *project.keyframes[1].pose).rotations[arm].angularDistance(base.rotations[arm]) < 1e-9);
}
