#include "solve/bodylinechoice.h"
#include "solvetestutil.h"
#include "testrigs.h"

#include <catch2/catch.hpp>

using namespace linea;
using namespace linea::test;

namespace {

// Where a point lands along a polyline: the arc-length fraction of its closest point.
double fractionAlong(const Vec2 &p, const std::vector<Vec2> &poly)
{
    double best = 1e300, at = 0, s = 0;
    for (size_t i = 0; i + 1 < poly.size(); ++i) {
        const Vec2 d = poly[i + 1] - poly[i];
        const double len = d.norm();
        const double t = len > 0 ? std::clamp((p - poly[i]).dot(d) / (len * len), 0.0, 1.0) : 0.0;
        const double dist = (poly[i] + t * d - p).norm();
        if (dist < best) {
            best = dist;
            at = s + t * len;
        }
        s += len;
    }
    return at / s;
}

// A vertical S (one inflexion) from top to bottom, scaled to the given arc length.
std::vector<Vec2> sCurve(double length, double amplitude, double top)
{
    std::vector<Vec2> pts;
    for (int i = 0; i <= 400; ++i) {
        const double t = i / 400.0;
        pts.push_back({640 + amplitude * std::sin(2 * M_PI * t), top + 400 * t});
    }
    const double scale = length / polylineLength(pts);
    for (Vec2 &p : pts)
        p = Vec2(640, top) + scale * (p - Vec2(640, top));
    return pts;
}

// Looks at the chest: the body sits low on screen, the stroke is drawn from well above it.
Camera highCamera()
{
    return lookAt({0, 1.3, 4.2}, {0, 1.3, 0});
}

// Fig. 4: the head's place along a long S stroke, solving head-left_foot directly.
double headFraction(const Character &ch, const std::vector<Vec2> &stroke, const PoseSolverOptions &options)
{
    const Camera cam = highCamera();
    const Viewport vp = testViewport();
    const BodyLine *line = ch.findBodyLine("head-left_foot");
    REQUIRE(line);
    auto prepared = prepareStroke(stroke);
    REQUIRE(prepared.ok());
    const ArcLengthCurve curve(fitLoaCurve(prepared->samples));
    const Pose rest = Pose::rest(ch.skeleton);
    std::vector<RigidTransform> world(ch.skeleton.size());
    computeWorldTransforms(ch.skeleton, rest, world);
    const auto principal = principalBones(ch);
    LineProblem problem;
    problem.skeleton = &ch.skeleton;
    problem.startWorld = world;
    problem.startRoot = rest.root;
    problem.path = line->joints;
    problem.principal = principal;
    problem.camera = cam;
    problem.viewport = vp;
    problem.curve = &curve;
    PoseSolver solver(options);
    Pose out;
    auto r = solver.solve(problem, out);
    REQUIRE(r.ok());
    const auto px = projectJoints(ch.skeleton, out, {line->joints.front()}, cam, vp);
    return fractionAlong(px[0], stroke);
}

} // namespace

TEST_CASE("a long S stroke keeps the head at its top with the full warp and not with closest points (Fig. 4)", "[solver]")
{
    const Character ch = makeMannequin();
    const BodyLine *line = ch.findBodyLine("head-left_foot");
    REQUIRE(line);
    const double body = polylineLength(
        test::linePixels(ch.skeleton, Pose::rest(ch.skeleton), *line, highCamera(), testViewport()));
    // 1.3 times the body's length on screen, from y = 10 down to about y = 560 (the resting head
    // is at y = 250, its foot at y = 675): the line cannot cover it all, and must pick a part.
    const auto stroke = sCurve(1.3 * body, 100, 10);
    const double full = headFraction(ch, stroke, PoseSolverOptions{});
    PoseSolverOptions closest;
    closest.correspondence = CorrespondenceOptions::closestPointOnly();
    const double slid = headFraction(ch, stroke, closest);
    INFO("head at " << full << " of the stroke with the full warp, " << slid << " with closest points");
    CHECK(full < 0.25);
    CHECK(slid > 0.45);
}

namespace {

StrokeSolveSummary chooseFor(const Character &ch, const Pose &target, const char *lineId, bool reversed,
                             const Pose &start)
{
    const Camera cam = frontCamera();
    const Viewport vp = testViewport();
    const BodyLine *line = ch.findBodyLine(lineId);
    REQUIRE(line);
    StrokeStyle style;
    style.reversed = reversed;
    style.noisePx = 1.0;
    const auto points = drawThrough(test::linePixels(ch.skeleton, target, *line, cam, vp), style);
    StrokeSolver solver;
    Pose out;
    auto r = solver.solve(ch, makeStroke(points, cam, vp, "auto"), start, "", out);
    REQUIRE(r.ok());
    CHECK(allUnit(out));
    return *r;
}

} // namespace

TEST_CASE("the automatic choice finds head to right foot when the legs are apart, either way round", "[solver]")
{
    const Character ch = makeMannequin();
    const Pose lean = viewPlanePose(ch.skeleton, viewingPlaneAxis(frontCamera()),
                                    {{"Spine", -0.12},
                                     {"Spine1", -0.12},
                                     {"Neck", -0.1},
                                     {"LeftUpLeg", -0.45},
                                     {"RightUpLeg", 0.35},
                                     {"RightLeg", -0.2}});
    for (bool reversed : {false, true}) {
        const StrokeSolveSummary s =
            chooseFor(ch, lean, "head-right_foot", reversed, Pose::rest(ch.skeleton));
        INFO("reversed " << reversed << ": chose " << s.result.bodyLine
                         << (s.result.reversed ? " reversed" : ""));
        CHECK(s.result.bodyLine == "head-right_foot");
        CHECK(s.result.reversed == reversed);
    }
}

TEST_CASE("the automatic choice finds a bent hand-to-hand line from the front, either way round",
          "[bodylinechoice][solver]")
{
    const Character ch = makeMannequin();
    const Vec3 axis = viewingPlaneAxis(frontCamera());
    // Arms raised 0.9 rad and forearms bent 0.4 further, and the same arms lowered (the hands then
    // cross in front of the pelvis). Both directions fit about equally well: docs/solver.md,
    // "Drawing direction".
    for (double k : {-1.0, 1.0}) {
        const Pose arms = viewPlanePose(ch.skeleton, axis,
                                        {{"LeftArm", 0.9 * k},
                                         {"RightArm", -0.9 * k},
                                         {"LeftForeArm", 0.4 * k},
                                         {"RightForeArm", -0.4 * k}});
        for (bool reversed : {false, true}) {
            const StrokeSolveSummary s = chooseFor(ch, arms, "left_hand-right_hand", reversed, Pose::rest(ch.skeleton));
            INFO("arms " << k << " reversed " << reversed << ": chose " << s.result.bodyLine
                         << (s.result.reversed ? " reversed" : ""));
            CHECK(s.result.bodyLine == "left_hand-right_hand");
            CHECK(s.result.reversed == reversed);
        }
    }
}

TEST_CASE("the automatic choice reports the drawing direction of a wide-stance foot-to-foot line",
          "[bodylinechoice][solver]")
{
    const Character ch = makeMannequin();
    const Vec3 axis = viewingPlaneAxis(frontCamera());
    for (double spread : {0.3, 0.5, 0.7}) {
        for (double knee : {0.0, 0.1}) {
            const Pose stance = viewPlanePose(ch.skeleton, axis,
                                              {{"LeftUpLeg", -spread}, {"RightUpLeg", spread}, {"LeftLeg", knee}, {"RightLeg", -knee}});
            for (bool reversed : {false, true}) {
                const StrokeSolveSummary s =
                    chooseFor(ch, stance, "left_foot-right_foot", reversed, Pose::rest(ch.skeleton));
                INFO("spread " << spread << " knee " << knee << " reversed " << reversed << ": chose "
                               << s.result.bodyLine << (s.result.reversed ? " reversed" : ""));
                CHECK(s.result.bodyLine == "left_foot-right_foot");
                CHECK(s.result.reversed == reversed);
            }
        }
    }
}

TEST_CASE("the automatic choice takes an S drawn from the resting head to a foot as the head line, not a folded arm",
          "[solver]")
{
    // Seen in the GUI: from the front, a gentle S from the top of the head to the left foot went
    // to a hand line (the arm folded up over the head) once its amplitude passed ~30 px, energy
    // (1) alone preferring the arm's extra joints.
    const Character ch = makeMannequin();
    const Camera cam = frontCamera();
    const Viewport vp = testViewport();
    const BodyLine *line = ch.findBodyLine("head-left_foot");
    REQUIRE(line);
    const auto rest = test::linePixels(ch.skeleton, Pose::rest(ch.skeleton), *line, cam, vp);
    const Vec2 head = rest.front(), foot = rest.back();
    const Vec2 along = foot - head, across = Vec2(-along.y(), along.x()).normalized();
    for (double amplitude : {20.0, 40.0, 60.0})
        for (double overshoot : {0.0, 0.1}) { // the stroke as long as the line, or a little longer
            std::vector<Vec2> points;
            for (int i = 0; i <= 60; ++i) {
                const double t = -overshoot + (1 + 2 * overshoot) * i / 60.0;
                points.push_back(head + t * along + amplitude * std::sin(2 * M_PI * t) * across);
            }
            StrokeSolver solver;
            Pose out;
            auto r = solver.solve(ch, makeStroke(points, cam, vp, "auto"), Pose::rest(ch.skeleton), "", out);
            REQUIRE(r.ok());
            INFO("amplitude " << amplitude << " px, overshoot " << overshoot << ": chose " << r->result.bodyLine
                              << (r->result.reversed ? " reversed" : ""));
            CHECK(r->result.bodyLine == "head-left_foot");
            CHECK_FALSE(r->result.reversed);
        }
}

TEST_CASE("an S from the resting head to a foot whose lower bow crosses over the other leg takes the "
          "line that ends where the stroke does",
          "[solver][bodylinechoice]")
{
    // Seen in the GUI: from the front, an S from the head to the left foot whose lower bow swung
    // over the right leg (Fig. 4's stance, hips out to the other side) went to head-right_foot,
    // the legs crossed. Every amplitude did, on every rig, from the front, three-quarter and back.
    std::vector<Character> rigs = {makeMannequin()};
    for (const char *file : {"BVH/01_01.bvh", "BVH/Boxing_Toes.bvh"})
        if (auto rig = loadRig(file))
            rigs.push_back(std::move(*rig));
    int wrong = 0, total = 0;
    for (const Character &ch : rigs) {
        const Pose rest = Pose::rest(ch.skeleton);
        const Vec3 centre(0, 0.5 * ch.height, 0);
        for (double yawDeg : {0.0, 30.0, -30.0, 180.0}) {
            const double yaw = yawDeg * M_PI / 180, distance = 4.6 * ch.height / 1.8;
            const Camera cam = lookAt(centre + distance * Vec3(std::sin(yaw), 0, std::cos(yaw)), centre);
            const Viewport vp = testViewport();
            for (const char *id : {"head-left_foot", "head-right_foot"}) {
                const BodyLine *line = ch.findBodyLine(id);
                REQUIRE(line);
                const auto joints = test::linePixels(ch.skeleton, rest, *line, cam, vp);
                const Vec2 head = joints.front(), foot = joints.back();
                const double length = (foot - head).norm();
                for (double bow : {-1.0, 1.0})
                    for (double amplitude : {0.03, 0.08, 0.15}) {
                        std::vector<Vec2> points;
                        for (int i = 0; i <= 40; ++i) {
                            const double t = i / 40.0;
                            points.push_back(head + t * (foot - head) +
                                             Vec2(bow * amplitude * length * std::sin(2 * M_PI * t), 0));
                        }
                        StrokeSolver solver;
                        Pose out;
                        auto r = solver.solve(ch, makeStroke(points, cam, vp, "auto"), rest, "", out);
                        REQUIRE(r.ok());
                        ++total;
                        if (r->result.bodyLine == id)
                            continue;
                        ++wrong;
                        UNSCOPED_INFO(ch.skeleton.names[0] << " from " << yawDeg << " deg, " << id << ", bow " << bow
                                                           << " x " << amplitude << ": chose " << r->result.bodyLine);
                    }
            }
        }
    }
    INFO(wrong << " of " << total << " strokes took another line");
    CHECK(wrong == 0); // 70 of 240 before the end prior (2026-12-21)
}
