// Issue 12, section 4, on a fixed, seeded set: secondary strokes (bends of an arm line or the
// other leg, the keyframe's line of action locked) solved as the app solves a Shift + drag
// (default options, floor on), and strokes that must not turn the character upside down, on the
// mannequin, CMU 01_01 and BCN_Epileptic.X (a rig the solver was never tuned on). Accuracy only.
#include "eval/accuracy.h"
#include "eval/bendcases.h"
#include "eval/secondary.h"
#include "eval/upsidedown.h"
#include "solvetestutil.h"
#include "testrigs.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <optional>

using namespace linea;
using namespace linea::test;

namespace {

std::vector<std::pair<std::string, Character>> rigs()
{
    std::vector<std::pair<std::string, Character>> out;
    out.emplace_back("mannequin", makeMannequin());
    for (const char *file : {"BVH/01_01.bvh", "X/BCN_Epileptic.X"}) {
        const bool x = std::string(file).starts_with("X/");
        if (auto c = loadRig(file, x ? kEpilepticExtremities : std::map<std::string, std::string>{}))
            out.emplace_back(file, std::move(*c));
        else
            WARN("skipped: " << file << " is missing (Debian package assimp-testmodels)");
    }
    return out;
}

template <class T> void append(std::vector<T> &to, const std::vector<T> &from)
{
    to.insert(to.end(), from.begin(), from.end());
}

} // namespace

TEST_CASE("secondary strokes follow the line drawn and move nothing outside their chain", "[solver][accuracy]")
{
    std::vector<BendCase> cases;
    std::vector<CaseFigures> fixed, chosen;
    for (const auto &[name, ch] : rigs()) {
        const std::vector<BendCase> c = makeSecondaryCases(ch, 70, 77u + unsigned(cases.size()));
        REQUIRE(c.size() == 70);
        // The app's options: floor on, the keyframe's line of action locked; no joint limits, as
        // the generated bends fold knees and elbows backwards as often as forwards.
        SolveOptions options;
        options.jointLimits = false;
        StrokeSolver app(options);
        const auto f = solveCases(app, ch, c, false), a = solveCases(app, ch, c, true);
        const AccuracySummary one = summarise(c, a);
        INFO(name << ": Auto right " << 100 * one.autoRight << " % of " << one.distinguishable);
        CHECK(one.autoRight >= 0.85);
        append(cases, c);
        append(fixed, f);
        append(chosen, a);
    }
    const AccuracySummary f = summarise(cases, fixed), a = summarise(cases, chosen);
    INFO(f.cases << " secondary cases: joint error median " << 100 * f.errMedian << " %, p90 " << 100 * f.errP90
                 << " % of the moved part (" << 100 * f.errLineMedian << " % / " << 100 * f.errLineP90
                 << " % of the line), tangent excess " << f.tangentExcess << " deg, adherence " << 100 * f.adherenceMedian
                 << " % / p90 " << 100 * f.adherenceP90 << " %, Auto right " << 100 * a.autoRight << " % of "
                 << a.distinguishable << ", outside the chain " << 100 * std::max(f.outsideMoveMax, a.outsideMoveMax)
                 << " % of the line, shoulders into the head " << f.shoulderIntoHead + a.shoulderIntoHead);
    CHECK(f.tangentExcess <= 2.0);
    CHECK(f.adherenceMedian <= 0.01);
    CHECK(f.adherenceP90 <= 0.03);
    CHECK(a.autoRight >= 0.9);
    // Nothing outside the moved chain moves (1e-4 of the line: rounding of the pose's rewrite).
    CHECK(f.outsideMoveMax <= 1e-4);
    CHECK(a.outsideMoveMax <= 1e-4);
    CHECK(f.shoulderIntoHead == 0);
    CHECK(a.shoulderIntoHead == 0);
    // Issue 12's joint error (over the generating line's projected length): its bars.
    CHECK(f.errLineMedian <= 0.01);
    CHECK(f.errLineP90 <= 0.03);
    // Over the moved part's length alone (an arm is a third of head to hand) the same bars are not
    // met yet, so only bounded here (docs/solver.md, "Known gaps": the traced stroke rounds the
    // hairpin where a spine meets a clavicle, and the free arm slides along it).
    CHECK(f.errMedian <= 0.025);
    CHECK(f.errP90 <= 0.07);
}

TEST_CASE("a clavicle shrugging the shoulder into the head is caught", "[solver][accuracy]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Pose rest = Pose::rest(sk);
    const Vec3 front = viewingPlaneAxis(frontCamera());
    // The left clavicle turned up about the view axis: the shoulder rises towards the ear.
    for (double sign : {1.0, -1.0}) {
        const Pose shrug = viewPlanePose(sk, front, {{"LeftShoulder", sign * 0.6}});
        const Pose slight = viewPlanePose(sk, front, {{"LeftShoulder", sign * 0.05}});
        const bool up = shoulderIntoHead(ch, rest, rest, shrug);
        const bool down = shoulderIntoHead(ch, rest, rest, viewPlanePose(sk, front, {{"LeftShoulder", -sign * 0.6}}));
        CHECK(up != down); // one way lifts it into the head, the other drops it
        CHECK_FALSE(shoulderIntoHead(ch, rest, rest, slight));
        // A generating pose that shrugs as much is no failure of the solve that reached it.
        const Pose into = up ? shrug : viewPlanePose(sk, front, {{"LeftShoulder", -sign * 0.6}});
        CHECK_FALSE(shoulderIntoHead(ch, rest, into, into));
    }
    CHECK_FALSE(shoulderIntoHead(ch, rest, rest, rest));
}

TEST_CASE("a character stood on its head is caught unless the stroke asks for it", "[solver][accuracy]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Pose rest = Pose::rest(sk);
    const Camera cam = frontCamera();
    const BodyLine *line = ch.findBodyLine("head-left_foot");
    REQUIRE(line);
    Stroke straight;
    straight.camera = cam;
    straight.viewport = testViewport();
    straight.points = test::linePixels(sk, rest, *line, cam, testViewport());
    const Pose flipped = viewPlanePose(sk, viewingPlaneAxis(cam), {{"Hips", M_PI}});
    const StrokeResult took{"head-left_foot", true, 0, {}};
    CHECK(torsoTurnDeg(ch, rest, flipped) > 170);
    CHECK(turnedOverUnasked(ch, straight, rest, flipped, took));
    CHECK_FALSE(turnedOverUnasked(ch, straight, rest, rest, took));
    // A hook both ways (an arch, both ends pointing down): the head hangs whichever end it takes.
    Stroke arch = straight;
    arch.points.clear();
    for (int i = 0; i <= 40; ++i) {
        const double t = M_PI * i / 40.0;
        arch.points.push_back(Vec2(640 - 200 * std::cos(t), 500 - 250 * std::sin(t)));
    }
    CHECK(strokeAsksToTurnOver(ch, arch, rest, took));
    CHECK_FALSE(turnedOverUnasked(ch, arch, rest, flipped, took));
}

TEST_CASE("no stroke turns the character upside down unless its shape asks for it", "[solver][accuracy]")
{
    int solves = 0, unasked = 0;
    for (const auto &[name, ch] : rigs()) {
        StrokeSolver app;
        // The bench's kinds of strokes: bends of every line (the line given and Auto), secondary
        // bends, and random strokes over, beside and around the character drawn either way.
        const std::vector<BendCase> bends = makeBendCases(ch, 40, 91u), secondary = makeSecondaryCases(ch, 30, 92u);
        int here = 0;
        for (const auto *set : {&bends, &secondary})
            for (bool autoLine : {false, true})
                for (const CaseFigures &f : solveCases(app, ch, *set, autoLine))
                    here += f.turnedOverUnasked ? 1 : 0;
        const TurnOverCount random = countTurnOvers(app, ch, randomStrokes(ch, 120, 93u), false, 94u);
        INFO(name << ": " << here << " of the traced strokes and " << random.unasked << " of " << random.solved
                  << " random strokes turned it over unasked (" << random.turnedOver << " turned over, "
                  << random.refused << " refused)");
        CHECK(here == 0);
        CHECK(random.unasked == 0);
        CHECK(random.solved >= 100);
        solves += 2 * int(bends.size() + secondary.size()) + random.solved;
        unasked += here + random.unasked;
    }
    INFO(solves << " solves");
    CHECK(unasked == 0);
}
