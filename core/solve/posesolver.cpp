#include "solve/posesolver.h"
#include "stroke/strokeprep.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace linea {

namespace {

// Angles of every joint of the skeleton: the sum of the line's angles at and above it.
void jointAngles(const LineSetup &setup, const LineState &state, std::vector<double> &phi)
{
    const Skeleton &sk = *setup.skeleton;
    phi.assign(sk.size(), 0.0);
    for (int k = 0; k < setup.nodeCount; ++k)
        if (setup.slot[k] >= 0)
            phi[setup.joint[k]] = state.theta[setup.slot[k]];
    for (int j = 0; j < sk.size(); ++j)
        if (sk.parents[j] >= 0)
            phi[j] += phi[sk.parents[j]];
}

} // namespace

PoseSolver::PoseSolver(PoseSolverOptions options)
    : mOptions(options), mJtJ(kMaxLineParams, kMaxLineParams), mSystem(kMaxLineParams, kMaxLineParams),
      mGrad(kMaxLineParams), mStep(kMaxLineParams), mLdlt(kMaxLineParams)
{
    mOptions.samplesPerBone = std::clamp(mOptions.samplesPerBone, 1, kMaxSamplesPerBone);
}

Status PoseSolver::prepare(const LineProblem &problem, LineSetup &setup)
{
    if (!problem.skeleton || !problem.curve)
        return makeError("the solver needs a skeleton and a fitted stroke");
    const Skeleton &sk = *problem.skeleton;
    const int front = problem.tips[0].present() ? 1 : 0, back = problem.tips[1].present() ? 1 : 0;
    const int joints = static_cast<int>(problem.path.size());
    const int n = joints + front + back;
    if (joints < 1 || n < 2)
        return makeError("the body line has no bone");
    if (n > kMaxLineJoints)
        return makeError("the body line has " + std::to_string(n) + " joints; the solver takes at most " +
                         std::to_string(kMaxLineJoints));
    if (problem.startWorld.size() != size_t(sk.size()))
        return makeError("the starting pose does not match the skeleton");
    if ((front && problem.tips[0].joint != problem.path.front()) ||
        (back && problem.tips[1].joint != problem.path.back()))
        return makeError("a body line's tip does not ride with the joint it ends at");
    if (!(problem.curve->length() >= 1.0))
        return makeError("the stroke is too short to solve for");
    mOptions.samplesPerBone = std::clamp(mOptions.samplesPerBone, 1, kMaxSamplesPerBone);

    setup = LineSetup{};
    setup.skeleton = &sk;
    setup.startWorld = problem.startWorld;
    setup.startRoot = problem.startRoot;
    setup.projector = Projector(problem.camera, problem.viewport);
    setup.curve = problem.curve;
    setup.axis = viewingPlaneAxis(problem.camera);
    setup.right = setup.projector.frame.right;
    setup.up = setup.projector.frame.up;
    setup.scale = problem.curve->length();
    setup.moveRoot = problem.moveRoot;
    setup.nodeCount = n;
    for (int k = 0; k < n; ++k) {
        const bool tip = (front && k == 0) || (back && k == n - 1);
        const int j = tip ? (k == 0 ? problem.path.front() : problem.path.back()) : problem.path[k - front];
        if (j < 0 || j >= sk.size())
            return makeError("the body line names a joint the skeleton does not have");
        setup.joint[k] = j;
        setup.tip[k] = tip ? 1 : 0;
        setup.start[k] = tip ? problem.tips[k == 0 ? 0 : 1].position(problem.startWorld[j])
                             : problem.startWorld[j].translation;
        setup.slot[k] = -1;
    }
    int lcaCount = 0;
    for (int k = 0; k < n; ++k) {
        const int j = setup.joint[k];
        // A tip hangs from the joint it rides with, the node next to it.
        if (setup.tip[k])
            setup.parentNode[k] = k == 0 ? 1 : k - 1;
        else if (k + 1 < n && !setup.tip[k + 1] && sk.parents[j] == setup.joint[k + 1])
            setup.parentNode[k] = k + 1;
        else if (k > 0 && !setup.tip[k - 1] && sk.parents[j] == setup.joint[k - 1])
            setup.parentNode[k] = k - 1;
        else {
            setup.parentNode[k] = -1;
            setup.lcaNode = k;
            ++lcaCount;
        }
    }
    if (lcaCount != 1)
        return makeError("the body line is not a chain of parent and child joints");
    // The line must go up from path[0] to the lca, then down: parents on the correct side.
    for (int k = 0; k < n; ++k)
        if ((k < setup.lcaNode && setup.parentNode[k] != k + 1) || (k > setup.lcaNode && setup.parentNode[k] != k - 1))
            return makeError("the body line is not a chain of parent and child joints");

    // Bones, their weights and the in-plane length shares that define s.
    double total3d = 0, totalInPlane = 0;
    for (int k = 0; k + 1 < n; ++k)
        total3d += (setup.start[k + 1] - setup.start[k]).norm();
    const PoseSolverOptions &o = mOptions;
    setup.boneCount = n - 1;
    for (int k = 0; k + 1 < n; ++k) {
        LineSetup::Bone &bone = setup.bones[k];
        bone.a = k;
        bone.b = k + 1;
        bone.pivot = setup.parentNode[k] == k + 1 ? k + 1 : k;
        const Vec3 d = setup.start[k + 1] - setup.start[k];
        const double len = d.norm();
        const double inPlane = (d - d.dot(setup.axis) * setup.axis).norm();
        // CMU rigs have zero-length bones: no samples, no unknown (it would duplicate its child's).
        bone.active = len > 1e-6 * std::max(total3d, 1e-12);
        if (!bone.active)
            continue;
        const int child = bone.pivot == k ? setup.joint[k + 1] : setup.joint[k];
        const bool principal = setup.tip[k] || setup.tip[k + 1]
                                   ? !problem.principal.empty() && problem.tipPrincipal[setup.tip[k] ? 0 : 1]
                                   : !problem.principal.empty() && problem.principal[child];
        const double f = principal ? o.principalFactor : 1.0;
        // Offsets such as the pelvis (hip to thigh) or the clavicles lie across the LOA: their
        // tangent target is wrong, and fighting it slides the whole body along the stroke (§2:
        // the principal bones carry the shape). Humanoids only; other rigs have no principal mask.
        const double ft = principal ? o.principalFactor : problem.principal.empty() ? 1.0 : o.nonPrincipalTangentFactor;
        // A bone seen end-on has a meaningless screen tangent, and no rotation about a can change
        // its in-plane length: weigh its tangent by its in-plane fraction squared.
        const double rho = inPlane / len;
        bone.wx = o.positionWeight * f;
        bone.wt = rho < 0.05 ? 0.0 : o.tangentWeight * ft * rho * rho;
        const double fAll = principal || problem.principal.empty() ? f : o.scoreNonPrincipalTangentFactor;
        bone.wtAll = rho < 0.05 ? 0.0 : o.tangentWeight * fAll * rho * rho;
        bone.ds = inPlane;
        totalInPlane += inPlane;
        bone.warp = setup.activeBones++;
        if (setup.slot[bone.pivot] < 0) {
            setup.slot[bone.pivot] = setup.slotCount;
            setup.slotNode[setup.slotCount++] = bone.pivot;
        }
    }
    if (setup.activeBones == 0)
        return makeError("every bone of the body line has zero length");
    if (problem.limb)
        markLimbCorners(setup);
    weighEndTips(setup, !problem.locked.empty() && !problem.limb);
    // Problem (1) integrates over s (eq. 1): a bone weighs its share ds of the line, spread over
    // its n + 1 position samples and n tangent sub-intervals.
    const int ns = o.samplesPerBone;
    double weights = 0;
    for (int k = 0; k < setup.boneCount; ++k) {
        LineSetup::Bone &bone = setup.bones[k];
        if (!bone.active)
            continue;
        bone.ds = totalInPlane > 0 ? std::max(bone.ds / totalInPlane, 1e-3) : 1.0 / setup.activeBones;
        bone.wx *= bone.ds / (ns + 1);
        bone.wt *= bone.ds / ns;
        bone.wtAll *= bone.ds / ns;
        bone.firstSample = setup.sampleCount;
        setup.sampleCount += ns;
        weights += bone.wx * bone.positionShare(ns) + bone.wt * bone.tangentShare(ns);
    }
    setup.sampleCount += 1;
    setup.totalWeight = weights > 0 ? weights : 1.0;

    // Secondary strokes: a joint may rotate only if nothing locked hangs below it.
    mBelowLocked.assign(sk.size(), 0);
    if (!problem.locked.empty()) {
        for (int j = sk.size() - 1; j >= 0; --j) {
            const int p = sk.parents[j];
            if (p >= 0 && (problem.locked[j] || mBelowLocked[j]))
                mBelowLocked[p] = 1;
        }
    }
    for (int s = 0; s < setup.slotCount; ++s) {
        const int j = setup.joint[setup.slotNode[s]];
        setup.slotFree[s] = mBelowLocked[j] ? 0 : 1;
        setup.freeSlots += setup.slotFree[s];
    }
    if (setup.freeSlots == 0 && !setup.moveRoot)
        return makeError("no bone of this body line is free to move");
    preparePoints(problem, setup);
    mWorld.resize(sk.size());
    if (mOptions.numericJacobian) {
        // Sized here, not in the loop.
        const size_t count = size_t(residualCount(setup));
        mResidual.assign(count, 0.0);
        mResidualPlus.assign(count, 0.0);
        mResidualMinus.assign(count, 0.0);
        mJacobian.resize(Eigen::Index(count), kMaxLineParams);
    }
    return {};
}

void PoseSolver::markLimbCorners(LineSetup &setup) const
{
    // The line's interior joints: between its first and its last non-zero bone (CMU's
    // zero-length bones sit at corners too, the hand's finger base).
    int first = -1, last = -1;
    for (int k = 0; k < setup.boneCount; ++k)
        if (setup.bones[k].active) {
            first = first < 0 ? k : first;
            last = k;
        }
    const std::array<double, 2> corner{std::sqrt(std::max(mOptions.limbCornerPosition, 0.0)),
                                       std::sqrt(std::max(mOptions.limbCornerTangent, 0.0))};
    for (int k = first; k >= 0 && k <= last; ++k) {
        LineSetup::Bone &bone = setup.bones[k];
        if (!bone.active)
            continue;
        if (k > first)
            bone.rootA = corner;
        if (k < last)
            bone.rootB = corner;
    }
}

PoseSolver::DrawnLine PoseSolver::drawnLine(const LineSetup &setup, const LineState *state) const
{
    // Two passes of corner cutting, as the bench's tracer rounds a line (cutCorners).
    std::array<Vec3, kMaxLineJoints> pos{};
    std::array<double, kMaxLineJoints> phi{};
    if (state)
        placeNodes(setup, *state, pos, phi);
    std::array<Vec2, 4 * kMaxLineJoints> a{}, b{};
    size_t count = size_t(setup.nodeCount);
    for (size_t k = 0; k < count; ++k)
        a[k] = setup.projector.project(state ? pos[k] : setup.start[k]);
    count = cutCorners(std::span<const Vec2>(a.data(), count), b);
    count = cutCorners(std::span<const Vec2>(b.data(), count), a);
    DrawnLine line;
    line.length = polylineLength(std::span<const Vec2>(a.data(), count));
    for (size_t k = 0; k < count; ++k)
        line.centre += a[k];
    line.centre /= double(std::max<size_t>(count, 1));
    return line;
}

void PoseSolver::reconverge(const LineSetup &setup, LineState &state)
{
    const int done = state.iterations;
    state.iterations = 0;
    state.converged = false;
    state.damping = mOptions.initialDamping;
    iterate(setup, state, mOptions.maxIterations);
    state.iterations += done;
}

void PoseSolver::weighEndTips(LineSetup &setup, bool locked) const
{
    int first = -1, last = -1;
    for (int k = 0; k < setup.boneCount; ++k)
        if (setup.bones[k].active) {
            first = first < 0 ? k : first;
            last = k;
        }
    const double factor = locked ? mOptions.lockedEndTipPosition : mOptions.endTipPosition;
    if (first < 0 || factor == 1.0)
        return;
    const double drawn = drawnLine(setup, nullptr).length;
    if (!(drawn > 0))
        return;
    const double mismatch = std::abs(std::log(setup.scale / drawn));
    const double band = std::max(mOptions.endTipBand, 1e-9);
    const double fade = std::clamp(2 - 2 * mismatch / band, 0.0, 1.0);
    const double root = std::sqrt(std::max(1 + (factor - 1) * fade, 0.0));
    setup.bones[first].rootA[0] *= root;
    setup.bones[last].rootB[0] *= root;
}

bool PoseSolver::lmStep(const LineSetup &setup, LineState &state, double &energy, double &stepNorm)
{
    const int params = setup.slotCount + 2;
    // Frozen unknowns (locked joints, fixed root) get an identity row: their step is zero.
    for (int p = 0; p < params; ++p) {
        const bool free = p < setup.slotCount ? setup.slotFree[p] != 0 : setup.moveRoot;
        if (free)
            continue;
        mJtJ.row(p).head(params).setZero();
        mJtJ.col(p).head(params).setZero();
        mJtJ(p, p) = 1;
        mGrad[p] = 0;
    }
    for (int attempt = 0; attempt < 10; ++attempt) {
        mSystem.topLeftCorner(params, params) = mJtJ.topLeftCorner(params, params);
        for (int p = 0; p < params; ++p)
            mSystem(p, p) += state.damping * std::max(mJtJ(p, p), 1e-9);
        mLdlt.compute(mSystem.topLeftCorner(params, params));
        mStep.head(params) = -mLdlt.solve(mGrad.head(params));
        if (!mStep.head(params).allFinite()) {
            state.damping *= 10;
            continue;
        }
        mTrial = state;
        for (int s = 0; s < setup.slotCount; ++s)
            mTrial.theta[s] += mStep[s];
        mTrial.u += mStep[setup.slotCount];
        mTrial.v += mStep[setup.slotCount + 1];
        computeNodes(setup, mTrial);
        const double trial = accumulate(setup, mTrial, false);
        // Gain ratio: actual decrease over the decrease the damped quadratic model predicts.
        const double predicted = -(mGrad.head(params).dot(mStep.head(params)) +
                                   0.5 * mStep.head(params).dot(mJtJ.topLeftCorner(params, params) * mStep.head(params)));
        if (std::isfinite(trial) && trial < energy) {
            state.theta = mTrial.theta;
            state.u = mTrial.u;
            state.v = mTrial.v;
            const double rho = predicted > 0 ? (energy - trial) / predicted : 0.0;
            // Nielsen's update: shrink the damping a lot after a step the model predicted well.
            state.damping = std::max(state.damping * std::max(1.0 / 3.0, 1 - std::pow(2 * rho - 1, 3)), 1e-12);
            stepNorm = mStep.head(params).norm();
            energy = trial;
            return true;
        }
        state.damping = std::min(state.damping * 4, 1e12);
    }
    computeNodes(setup, state);
    stepNorm = 0;
    return false;
}

void PoseSolver::start(const LineSetup &setup, LineState &state)
{
    state = LineState{};
    state.damping = mOptions.initialDamping;
    double s = 0;
    for (int i = 0; i < setup.boneCount; ++i) {
        const LineSetup::Bone &bone = setup.bones[i];
        if (!bone.active)
            continue;
        state.warp[2 * bone.warp] = s;
        s += bone.ds;
        state.warp[2 * bone.warp + 1] = std::min(s, 1.0);
    }
    computeNodes(setup, state);
    if (mOptions.useCorrespondence)
        updateWarp(setup, state, mOptions.correspondence.initialIterations);
    state.energy = accumulate(setup, state, false);
    state.started = true;
}

void PoseSolver::iterate(const LineSetup &setup, LineState &state, int iterations, const IterationCallback &callback)
{
    if (!state.started)
        start(setup, state);
    const int params = setup.slotCount + 2;
    for (int it = 0; it < iterations && !state.converged &&
                     state.iterations < mOptions.maxIterations * (state.oneSided ? 2 : 1);
         ++it) {
        computeNodes(setup, state);
        // Problem (2) between two steps of problem (1), warm-started from the last warp (§3).
        if (mOptions.useCorrespondence)
            updateWarp(setup, state, mOptions.correspondence.iterations);
        double energy = mOptions.numericJacobian ? accumulateNumeric(setup, state) : accumulate(setup, state, true);
        const double before = energy;
        if (mGrad.head(params).cwiseAbs().maxCoeff() < mOptions.gradientTolerance) {
            state.energy = energy;
            state.converged = true;
            break;
        }
        double stepNorm = 0;
        const bool accepted = lmStep(setup, state, energy, stepNorm);
        ++state.iterations;
        state.energy = energy;
        if (!accepted || (before - energy) < mOptions.functionTolerance * std::max(before, 1e-12) ||
            stepNorm < mOptions.stepTolerance)
            state.converged = true;
        const bool phaseDone = state.converged || state.iterations >= mOptions.maxIterations;
        if (phaseDone && !state.oneSided && !setup.points.empty())
            releaseLifted(setup, state);
        if (phaseDone && !state.oneSided && !setup.points.empty() && oneSidedViolated(setup, state)) {
            state.oneSided = true; // the floor or a planted limb's reach was crossed: enforce them now
            state.freeTheta = state.theta;
            state.hasFree = true;
            state.converged = false;
            iterations += mOptions.maxIterations; // with a budget of their own
            state.damping = mOptions.initialDamping;
            computeNodes(setup, state);
            state.energy = energy = accumulate(setup, state, false);
        }
        if (callback) {
            worldTransforms(setup, state, mWorld);
            if (!callback(IterationInfo{state.iterations, energy, mWorld}))
                break;
        }
    }
    computeNodes(setup, state);
}

void PoseSolver::worldTransforms(const LineSetup &setup, const LineState &state, std::span<RigidTransform> out) const
{
    const Skeleton &sk = *setup.skeleton;
    thread_local std::vector<double> phi;
    jointAngles(setup, state, phi);
    const Vec3 shift = setup.moveRoot ? Vec3(state.u * setup.right + state.v * setup.up) : Vec3::Zero();
    for (int j = 0; j < sk.size(); ++j) {
        const RigidTransform &w = setup.startWorld[j];
        const int p = sk.parents[j];
        out[j].rotation = Quat(Eigen::AngleAxisd(phi[j], setup.axis)) * w.rotation;
        out[j].translation = p < 0 ? Vec3(w.translation + shift)
                                   : Vec3(out[p].translation + turnAbout(setup.axis, phi[p], w.translation -
                                                                                          setup.startWorld[p].translation));
    }
}

void PoseSolver::writePose(const LineSetup &setup, const LineState &state, const Pose &startPose, Pose &out) const
{
    const Skeleton &sk = *setup.skeleton;
    std::vector<double> phi;
    jointAngles(setup, state, phi);
    out = startPose;
    out.rotations.resize(sk.size(), Quat::Identity());
    for (int j = 0; j < sk.size(); ++j) {
        const int p = sk.parents[j];
        const double parentPhi = p >= 0 ? phi[p] : 0.0;
        if (phi[j] == parentPhi)
            continue; // joints off the line keep their local rotation and ride along
        // world' = R_a(phi_j) world, so local' = world'_parent^-1 world'_j (rest-relative after).
        const Quat worldJ = Quat(Eigen::AngleAxisd(phi[j], setup.axis)) * setup.startWorld[j].rotation;
        const Quat worldP = p >= 0 ? Quat(Eigen::AngleAxisd(parentPhi, setup.axis)) * setup.startWorld[p].rotation
                                   : Quat::Identity();
        Quat rel = sk.restRotations[j].conjugate() * (worldP.conjugate() * worldJ);
        rel.normalize();
        out.rotations[j] = rel.coeffs().allFinite() ? rel : startPose.rotations[j];
    }
    if (setup.moveRoot)
        out.root = startPose.root + state.u * setup.right + state.v * setup.up;
}

Expected<LineSummary> PoseSolver::solve(const LineProblem &problem, Pose &out, const IterationCallback &callback)
{
    LineSetup setup;
    if (Status s = prepare(problem, setup); !s)
        return s.error();
    LineState state;
    start(setup, state);
    LineSummary summary;
    summary.initialEnergy = state.energy;
    iterate(setup, state, mOptions.maxIterations, callback);
    summary.finalEnergy = state.energy;
    summary.iterations = state.iterations;
    summary.converged = state.converged;
    Pose startPose;
    startPose.root = problem.startRoot;
    startPose.rotations.resize(problem.skeleton->size());
    // Recover the starting local rotations from the world transforms given.
    const Skeleton &sk = *problem.skeleton;
    for (int j = 0; j < sk.size(); ++j) {
        const int p = sk.parents[j];
        const Quat parent = p >= 0 ? problem.startWorld[p].rotation : Quat::Identity();
        startPose.rotations[j] = (sk.restRotations[j].conjugate() * (parent.conjugate() * problem.startWorld[j].rotation)).normalized();
    }
    writePose(setup, state, startPose, out);
    return summary;
}

} // namespace linea
