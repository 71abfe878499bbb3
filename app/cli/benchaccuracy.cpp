// linea-cli bench, accuracy section: the paper's solver and the plain reference on the same
// traced strokes (issue 12; docs/solver.md, "Measuring").
#include "cli/bench.h"

#include "eval/accuracy.h"
#include "eval/reach.h"
#include "eval/upsidedown.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace linea::cli {

namespace {

struct Rig {
    std::string name;
    Character character;
};

std::string modelsDir()
{
    if (const char *env = std::getenv("LINEA_ASSIMP_MODELS"))
        return env;
    return "/usr/share/assimp/models";
}

/** The mannequin, and the two real rigs of assimp-testmodels when installed. */
std::vector<Rig> benchRigs(nlohmann::ordered_json &out)
{
    std::vector<Rig> rigs;
    rigs.push_back({"mannequin", makeMannequin()});
    std::string missing;
    for (const auto &[name, file] : {std::pair{"cmu_01_01", "BVH/01_01.bvh"}, std::pair{"boxing_toes", "BVH/Boxing_Toes.bvh"}}) {
        const std::filesystem::path path = std::filesystem::path(modelsDir()) / file;
        if (!std::filesystem::exists(path)) {
            missing += std::string(missing.empty() ? "" : ", ") + path.string();
            continue;
        }
        auto c = importCharacter(path);
        if (c)
            rigs.push_back({name, std::move(c.value())});
        else
            missing += std::string(missing.empty() ? "" : ", ") + c.message();
    }
    if (!missing.empty())
        out["accuracy_note"] = "not measured on: " + missing + " (Debian package assimp-testmodels)";
    return rigs;
}

void put(nlohmann::ordered_json &out, const std::string &prefix, const AccuracySummary &s, double autoRight)
{
    out[prefix + "err_median"] = s.errMedian;
    out[prefix + "err_p90"] = s.errP90;
    out[prefix + "err_scaled_median"] = s.errScaledMedian;
    out[prefix + "tangent_excess"] = s.tangentExcess;
    out[prefix + "adherence_median"] = s.adherenceMedian;
    out[prefix + "adherence_p90"] = s.adherenceP90;
    out[prefix + "worse_than_rest"] = s.worseThanRest;
    out[prefix == "acc_" ? std::string("auto_right") : prefix + "auto_right"] = autoRight;
}

struct Pass {
    std::vector<BendCase> cases;
    std::vector<CaseFigures> fixed, chosen;
};

void appendPass(Pass &all, const Pass &p)
{
    all.cases.insert(all.cases.end(), p.cases.begin(), p.cases.end());
    all.fixed.insert(all.fixed.end(), p.fixed.begin(), p.fixed.end());
    all.chosen.insert(all.chosen.end(), p.chosen.begin(), p.chosen.end());
}

Pass runPass(const SolveOptions &options, const Character &ch, const std::vector<BendCase> &cases)
{
    StrokeSolver solver(options);
    Pass p;
    p.cases = cases;
    p.fixed = solveCases(solver, ch, cases, false);
    p.chosen = solveCases(solver, ch, cases, true);
    return p;
}

void printRig(const std::string &rig, const std::string &which, const Pass &p)
{
    const AccuracySummary f = summarise(p.cases, p.fixed), a = summarise(p.cases, p.chosen);
    std::cerr << rig << " " << which << ": err " << 100 * f.errMedian << " % / p90 " << 100 * f.errP90
              << " %, scaled " << 100 * f.errScaledMedian << " %, tangent " << f.tangentExcess << " deg, adherence "
              << 100 * f.adherenceMedian << " % / p90 " << 100 * f.adherenceP90 << " %, worse " << f.worseThanRest
              << ", auto right " << 100 * a.autoRight << " % of " << a.distinguishable << " (auto err "
              << 100 * a.errMedian << " %), fixed " << f.msMedian << " ms, auto " << a.msMedian << " ms\n";
}

using ReachTargets = std::vector<std::pair<const Character *, Pose>>;

/** Median final error and the share within 5 % of the height, over reach targets. */
std::pair<double, double> reachFinals(const SolveOptions &options, const ReachTargets &targets, const ReachOptions &ro)
{
    StrokeSolver solver(options);
    std::vector<double> finals;
    for (const auto &[ch, target] : targets)
        finals.push_back(reachTarget(solver, *ch, target, ro).posableFinalError);
    const double within = double(std::count_if(finals.begin(), finals.end(), [](double e) { return e <= 0.05; }));
    return {percentile(finals, 0.5), finals.empty() ? 0.0 : within / double(finals.size())};
}

/** Reach figures (median error after each stroke, within 5 %) for one solver over the targets. */
void putReach(nlohmann::ordered_json &out, const std::string &prefix, const SolveOptions &options,
              const ReachTargets &targets, bool verbose)
{
    StrokeSolver solver(options);
    std::vector<std::vector<double>> after(6);
    std::vector<double> finals, posable, adherence;
    for (const auto &[ch, target] : targets) {
        const ReachResult r = reachTarget(solver, *ch, target);
        posable.push_back(r.posableFinalError);
        for (size_t k = 0; k < r.errorAfter.size() && k < after.size(); ++k)
            after[k].push_back(r.errorAfter[k]);
        finals.push_back(r.finalError());
        adherence.insert(adherence.end(), r.adherenceAfter.begin(), r.adherenceAfter.end());
    }
    if (finals.empty())
        return;
    for (size_t k = 0; k < after.size(); ++k)
        out[prefix + "reach_err_" + std::to_string(k + 1)] = percentile(after[k], 0.5);
    out[prefix + "reach_err_6"] = percentile(finals, 0.5);
    const double within = double(std::count_if(finals.begin(), finals.end(), [](double e) { return e <= 0.05; }));
    out[prefix + "reach_within5_6"] = within / double(finals.size());
    // Issue 26: the same over the joints strokes pose (not the fingers or a face riding with a
    // line's end, which no stroke bends by design).
    out[prefix + "reach_posable_err_6"] = percentile(posable, 0.5);
    out[prefix + "reach_posable_within5_6"] =
        double(std::count_if(posable.begin(), posable.end(), [](double e) { return e <= 0.05; })) / double(posable.size());
    // Issue 12: adherence on real mocap frames (each of the six strokes, as solved).
    out[prefix + "reach_adherence_median"] = percentile(adherence, 0.5);
    out[prefix + "reach_adherence_p90"] = percentile(adherence, 0.9);
    if (verbose)
        std::cerr << prefix << "reach: median " << 100 * percentile(finals, 0.5) << " % of height, "
                  << 100 * within / double(finals.size()) << " % within 5 %, over " << finals.size() << " targets\n";
}

/**
 * Secondary strokes as the app solves a Shift + drag (StrokeController, appendStroke): the app's
 * options (floor on), the keyframe's line of action locked, the line asked for or Auto.
 */
void putSecondary(nlohmann::ordered_json &out, const std::vector<Rig> &rigs, int perRig, bool verbose,
                  int &turnedOver)
{
    Pass all;
    SolveOptions app;
    app.jointLimits = false; // the generated bends fold knees and elbows either way
    for (size_t r = 0; r < rigs.size(); ++r) {
        const Pass p = runPass(app, rigs[r].character, makeSecondaryCases(rigs[r].character, perRig, 1313u + unsigned(r)));
        if (verbose)
            printRig(rigs[r].name, "secondary", p);
        appendPass(all, p);
    }
    const AccuracySummary f = summarise(all.cases, all.fixed), a = summarise(all.cases, all.chosen);
    out["sec_cases"] = f.cases;
    out["sec_err_median"] = f.errMedian;
    out["sec_err_p90"] = f.errP90;
    // Issue 12's definition: the same joints' error over the whole line's projected length.
    out["sec_err_line_median"] = f.errLineMedian;
    out["sec_err_line_p90"] = f.errLineP90;
    out["sec_tangent_excess"] = f.tangentExcess;
    out["sec_adherence_median"] = f.adherenceMedian;
    out["sec_adherence_p90"] = f.adherenceP90;
    out["sec_auto_right"] = a.autoRight;
    out["sec_outside_moved_max"] = std::max(f.outsideMoveMax, a.outsideMoveMax);
    out["sec_shoulder_into_head"] = f.shoulderIntoHead + a.shoulderIntoHead;
    out["sec_worse_than_rest"] = f.worseThanRest;
    out["sec_worse_than_rest_line"] = f.worseThanRestLine;
    out["sec_solve_fixed_ms"] = f.msMedian;
    out["sec_solve_auto_ms"] = a.msMedian;
    turnedOver += f.turnedOverUnasked + a.turnedOverUnasked;
}

/** Random strokes over, beside and around the character, solved as the app would: Auto, or a line picked. */
TurnOverCount randomTurnOvers(const std::vector<Rig> &rigs, int perRig, bool pickedLines, bool verbose)
{
    TurnOverCount all;
    StrokeSolver solver;
    for (size_t r = 0; r < rigs.size(); ++r) {
        const Character &ch = rigs[r].character;
        const TurnOverCount c =
            countTurnOvers(solver, ch, randomStrokes(ch, perRig, 1414u + unsigned(r)), pickedLines, 7u + unsigned(r));
        if (verbose)
            std::cerr << rigs[r].name << " random strokes" << (pickedLines ? ", a line picked: " : ", Auto: ")
                      << c.solved << " solved, " << c.refused << " refused, " << c.turnedOver << " turned over, "
                      << c.unasked << " of them unasked\n";
        all.solved += c.solved;
        all.refused += c.refused;
        all.turnedOver += c.turnedOver;
        all.unasked += c.unasked;
    }
    return all;
}

/** The mocap clip a bench rig's reach targets come from ("" for a rig without one). */
std::string reachClip(const std::string &rig)
{
    return rig == "cmu_01_01" ? "BVH/01_03.bvh" : rig == "boxing_toes" ? "BVH/Boxing_Toes.bvh" : "";
}

/**
 * `perClip` frames of each rig's clip on it: spread evenly (seed 0, the bench's own frames), or
 * drawn at random from the whole clip by `seed`.
 */
ReachTargets reachTargets(const std::vector<Rig> &rigs, int perClip, unsigned seed)
{
    ReachTargets targets;
    for (const Rig &rig : rigs) {
        const std::string clipFile = reachClip(rig.name);
        if (clipFile.empty())
            continue;
        auto clip = readBvh(std::filesystem::path(modelsDir()) / clipFile);
        if (!clip)
            continue;
        for (Pose &p : seed ? mocapTargets(rig.character, *clip, perClip, seed) : mocapTargets(rig.character, *clip, perClip))
            targets.emplace_back(&rig.character, std::move(p));
    }
    return targets;
}

/**
 * Issue 26, item 6: the reach protocol on frames drawn at random from the whole of each clip,
 * three seeds (frames and tracing noise), none of them the frames the rules were tuned on.
 * Figures per seed, their spread, and the worst seed's; errors over the joints strokes pose
 * (ReachResult::posableFinalError).
 */
void putReachAnyFrames(nlohmann::ordered_json &out, const SolveOptions &paper, const SolveOptions &reference,
                       const std::vector<Rig> &rigs, const BenchOptions &options)
{
    const std::array<unsigned, 3> seeds{101u, 202u, 303u};
    const int perClip = options.quick ? 4 : 24;
    double worstMedian = 0, worstWithin = 1, bestMedian = 1e300, refWorstMedian = 0;
    int frames = 0;
    for (unsigned seed : seeds) {
        const ReachTargets targets = reachTargets(rigs, perClip, seed);
        if (targets.empty())
            return;
        ReachOptions ro;
        ro.seed = seed;
        const auto [median, within] = reachFinals(paper, targets, ro);
        const auto [refMedian, refWithin] = reachFinals(reference, targets, ro);
        const std::string key = "reach_any_" + std::to_string(seed);
        out[key + "_median"] = median;
        out[key + "_within5"] = within;
        out["ref_" + key + "_median"] = refMedian;
        out["ref_" + key + "_within5"] = refWithin;
        worstMedian = std::max(worstMedian, median);
        bestMedian = std::min(bestMedian, median);
        worstWithin = std::min(worstWithin, within);
        refWorstMedian = std::max(refWorstMedian, refMedian);
        frames = int(targets.size());
        if (options.verbose)
            std::cerr << "reach, any frames, seed " << seed << ": median " << 100 * median << " %, "
                      << 100 * within << " % within 5 % (reference " << 100 * refMedian << " %), over "
                      << targets.size() << " frames\n";
    }
    out["reach_any_frames"] = frames;
    out["reach_any_worst_median"] = worstMedian;
    out["reach_any_worst_within5"] = worstWithin;
    out["reach_any_median_spread"] = worstMedian - bestMedian;
    out["ref_reach_any_worst_median"] = refWorstMedian;
}

} // namespace

void benchAccuracy(const BenchOptions &options, nlohmann::ordered_json &out)
{
    const std::vector<Rig> rigs = benchRigs(out);
    const int perRig = std::max(1, (options.cases + int(rigs.size()) - 1) / int(rigs.size()));
    // Issue 12's figures are problem (1)'s: both solvers without the floor and contacts (issue
    // 13), whose targets float or sink by the generator's root shift. "grounded_": the paper's
    // solver as the app runs it, floor and contacts on, on the same strokes.
    // Nor joint limits (issue 27): the generator bends knees and elbows backwards as often as forwards.
    SolveOptions free, freeReference = SolveOptions::reference();
    free.floor = freeReference.floor = false;
    free.jointLimits = freeReference.jointLimits = false;
    Pass paper, reference, grounded;
    for (size_t r = 0; r < rigs.size(); ++r) {
        const Character &ch = rigs[r].character;
        const auto cases = makeBendCases(ch, perRig, 1213u + unsigned(r));
        const Pass p = runPass(free, ch, cases);
        const Pass q = runPass(freeReference, ch, cases);
        const Pass g = runPass(SolveOptions{}, ch, cases);
        if (options.verbose) {
            printRig(rigs[r].name, "paper", p);
            printRig(rigs[r].name, "reference", q);
            printRig(rigs[r].name, "grounded", g);
        }
        appendPass(paper, p);
        appendPass(reference, q);
        appendPass(grounded, g);
    }
    const AccuracySummary pf = summarise(paper.cases, paper.fixed), pa = summarise(paper.cases, paper.chosen);
    const AccuracySummary rf = summarise(reference.cases, reference.fixed),
                          ra = summarise(reference.cases, reference.chosen);
    const AccuracySummary gf = summarise(grounded.cases, grounded.fixed), ga = summarise(grounded.cases, grounded.chosen);
    out["accuracy_cases"] = pf.cases;
    put(out, "acc_", pf, pa.autoRight);
    put(out, "ref_", rf, ra.autoRight);
    put(out, "grounded_", gf, ga.autoRight);
    out["grounded_solve_fixed_ms"] = gf.msMedian;
    out["grounded_solve_auto_ms"] = ga.msMedian;
    out["accuracy_solve_fixed_ms"] = pf.msMedian;
    out["accuracy_solve_auto_ms"] = pa.msMedian;
    out["ref_solve_fixed_ms"] = rf.msMedian;

    // Issue 12, section 4: secondary strokes, and no stroke turning the character over unasked
    // (the app's solver: the grounded pass, the secondary strokes, random strokes).
    int turnedOver = gf.turnedOverUnasked + ga.turnedOverUnasked;
    putSecondary(out, rigs, perRig, options.verbose, turnedOver);
    const TurnOverCount random = randomTurnOvers(rigs, 2 * perRig, false, options.verbose);
    out["upside_down"] = turnedOver + random.unasked;
    out["upside_down_strokes"] = gf.cases + ga.cases + int(out["sec_cases"]) * 2 + random.solved;
    out["random_strokes_refused"] = random.refused;
    // The same random strokes on a line picked at random: a foot-to-foot line asked of a stroke
    // drawn up the whole body can only split the legs, the torso across.
    const TurnOverCount picked = randomTurnOvers(rigs, 2 * perRig, true, options.verbose);
    out["upside_down_line_picked"] = picked.unasked;
    out["upside_down_line_picked_strokes"] = picked.solved;

    // Limb lines (issue 15): bends of one limb from rest, the same figures as full lines.
    Pass limbs, limbsReference;
    for (size_t r = 0; r < rigs.size(); ++r) {
        const Character &ch = rigs[r].character;
        const auto cases = makeLimbCases(ch, std::max(1, perRig / 2), 77u + unsigned(r));
        appendPass(limbs, runPass(free, ch, cases));
        appendPass(limbsReference, runPass(freeReference, ch, cases));
    }
    const AccuracySummary lf = summarise(limbs.cases, limbs.fixed), la = summarise(limbs.cases, limbs.chosen);
    const AccuracySummary lr = summarise(limbsReference.cases, limbsReference.fixed);
    out["limb_cases"] = lf.cases;
    put(out, "limb_", lf, la.autoRight);
    put(out, "limb_ref_", lr, summarise(limbsReference.cases, limbsReference.chosen).autoRight);
    out["limb_outside_move_max"] = lf.outsideMoveMax;
    out["limb_solve_fixed_ms"] = lf.msMedian;
    out["limb_solve_auto_ms"] = la.msMedian;
    if (options.verbose)
        std::cerr << "limb lines: err " << 100 * lf.errMedian << " % / p90 " << 100 * lf.errP90 << " %, auto right "
                  << 100 * la.autoRight << " % of " << la.distinguishable << ", reference " << 100 * lr.errMedian
                  << " %\n";

    // Real poses: CMU 01_03 on 01_01's skeleton, Boxing_Toes on its own.
    const ReachTargets targets = reachTargets(rigs, options.quick ? 3 : 12, 0);
    out["reach_targets"] = int(targets.size());
    // Issue 12's protocol compares problem (1) with an ideal solver of the same unknowns: no
    // floor, no contacts (free, above). "grounded_": the same strokes with both on.
    // Real poses bend knees and elbows as bodies do: the joint limits (issue 27) stay on, as in
    // solver_figures_tests' reach test.
    SolveOptions real = free, realReference = freeReference;
    real.jointLimits = realReference.jointLimits = true;
    putReach(out, "", real, targets, options.verbose);
    putReach(out, "ref_", realReference, targets, options.verbose);
    putReach(out, "grounded_", SolveOptions{}, targets, options.verbose);
    putReachAnyFrames(out, real, realReference, rigs, options);
}

} // namespace linea::cli
