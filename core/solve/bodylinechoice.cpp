#include "solve/bodylinechoice.h"
#include "solve/limblines.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace linea {

namespace {

Status checkView(const Stroke &stroke)
{
    const Camera &c = stroke.camera;
    if (!c.eye.allFinite() || !c.target.allFinite() || !c.up.allFinite() || !std::isfinite(c.fovDeg))
        return makeError("the stroke's camera has a non-finite value");
    if ((c.target - c.eye).norm() < 1e-12)
        return makeError("the stroke's camera eye and target are the same point");
    if (!(c.fovDeg > 0.1 && c.fovDeg < 179))
        return makeError("the stroke's camera field of view must be between 0.1 and 179 degrees");
    if (!(stroke.viewport.width >= 1 && stroke.viewport.height >= 1) || !std::isfinite(stroke.viewport.width) ||
        !std::isfinite(stroke.viewport.height))
        return makeError("the stroke's viewport must be at least 1 x 1 pixels");
    return {};
}

// Estimated on-screen length of a line if it were spread in the viewing plane: the in-plane part
// of each bone is invariant under rotations about the axis (§5), scaled at the line's depth.
double inPlanePixels(const LineSetup &s)
{
    double len = 0;
    for (int i = 0; i < s.boneCount; ++i) {
        const Vec3 d = s.start[i + 1] - s.start[i];
        len += (d - d.dot(s.axis) * s.axis).norm();
    }
    const double z = std::max((s.start[s.lcaNode] - s.projector.eye).dot(s.projector.frame.forward), 1e-6);
    return len * s.projector.sy / z;
}

} // namespace

std::vector<unsigned char> principalBones(const Character &character)
{
    if (!character.humanoid)
        return {};
    const Skeleton &sk = character.skeleton;
    const HumanoidMap &map = *character.humanoid;
    std::vector<unsigned char> mask(sk.size(), 0);
    auto mark = [&](int j) {
        if (j >= 0 && j < sk.size())
            mask[j] = 1;
    };
    // Marked by child joint: mask[j] means the bone parent(j) -> j.
    if (const int head = map.joint(Extremity::Head); head >= 0) {
        const int tip = extremityTip(sk, head);
        if (tip != head)
            mark(tip); // the head
        for (int j = sk.parents[head]; j >= 0 && j != map.root; j = sk.parents[j])
            mark(j); // the spine, up to the neck's base
    }
    for (Extremity e : {Extremity::LeftFoot, Extremity::RightFoot, Extremity::LeftHand, Extremity::RightHand})
        mark(map.joint(e)); // lower leg, forearm: the bone ending at the extremity
    return mask;
}

StrokeSolver::StrokeSolver(SolveOptions options) : mOptions(options), mSolver(options.solver)
{
    mCandidates.reserve(2 * 10);
}

StrokeSolver::ViewFit StrokeSolver::viewFit(const LineSetup &setup) const
{
    // §4 tie-break: how far the line is, as posed now, from the stroke in view. Each joint is
    // compared with the stroke point at its body-line coordinate s, so a line lying along the
    // stroke but drawn the other way round (head at the stroke's foot end) counts as far.
    std::array<Vec2, kMaxLineJoints> d;
    Vec2 mean = Vec2::Zero();
    double s = 0;
    for (int k = 0; k < setup.nodeCount; ++k) {
        if (k > 0 && setup.bones[k - 1].active)
            s += setup.bones[k - 1].ds;
        d[k] = setup.projector.project(setup.start[k]) - mCurve.position(std::min(s, 1.0));
        mean += d[k] / setup.nodeCount;
    }
    ViewFit fit;
    double sum = 0, shapeSum = 0;
    for (int k = 0; k < setup.nodeCount; ++k) {
        sum += d[k].norm();
        shapeSum += (d[k] - mean).norm();
    }
    fit.distance = sum / (setup.nodeCount * setup.scale);
    // A line of action's root shift takes up the mean offset: it compares shapes.
    fit.shape = setup.moveRoot ? shapeSum / (setup.nodeCount * setup.scale) : fit.distance;
    // Where the stroke starts and ends is what the animator aimed at. Capped: past the cap both
    // ends are "elsewhere", and a stroke bending the body far from its pose does not prefer
    // whichever line happens to end nearer.
    const double cap = mOptions.endPriorCap;
    fit.ends = 0.5 * (std::min(d[0].norm() / setup.scale, cap) +
                      std::min(d[setup.nodeCount - 1].norm() / setup.scale, cap));
    return fit;
}

Status StrokeSolver::buildCandidates(const Character &character, const Stroke &stroke, const Pose &start,
                                     std::string_view primaryLine)
{
    const Skeleton &sk = character.skeleton;
    mCandidates.clear();
    std::vector<int> lines, limbs;
    if (stroke.bodyLine != "auto") {
        for (size_t i = 0; i < character.bodyLines.size(); ++i)
            if (character.bodyLines[i].id == stroke.bodyLine)
                lines.push_back(static_cast<int>(i));
        for (size_t i = 0; lines.empty() && i < character.limbLines.size(); ++i)
            if (character.limbLines[i].id == stroke.bodyLine)
                limbs.push_back(static_cast<int>(i));
        if (lines.empty() && limbs.empty())
            return makeError("unknown body line '" + stroke.bodyLine + "' for this character; use auto or an id from 'linea-cli chains'");
    } else {
        // A stroke that starts at a limb's first joint may pose that limb alone: the limb lines
        // there join the body lines, and the choice decides (a hand-to-hand line seen from the
        // side can start over a hip too).
        limbs = limbsAtStart(character, stroke);
        lines.resize(character.bodyLines.size());
        std::iota(lines.begin(), lines.end(), 0);
    }
    if (lines.empty() && limbs.empty())
        return makeError("the character has no body lines");
    const bool secondary = stroke.kind == StrokeKind::Secondary;
    mLocked.clear();
    if (secondary && !primaryLine.empty()) {
        if (const BodyLine *primary = character.findBodyLine(primaryLine)) {
            mLocked.assign(sk.size(), 0);
            for (int j : primary->joints)
                mLocked[j] = 1;
            // What rides with its ends (toes, fingers, a face) is held with them: the locked foot
            // keeps its turn, not only its place.
            for (int j : lineRiders(sk, *primary))
                mLocked[j] = 1;
        }
    }
    LineProblem problem;
    problem.skeleton = &sk;
    problem.startWorld = mWorld;
    problem.startRoot = start.root;
    problem.principal = mPrincipal;
    problem.camera = stroke.camera;
    problem.viewport = stroke.viewport;
    problem.curve = &mCurve;
    problem.floor = mOptions.floor;
    problem.height = character.height;
    std::string firstError;
    auto add = [&](int line, bool limb, bool reversed) {
        const BodyLine &bodyLine = limb ? character.limbLines[line] : character.bodyLines[line];
        const std::vector<int> &joints = bodyLine.joints;
        mPath.assign(joints.begin(), joints.end());
        problem.tips = bodyLine.tips;
        // The head's own bone is principal (principalBones marks it by its end site, when it has one).
        const int head = character.humanoid ? character.humanoid->joint(Extremity::Head) : -1;
        for (int t = 0; t < 2; ++t)
            problem.tipPrincipal[t] = problem.tips[t].present() && problem.tips[t].joint == head ? 1 : 0;
        if (reversed) {
            std::reverse(mPath.begin(), mPath.end());
            std::swap(problem.tips[0], problem.tips[1]);
            std::swap(problem.tipPrincipal[0], problem.tipPrincipal[1]);
        }
        problem.path = mPath;
        // A limb line turns only what hangs below its first joint, whatever the stroke's kind.
        if (limb)
            limbLocks(sk, joints, mLimbLocked);
        problem.locked = limb ? std::span<const unsigned char>(mLimbLocked) : std::span<const unsigned char>(mLocked);
        problem.moveRoot = !secondary && !limb;
        problem.limb = limb;
        markHolds(mPath);
        problem.floorSkip = mFloorSkip;
        problem.floorHeights = mFloorHeights;
        problem.held = mHeld;
        problem.tethers = mTethers;
        Candidate c;
        c.line = line;
        c.limb = limb;
        c.reversed = reversed;
        if (Status s = mSolver.prepare(problem, c.setup); !s) {
            if (firstError.empty())
                firstError = s.message();
            return;
        }
        if (!limb && secondary && stroke.bodyLine == "auto" && !mLocked.empty()) {
            const int need = std::max(mOptions.minFreeSlots, int(std::ceil(mOptions.minFreeFraction * c.setup.slotCount)));
            if (c.setup.freeSlots < need)
                return;
        }
        const ViewFit fit = viewFit(c.setup);
        c.viewDistance = fit.distance;
        c.shapeDistance = fit.shape;
        c.endDistance = fit.ends;
        mCandidates.push_back(c);
    };
    for (int line : lines)
        for (bool reversed : {false, true})
            add(line, false, reversed);
    // Auto found the limb by where the stroke starts: drawn from its first joint out.
    for (int limb : limbs)
        for (bool reversed : {false, true})
            if (!reversed || stroke.bodyLine != "auto")
                add(limb, true, reversed);
    if (mCandidates.empty())
        return makeError(!firstError.empty() ? firstError
                                             : "no body line keeps enough free bones for this secondary stroke");
    // Prune lines whose possible on-screen length is wildly different from the stroke's.
    if (stroke.bodyLine == "auto" && mCandidates.size() > 2) {
        std::vector<Candidate> kept;
        for (const Candidate &c : mCandidates) {
            const double ratio = mCurve.length() / std::max(inPlanePixels(c.setup), 1e-9);
            if (ratio <= mOptions.pruneRatio && ratio >= 1.0 / mOptions.pruneRatio)
                kept.push_back(c);
        }
        if (!kept.empty())
            mCandidates.swap(kept);
    }
    return {};
}

double StrokeSolver::poseChange(const Candidate &c) const
{
    // Modulo a full turn: a joint that spun round once has not turned at all.
    double sum = 0;
    for (int k = 0; k < c.setup.slotCount; ++k) {
        const double a = std::remainder(c.state.theta[k], 2 * M_PI);
        sum += a * a;
    }
    return sum;
}

void StrokeSolver::score(Candidate &c)
{
    // §4 compares energy (1). The warp's E_kappa + E_C can be added (warpScoreWeight), but they are
    // mostly the stroke's own curvature, a baseline shared by every line that hid the differences.
    // Energy alone let lines with more joints win by bending far from the pose the animator drew
    // over: a gentle S from the resting head to a foot went to a hand line, the arm folded over
    // the head, at half the head line's energy. Weighing it by how far the line lies from the
    // stroke as posed now (viewDistance, ~0.03 for the head line there, ~0.18 for the arm) keeps
    // the line drawn over; on the bench's 200 generated strokes Auto found the generating line
    // 80 % of the time with it, 73 % without (viewPrior 3-5 all gave 80-81 %). The line's two
    // ends count again on their own (endPrior): an S ending on the left foot is the left foot's.
    double e = c.state.energy;
    if (mOptions.allTangentScoreWeight > 0)
        e += mOptions.allTangentScoreWeight * mSolver.allTangentEnergy(c.setup, c.state);
    c.score = e * std::exp(mOptions.viewPrior * c.viewDistance + mOptions.endPrior * c.endDistance);
    if (mOptions.warpScoreWeight > 0)
        c.score += mOptions.warpScoreWeight * mSolver.warpRegularisation(c.setup, c.state);
}

int StrokeSolver::chooseDirection(int chosen, const IterationCallback &callback)
{
    // The two directions of a symmetric line (hand to hand, foot to foot) fit the stroke about
    // equally well: the other one is reached by turning the line's lca by about pi, or by crossing
    // the legs, and its energy (1) is within a few percent. Which direction the coarse iterations
    // ranked first (and so converged, and compared) flipped with the compiler's rounding. So the
    // direction is decided by the start pose, as §4 decides between similar lines: the direction
    // whose joints, as posed now, lie nearer the stroke points at their body-line coordinates
    // (viewDistance) wins. That comparison involves no iteration, only the start pose, the bones'
    // lengths and the fitted curve, so it does not move with rounding. The other direction is
    // converged here if it was not, and its score still overrules the view when it is outside
    // the choice margin: a stroke whose shape only the far direction can take. The end joints
    // alone would not do: when the hands cross in front of the body the stroke's ends lie on the
    // wrong sides, and only the joints in between show which way round it was drawn.
    const Candidate &winner = mCandidates[chosen];
    int sibling = -1;
    for (int i = 0; i < static_cast<int>(mCandidates.size()); ++i)
        if (i != chosen && mCandidates[i].line == winner.line && mCandidates[i].limb == winner.limb)
            sibling = i;
    if (sibling < 0)
        return chosen;
    Candidate &other = mCandidates[sibling];
    // A line of action compares shapes (shapeDistance): of a stroke drawn beside the character,
    // both directions lie about as far, and the offset the root shift takes up hid which one
    // stands the character up (the other turned it upside down beside where it stood).
    const double tie = mOptions.directionTie * std::max(winner.shapeDistance, other.shapeDistance);
    const bool tied = std::abs(other.shapeDistance - winner.shapeDistance) <= tie;
    if (!tied && !(other.shapeDistance < winner.shapeDistance - 1e-9))
        return chosen;
    if (!other.refined) {
        mSolver.iterate(other.setup, other.state, mOptions.solver.maxIterations, callback);
        other.refined = true;
        score(other);
    }
    if (other.score > winner.score * (1 + mOptions.choiceMargin))
        return chosen;
    if (!tied)
        return sibling;
    // Seen so that both directions lie about as near the stroke (a hand-to-hand line from the
    // side, its two hands on one spot), the view cannot tell them apart: the direction the pose
    // reaches with less turning wins (the other one turns the line end over end). First the
    // torso's: a foot-to-foot line drawn up the whole body splits the legs either way, and the
    // way with a little less turning in the joints had stood the character on its head.
    const double torsoOther = torsoTurn(other), torsoWinner = torsoTurn(winner);
    if (std::abs(torsoOther - torsoWinner) > kTorsoTieRad)
        return torsoOther < torsoWinner ? sibling : chosen;
    return poseChange(other) < poseChange(winner) ? sibling : chosen;
}

Expected<StrokeSolveSummary> StrokeSolver::solve(const Character &character, const Stroke &stroke, const Pose &start,
                                                 std::string_view primaryLine, Pose &out,
                                                 const IterationCallback &callback)
{
    const Skeleton &sk = character.skeleton;
    if (start.rotations.size() != size_t(sk.size()) || !start.isFinite())
        return makeError("the starting pose does not match the character");
    if (Status s = checkView(stroke); !s)
        return s.error();
    auto prepared = prepareStroke(stroke.points, mOptions.prep);
    if (!prepared)
        return prepared.error();
    mPrepared = std::move(prepared.value());
    StrokeSolveSummary summary;
    summary.curve = fitLoaCurve(mPrepared.samples, mOptions.fit);
    mCurve = ArcLengthCurve(summary.curve);
    mWorld.resize(sk.size());
    computeWorldTransforms(sk, start, mWorld);
    if (Status s = checkStray(character, stroke); !s)
        return s.error();
    mPrincipal = principalBones(character);
    mTorso = {-1, -1};
    if (character.humanoid && character.humanoid->root >= 0 && character.humanoid->joint(Extremity::Head) >= 0)
        mTorso = {character.humanoid->root, character.humanoid->joint(Extremity::Head)};
    mSolver.options() = mOptions.solver;
    findHolds(character, stroke, start);
    if (Status s = buildCandidates(character, stroke, start, primaryLine); !s)
        return s.error();

    // §4, coarse to fine: a few iterations on every candidate, then converge the best few.
    const int count = static_cast<int>(mCandidates.size());
    const bool fixedLine = stroke.bodyLine != "auto";
    const int refine = std::min(count, fixedLine ? 1 : std::max(mOptions.refineCount, 1));
    const int coarse = count <= refine ? 0 : fixedLine ? mOptions.fixedCoarseIterations : mOptions.coarseIterations;
    for (Candidate &c : mCandidates) {
        mSolver.start(c.setup, c.state);
        alignRoot(c);
        if (coarse > 0)
            mSolver.iterate(c.setup, c.state, coarse);
        score(c);
    }
    mOrder.resize(count);
    std::iota(mOrder.begin(), mOrder.end(), 0);
    std::stable_sort(mOrder.begin(), mOrder.end(),
                     [&](int a, int b) { return mCandidates[a].score < mCandidates[b].score; });
    for (int r = 0; r < refine; ++r) {
        Candidate &c = mCandidates[mOrder[r]];
        mSolver.iterate(c.setup, c.state, mOptions.solver.maxIterations, r == 0 ? callback : IterationCallback{});
        c.refined = true;
        score(c);
    }
    // Lowest score; among those within the margin, the line closest to the stroke in view.
    int best = mOrder[0];
    for (int r = 1; r < refine; ++r)
        if (mCandidates[mOrder[r]].score < mCandidates[best].score)
            best = mOrder[r];
    const double limit = mCandidates[best].score * (1 + mOptions.choiceMargin);
    int chosen = best;
    for (int r = 0; r < refine; ++r) {
        const Candidate &c = mCandidates[mOrder[r]];
        if (c.score <= limit && c.viewDistance < mCandidates[chosen].viewDistance - 1e-9)
            chosen = mOrder[r];
    }
    chosen = chooseDirection(chosen, callback);
    chosen = preferUpright(chosen);
    matchStrokeSize(mCandidates[chosen], !primaryLine.empty());
    holdTorso(chosen, character);
    keepContactsUpright(chosen);
    const Candidate &winner = mCandidates[chosen];
    mSolver.writePose(winner.setup, winner.state, start, out);
    foldFloorLegs(character, winner, start, out);
    const BodyLine &line = lineOf(character, winner);
    summary.result = {line.id, winner.reversed, winner.state.energy, {}};
    plantHolds(character, line.joints, winner.setup.axis, winner.state.releasedTethers, out, summary.result.contacts);
    landFeet(character, line.joints, out);
    keepWithinLimits(character, line.joints, out);
    summary.iterations = winner.state.iterations;
    summary.converged = winner.state.converged;
    summary.candidates = count;
    return summary;
}

} // namespace linea
