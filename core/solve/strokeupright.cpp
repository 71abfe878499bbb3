// StrokeSolver's guards against turning the character over (issue 12, section 4: "no single
// stroke turns the character upside down unless the stroke's own shape asks for it"): a line of
// action drawn beside the character is moved under it before it bends, and a winning solve that
// stood the character on its head gives way to one that keeps it up and fits about as well.
#include "solve/bodylinechoice.h"
#include "skeleton/hierarchy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace linea {

namespace {

bool endsAtFoot(const Character &character, const std::vector<int> &joints)
{
    if (!character.humanoid || joints.empty())
        return false;
    const HumanoidMap &map = *character.humanoid;
    for (Extremity e : {Extremity::LeftFoot, Extremity::RightFoot}) {
        const int foot = map.joint(e);
        if (foot >= 0 && (isAncestorOrSelf(character.skeleton, foot, joints.front()) ||
                          isAncestorOrSelf(character.skeleton, foot, joints.back())))
            return true;
    }
    return false;
}

} // namespace

void StrokeSolver::alignRoot(Candidate &c) const
{
    // A stroke beside the character: fitting bends and the root shift at once, the first steps
    // turned the line end over end towards the stroke as readily as they moved it there, and
    // a character could land upside down beside where it stood. The shift alone comes first.
    const LineSetup &s = c.setup;
    if (!s.moveRoot || !(mOptions.alignRootBeyond < std::numeric_limits<double>::infinity()))
        return;
    const std::span<const Vec2> q = mSolver.samples(s);
    const int n = mOptions.solver.samplesPerBone;
    Vec2 offset = Vec2::Zero();
    double weight = 0;
    for (int i = 0; i < s.boneCount; ++i) {
        const LineSetup::Bone &bone = s.bones[i];
        if (!bone.active)
            continue;
        const double w0 = c.state.warp[2 * bone.warp], w1 = c.state.warp[2 * bone.warp + 1];
        for (int j = 0; j <= n; ++j) {
            offset += bone.wx * (mCurve.position(w0 + double(j) / n * (w1 - w0)) / s.scale - q[bone.firstSample + j]);
            weight += bone.wx;
        }
    }
    if (!(weight > 0) || (offset /= weight).norm() < mOptions.alignRootBeyond)
        return;
    // Pixels (over the stroke's length) to (u, v) at the depth of the line's common ancestor.
    const Eigen::Matrix<double, 2, 3> P = s.projector.jacobian(s.start[s.lcaNode]) * (s.lineScale / s.scale);
    Eigen::Matrix2d M;
    M << P * s.right, P * s.up;
    if (std::abs(M.determinant()) < 1e-12)
        return;
    const Vec2 uv = M.inverse() * offset;
    c.state.u = uv.x();
    c.state.v = uv.y();
}

double StrokeSolver::torsoTurn(const Candidate &c)
{
    if (mTorso.first < 0)
        return 0;
    mCandidateWorld.resize(mWorld.size());
    mSolver.worldTransforms(c.setup, c.state, mCandidateWorld);
    const Vec3 before = mWorld[mTorso.second].translation - mWorld[mTorso.first].translation;
    const Vec3 after = mCandidateWorld[mTorso.second].translation - mCandidateWorld[mTorso.first].translation;
    if (before.norm() < 1e-12 || after.norm() < 1e-12)
        return 0;
    return std::acos(std::clamp(before.normalized().dot(after.normalized()), -1.0, 1.0));
}

int StrokeSolver::preferUpright(int chosen)
{
    // A solve that turned the character over stands only if no candidate that keeps it up fits
    // about as well: a stroke beside the character once went to a head-to-hand line spun round
    // under the shoulders when the other arm's line, never converged, fitted it better upright.
    if (mTorso.first < 0 || torsoTurn(mCandidates[chosen]) <= kTurnedOverRad)
        return chosen;
    const double limit = mCandidates[chosen].score * (1 + mOptions.choiceMargin);
    int tries = 0;
    for (int i : mOrder) {
        Candidate &c = mCandidates[i];
        if (i == chosen || c.score > limit * 4 || tries >= kUprightTries)
            continue;
        if (!c.refined) {
            ++tries;
            mSolver.iterate(c.setup, c.state, mOptions.solver.maxIterations);
            c.refined = true;
            score(c);
        }
        if (c.score <= limit && torsoTurn(c) <= kTurnedOverRad)
            return i;
    }
    return chosen;
}

void StrokeSolver::solveAgain(Candidate &c, bool keepTethers)
{
    mSolver.start(c.setup, c.state);
    c.state.keepTethers = keepTethers;
    alignRoot(c);
    mSolver.iterate(c.setup, c.state, mOptions.solver.maxIterations);
    c.refined = true;
    score(c);
}

void StrokeSolver::keepContactsUpright(int chosen)
{
    // A stroke that lifts the body lets its planted feet go (PoseSolverOptions::releaseBeyond),
    // and the tether that held the hips over the foot no longer keeps them from turning over: a
    // random stroke on a hand-to-foot line picked by hand spun the character round in the air.
    // A lift may free the feet; a turn over may not.
    Candidate &c = mCandidates[chosen];
    if (c.state.releasedTethers == 0 || torsoTurn(c) <= kTurnedOverRad)
        return;
    Candidate kept = c;
    solveAgain(kept, true);
    if (torsoTurn(kept) <= kTurnedOverRad)
        c = std::move(kept);
}

bool StrokeSolver::heldUpright(Candidate &c)
{
    const int lcaSlot = c.setup.slot[c.setup.lcaNode];
    if (lcaSlot < 0 || !c.setup.slotFree[lcaSlot] || c.setup.freeSlots < 2)
        return false;
    c.setup.slotFree[lcaSlot] = 0;
    --c.setup.freeSlots;
    solveAgain(c, false);
    return torsoTurn(c) < kTurnedOverRad;
}

void StrokeSolver::holdTorso(int chosen, const Character &character)
{
    // A line without the head (hand to hand, foot to foot) says nothing of where the torso goes,
    // yet its common ancestor (the chest, the hips) carries it: seen from the side, a hand-to-hand
    // line fitted as well with the chest spun round and the arms swapped, the head under the
    // pelvis. Such a solve is done again with that joint held, in both directions of the line.
    Candidate &c = mCandidates[chosen];
    const int head = mTorso.second;
    if (head < 0 || torsoTurn(c) <= kTurnedOverRad)
        return;
    const std::vector<int> &joints = lineOf(character, c).joints;
    if (std::any_of(joints.begin(), joints.end(), [&](int j) { return isAncestorOrSelf(character.skeleton, head, j); }))
        return;
    std::optional<Candidate> best;
    for (const Candidate &from : mCandidates) {
        if (from.line != c.line || from.limb != c.limb)
            continue;
        Candidate held = from;
        if (heldUpright(held) && (!best || held.score < best->score))
            best = std::move(held);
    }
    if (!best)
        return;
    // A foot-to-foot stroke may ask for the legs up (eval/upsidedown.h): there the held solve
    // wins only if it fits about as well. A hand-to-hand stroke never asks for the character
    // over, so there it wins whatever it scores: a stroke in a three-quarter view fitted better
    // with the torso upside down than any upright pose the solve found, yet the pose that drew it
    // stood up.
    if (endsAtFoot(character, joints) && best->score > c.score * (1 + mOptions.choiceMargin))
        return;
    c = std::move(*best);
}

} // namespace linea
