// Limb lines (issue 15, paper §7): one limb or the spine posed without a maximal line.
#include "eval/accuracy.h"
#include "eval/bendcases.h"
#include "solve/limblines.h"
#include "anim/posedata.h"
#include "solve/strokehistory.h"
#include "solvetestutil.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>

using namespace linea;
using namespace linea::test;

namespace {

std::vector<std::string> ids(const std::vector<BodyLine> &lines)
{
    std::vector<std::string> out;
    for (const BodyLine &l : lines)
        out.push_back(l.id);
    return out;
}

/** The largest move of a joint `locked` marks, over the height. */
double lockedMove(const Character &ch, const Pose &before, const Pose &after, const std::vector<unsigned char> &locked)
{
    const auto a = worldPositions(ch.skeleton, before), b = worldPositions(ch.skeleton, after);
    double worst = 0;
    for (int j = 0; j < ch.skeleton.size(); ++j)
        if (locked[j])
            worst = std::max(worst, (a[j] - b[j]).norm() / ch.height);
    return worst;
}

} // namespace

TEST_CASE("a humanoid has six limb lines from the shoulders, hips, neck and pelvis out to the tips", "[limb]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    CHECK(ids(ch.limbLines) == std::vector<std::string>{"left_arm", "right_arm", "left_leg", "right_leg", "neck", "spine"});
    auto first = [&](const char *id) { return sk.names[ch.findBodyLine(id)->joints.front()]; };
    auto last = [&](const char *id) { return sk.names[ch.findBodyLine(id)->joints.back()]; };
    CHECK(first("left_arm") == "LeftArm");
    CHECK(last("left_arm") == "LeftHand_End");
    CHECK(first("right_leg") == "RightUpLeg");
    CHECK(last("right_leg") == "RightToe_End");
    CHECK(first("neck") == "Neck");
    CHECK(first("spine") == "Hips");
    CHECK(last("spine") == "HeadTop_End");
    for (const BodyLine &l : ch.limbLines)
        CHECK(isLimbLineId(l.id));
    for (const BodyLine &l : ch.bodyLines)
        CHECK_FALSE(isLimbLineId(l.id));
}

TEST_CASE("a rig without a humanoid map gets a limb line for every branch out to a leaf", "[limb]")
{
    // A Y: root -> a -> {b -> c, d -> e}.
    Skeleton sk;
    sk.names = {"root", "a", "b", "c", "d", "e"};
    sk.parents = {-1, 0, 1, 2, 1, 4};
    sk.restTranslations = {Vec3(0, 1, 0), Vec3(0, 0.3, 0), Vec3(0.2, 0.2, 0), Vec3(0.2, 0.2, 0), Vec3(-0.2, 0.2, 0),
                           Vec3(-0.2, 0.2, 0)};
    sk.restRotations.assign(6, Quat::Identity());
    const std::vector<BodyLine> limbs = leafLimbLines(sk);
    CHECK(ids(limbs) == std::vector<std::string>{"limb:b", "limb:d"});
    CHECK(limbs[0].joints == std::vector<int>{2, 3});
}

TEST_CASE("a limb line by name moves its limb onto the stroke and nothing else", "[limb][solver]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Camera cam = frontCamera();
    const Vec3 axis = viewingPlaneAxis(cam);
    for (const char *id : {"left_arm", "right_leg", "spine", "neck"}) {
        const BodyLine *limb = ch.findBodyLine(id);
        REQUIRE(limb);
        std::map<std::string, double> angles;
        std::vector<unsigned char> locked;
        limbLocks(sk, limb->joints, locked);
        for (size_t k = 0; k + 1 < limb->joints.size(); ++k)
            if (!locked[limb->joints[k]] && std::string(id) != "spine")
                angles[sk.names[limb->joints[k]]] = k == 0 ? 0.5 : 0.3;
        if (std::string(id) == "spine")
            angles = {{"Spine", 0.2}, {"Spine1", 0.2}, {"Neck", 0.15}};
        const Pose target = viewPlanePose(sk, axis, angles);
        const std::vector<Vec2> drawn = test::linePixels(sk, target, *limb, cam, testViewport());
        StrokeSolver solver(lineOnly());
        Pose solved;
        auto r = solver.solve(ch, makeStroke(drawThrough(drawn, {}), cam, testViewport(), id), Pose::rest(sk), "", solved);
        REQUIRE(r.ok());
        CHECK(r->result.bodyLine == id);
        const std::vector<Vec2> got = test::linePixels(sk, solved, *limb, cam, testViewport());
        double length = 0;
        for (size_t i = 1; i < drawn.size(); ++i)
            length += (drawn[i] - drawn[i - 1]).norm();
        INFO(id << ": joint error " << 100 * meanPixelError(got, drawn) / length << " % of the limb");
        CHECK(meanPixelError(got, drawn) <= 0.02 * length);
        // Every joint but the limb's own stays: the root, the other limbs, the first joint.
        CHECK(lockedMove(ch, Pose::rest(sk), solved, locked) < 1e-9);
        CHECK((solved.root - Pose::rest(sk).root).norm() < 1e-12);
    }
}

TEST_CASE("Auto poses a limb when the stroke starts at its first joint, and a full line otherwise", "[limb][solver]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Camera cam = frontCamera();
    const Vec3 axis = viewingPlaneAxis(cam);
    const BodyLine *arm = ch.findBodyLine("left_arm");
    const Pose target = viewPlanePose(sk, axis, {{"LeftArm", 0.9}, {"LeftForeArm", 0.6}});
    const std::vector<Vec2> drawn = test::linePixels(sk, target, *arm, cam, testViewport());
    StrokeSolver solver(lineOnly());
    Pose solved;
    auto r = solver.solve(ch, makeStroke(drawThrough(drawn, {}), cam, testViewport()), Pose::rest(sk), "", solved);
    REQUIRE(r.ok());
    CHECK(r->result.bodyLine == "left_arm");

    // The same bend drawn from the head through the arm is a line of action.
    const BodyLine *line = ch.findBodyLine("head-left_hand");
    const std::vector<Vec2> whole = test::linePixels(sk, target, *line, cam, testViewport());
    r = solver.solve(ch, makeStroke(drawThrough(whole, {}), cam, testViewport()), Pose::rest(sk), "", solved);
    REQUIRE(r.ok());
    CHECK(r->result.bodyLine == "head-left_hand");
}

TEST_CASE("a limb stroke is no line of action: the next secondary stroke still holds the line drawn before", "[limb][solver]")
{
    const Character ch = makeMannequin();
    const Skeleton &sk = ch.skeleton;
    const Camera cam = frontCamera();
    const Vec3 axis = viewingPlaneAxis(cam);
    const Pose bent = viewPlanePose(sk, axis, {{"Spine", 0.15}, {"Spine1", 0.15}, {"LeftUpLeg", -0.2}, {"RightArm", -0.7}});
    auto strokeOf = [&](const char *line, const char *asked, StrokeKind kind) {
        return makeStroke(drawThrough(test::linePixels(sk, bent, *ch.findBodyLine(line), cam, testViewport()), {}),
                          cam, testViewport(), asked, kind);
    };
    Project project;
    project.floor = false;
    Keyframe key;
    key.frame = 0;
    key.strokes = {strokeOf("head-left_foot", "head-left_foot", StrokeKind::LineOfAction),
                   strokeOf("right_arm", "right_arm", StrokeKind::LineOfAction),
                   strokeOf("left_hand-right_hand", "left_hand-right_hand", StrokeKind::Secondary)};
    project.keyframes.push_back(key);
    REQUIRE(solveKeyframes(project, ch).ok());
    const Keyframe &k = project.keyframes[0];
    REQUIRE(k.strokes[1].result);
    CHECK(k.strokes[1].result->bodyLine == "right_arm");
    // Replayed the way the canvas solved it: the secondary kept the head-to-foot line still.
    Project again = project;
    again.keyframes[0].strokes.pop_back();
    REQUIRE(solveKeyframes(again, ch).ok());
    const Pose before = toPose(sk, *again.keyframes[0].pose);
    const Pose after = toPose(sk, *k.pose);
    const auto a = worldPositions(sk, before), b = worldPositions(sk, after);
    for (int j : ch.findBodyLine("head-left_foot")->joints)
        CHECK((a[j] - b[j]).norm() < 1e-6 * ch.height);
}

TEST_CASE("limb lines meet the full lines' bars on traced bends, better than the plain reference", "[limb][accuracy]")
{
    std::vector<Character> rigs{makeMannequin()};
    for (const char *file : {"/BVH/01_01.bvh", "/BVH/Boxing_Toes.bvh"}) {
        const std::string path = std::string(LINEA_ASSIMP_MODELS) + file;
        if (std::filesystem::exists(path))
            rigs.push_back(importCharacter(path).value());
    }
    std::vector<BendCase> cases;
    std::vector<CaseFigures> ours, ourAuto, plain;
    std::map<std::string, std::vector<double>> perLimb; // unscaled strokes' joint errors by limb id
    SolveOptions plainOptions = SolveOptions::reference();
    plainOptions.floor = false;
    plainOptions.jointLimits = false;
    for (size_t r = 0; r < rigs.size(); ++r) {
        const auto c = makeLimbCases(rigs[r], 60, 77u + unsigned(r));
        StrokeSolver solver(lineOnly()), reference(plainOptions);
        auto append = [](std::vector<CaseFigures> &to, std::vector<CaseFigures> from) {
            to.insert(to.end(), from.begin(), from.end());
        };
        const std::vector<CaseFigures> fixed = solveCases(solver, rigs[r], c, false);
        for (size_t i = 0; i < c.size(); ++i)
            if (c[i].scale == 1.0)
                perLimb[caseLine(rigs[r], c[i]).id].push_back(fixed[i].jointError);
        append(ours, fixed);
        append(ourAuto, solveCases(solver, rigs[r], c, true));
        append(plain, solveCases(reference, rigs[r], c, false));
        cases.insert(cases.end(), c.begin(), c.end());
    }
    const AccuracySummary f = summarise(cases, ours), a = summarise(cases, ourAuto), p = summarise(cases, plain);
    INFO(f.cases << " limb strokes: joint error " << 100 * f.errMedian << " % / p90 " << 100 * f.errP90
                 << " % (reference " << 100 * p.errMedian << " %), adherence " << 100 * f.adherenceMedian
                 << " %, Auto right " << 100 * a.autoRight << " % of " << a.distinguishable << ", worse than rest "
                 << f.worseThanRest);
    // Measured (gcc, three rigs, 180 strokes): 0.65 % / 1.56 %, reference 1.85 %; Auto 100 %.
    // Issue 15's bars are 1 % / 3 %; before the limb corners (PoseSolverOptions::limbCornerTangent)
    // it measured 1.02 % / 2.63 %, the neck 2 % and the legs 1.5 %.
    CHECK(f.errMedian <= 0.008);
    CHECK(f.errP90 <= 0.02);
    for (const auto &[id, errors] : perLimb) {
        INFO(id << ": median joint error " << 100 * percentile(errors, 0.5) << " % of " << errors.size() << " strokes");
        CHECK(percentile(errors, 0.5) <= 0.012);
    }
    CHECK(f.errMedian < p.errMedian);
    CHECK(f.tangentExcess <= 2.0);
    CHECK(f.adherenceMedian <= 0.01);
    CHECK(f.adherenceP90 <= 0.03);
    CHECK(a.autoRight >= 0.9);
    CHECK(f.worseThanRest == 0);
    CHECK(f.outsideMoveMax < 1e-9); // nothing outside the limb moves
}
