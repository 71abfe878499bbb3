// Issue 12's bars on a fixed, seeded set of traced strokes: the paper's solver against the plain
// reference on the same cases, on the mannequin, CMU 01_01, Boxing_Toes and a humanoid the solver
// was never tuned on (BCN_Epileptic.X), plus the paper's Fig. 4 S-curve and a scaled stroke.
// Accuracy only: nothing here depends on time.
#include "eval/accuracy.h"
#include "eval/bendcases.h"
#include "solvetestutil.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <optional>

using namespace linea;
using namespace linea::test;

namespace {

std::optional<Character> loadRig(const std::string &relative)
{
    const std::string path = std::string(LINEA_ASSIMP_MODELS) + "/" + relative;
    if (!std::filesystem::exists(path))
        return std::nullopt;
    auto c = importCharacter(path);
    if (!c.ok() || !c->humanoid)
        return std::nullopt;
    return std::move(c.value());
}

struct Figures {
    AccuracySummary paper, reference, paperAuto;
};

Figures measure(const Character &ch, int count, unsigned seed)
{
    const std::vector<BendCase> cases = makeBendCases(ch, count, seed);
    StrokeSolver paper, reference(SolveOptions::reference());
    Figures f;
    f.paper = summarise(cases, solveCases(paper, ch, cases, false));
    f.paperAuto = summarise(cases, solveCases(paper, ch, cases, true));
    f.reference = summarise(cases, solveCases(reference, ch, cases, false));
    return f;
}

void checkBars(const char *rig, const Figures &f)
{
    INFO(rig << ": joint error median " << 100 * f.paper.errMedian << " % (reference " << 100 * f.reference.errMedian
             << " %), p90 " << 100 * f.paper.errP90 << " %, tangent excess " << f.paper.tangentExcess
             << " deg, adherence " << 100 * f.paper.adherenceMedian << " % / p90 " << 100 * f.paper.adherenceP90
             << " %, Auto right " << 100 * f.paperAuto.autoRight << " %, worse than rest " << f.paper.worseThanRest
             << ", scaled error " << 100 * f.paper.errScaledMedian << " % (reference "
             << 100 * f.reference.errScaledMedian << " %)");
    CHECK(f.paper.errMedian <= 0.01);
    CHECK(f.paper.errP90 <= 0.03);
    CHECK(f.paper.tangentExcess <= 2.0);
    CHECK(f.paper.adherenceMedian <= 0.01);
    CHECK(f.paper.adherenceP90 <= 0.03);
    CHECK(f.paperAuto.autoRight >= 0.9);
    CHECK(f.paper.worseThanRest == 0);
}

} // namespace

TEST_CASE("the paper's solver meets issue 12's bars on traced bends of every body line", "[solver][accuracy]")
{
    std::vector<std::pair<std::string, Character>> rigs;
    rigs.emplace_back("mannequin", makeMannequin());
    for (const char *file : {"BVH/01_01.bvh", "BVH/Boxing_Toes.bvh", "X/BCN_Epileptic.X"}) {
        if (auto c = loadRig(file))
            rigs.emplace_back(file, std::move(*c));
        else
            WARN("skipped: " << file << " is missing (Debian package assimp-testmodels)");
    }
    AccuracySummary scaledPaper, scaledReference;
    std::vector<double> paperScaled, referenceScaled;
    for (size_t r = 0; r < rigs.size(); ++r) {
        const Figures f = measure(rigs[r].second, 40, 4242u + unsigned(r));
        checkBars(rigs[r].first.c_str(), f);
        paperScaled.push_back(f.paper.errScaledMedian);
        referenceScaled.push_back(f.reference.errScaledMedian);
    }
    // The warp exists for strokes longer or shorter than the body (§3): there it beats the plain
    // proportional correspondence, rig by rig.
    for (size_t r = 0; r < rigs.size(); ++r) {
        INFO(rigs[r].first << ": scaled-stroke error " << 100 * paperScaled[r] << " %, reference "
                           << 100 * referenceScaled[r] << " %");
        CHECK(paperScaled[r] < referenceScaled[r]);
    }
}

TEST_CASE("Fig. 4's S-curve from head to foot, front view, gives the stance that drew it", "[solver][accuracy]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Camera cam = frontCamera();
    const Vec3 axis = viewingPlaneAxis(cam);
    // The spine leans one way, the leg the other: an S through the hip and the knee.
    const Pose target = viewPlanePose(sk, axis,
                                      {{"Spine", 0.18}, {"Spine1", 0.15}, {"Neck", 0.12}, {"LeftUpLeg", -0.25},
                                       {"LeftLeg", 0.3}});
    const BodyLine *line = ch.findBodyLine("head-left_foot");
    REQUIRE(line);
    const std::vector<Vec2> drawn = projectJoints(sk, target, line->joints, cam, testViewport());
    for (const char *asked : {"head-left_foot", "auto"}) {
        StrokeSolver solver;
        Pose solved;
        auto r = solver.solve(ch, makeStroke(drawThrough(drawn, {}), cam, testViewport(), asked), Pose::rest(sk), "",
                              solved);
        REQUIRE(r.ok());
        CHECK(r->result.bodyLine == "head-left_foot");
        // Every joint of the line lands on the joint that drew it, to 1 % of the line's length.
        const std::vector<Vec2> got = projectJoints(sk, solved, line->joints, cam, testViewport());
        double length = 0;
        for (size_t i = 1; i < drawn.size(); ++i)
            length += (drawn[i] - drawn[i - 1]).norm();
        INFO(asked << ": mean joint error " << 100 * meanPixelError(got, drawn) / length << " % of the line");
        CHECK(meanPixelError(got, drawn) <= 0.01 * length);
    }
}
