// StrokeSolver's contacts and pins (issue 13, "Contacts" and "Pins"), and the feet of the chosen
// line put on the floor as a foot stands (landFeet, foldFloorLegs). A foot or hand that touches
// the floor when the stroke starts and is not on the drawn line is planted; so is a limb whose
// end joint the user pinned. Problem (1) leaves those limbs out of its floor watch, and a second
// stage (two-bone IK in the viewing plane) puts each one back where it was held once the line is solved:
// the knee bends instead of the foot sliding. Pins that no limb IK can keep (a joint on the drawn
// line, a hip, the spine) become held-point residuals of problem (1) itself.
#include "solve/bodylinechoice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace linea {

namespace {

bool onPath(std::span<const int> path, int joint)
{
    return std::find(path.begin(), path.end(), joint) != path.end();
}

/** Signed angle about `a` that turns v1's in-plane part onto v2's. */
double angleAbout(const Vec3 &a, Vec3 v1, Vec3 v2)
{
    v1 -= v1.dot(a) * a;
    v2 -= v2.dot(a) * a;
    return std::atan2(a.dot(v1.cross(v2)), v1.dot(v2));
}

/** Joint j's local rotation (pose convention) that gives it world rotation `world` under a parent turned `parent`. */
Quat localRotation(const Skeleton &sk, int j, const Quat &parent, const Quat &world)
{
    return (sk.restRotations[j].conjugate() * (parent.conjugate() * world)).normalized();
}

/**
 * Two-bone IK in the viewing plane: turns the limb's upper and middle joints about the view axis
 * `a` only, as the solve's own unknowns do, so that its end reaches `end` in the plane; the end
 * joint gets `end`'s world rotation back. Every joint keeps its depth (§5: a front-view stroke
 * never undoes a side-view edit of depth). Beyond reach, the limb points straight at the target.
 */
void plantInViewPlane(const Skeleton &sk, const Limb &limb, const RigidTransform &end, const Vec3 &a, Pose &pose)
{
    std::vector<RigidTransform> world = worldTransforms(sk, pose);
    const Vec3 h = world[limb.upper].translation, k = world[limb.middle].translation, e = world[limb.end].translation;
    // A limb the solve left where it was held (a limb line elsewhere, the root still) stays
    // exactly as it is: solving its triangle again would only round its angles.
    if ((e - end.translation).norm() <= 1e-12 * std::max((k - h).norm() + (e - k).norm(), 1e-12) &&
        world[limb.end].rotation.angularDistance(end.rotation) <= 1e-12)
        return;
    auto inPlane = [&](const Vec3 &v) { return Vec3(v - v.dot(a) * a); };
    const Vec3 toTarget = inPlane(end.translation - h);
    const double l1 = inPlane(k - h).norm(), l2 = inPlane(e - k).norm(), d = toTarget.norm();
    if (l1 < 1e-9 || l2 < 1e-9 || d < 1e-9)
        return;
    const double dc = std::clamp(d, std::abs(l1 - l2) + 1e-9, l1 + l2 - 1e-9);
    const double cosA = std::clamp((l1 * l1 + dc * dc - l2 * l2) / (2 * l1 * dc), -1.0, 1.0);
    // The knee (elbow) stays on the side of the hip-to-target line it is on now.
    const double side = a.dot(toTarget.cross(inPlane(k - h))) >= 0 ? 1.0 : -1.0;
    const Vec3 thigh = turnAbout(a, side * std::acos(cosA), toTarget / d);
    const Quat r1(Eigen::AngleAxisd(angleAbout(a, k - h, thigh), a));
    const Vec3 k2 = h + r1 * (k - h);
    const Vec3 e1 = k2 + r1 * (e - k);
    const Quat r2(Eigen::AngleAxisd(angleAbout(a, e1 - k2, end.translation - k2), a));
    const Quat wUpper = r1 * world[limb.upper].rotation, wMiddle = r2 * r1 * world[limb.middle].rotation;
    const int parent = sk.parents[limb.upper];
    const Quat wParent = parent >= 0 ? world[parent].rotation : Quat::Identity();
    pose.rotations[limb.upper] = localRotation(sk, limb.upper, wParent, wUpper);
    pose.rotations[limb.middle] = localRotation(sk, limb.middle, wUpper, wMiddle);
    pose.rotations[limb.end] = localRotation(sk, limb.end, wMiddle, end.rotation);
}

/** to - from, wrapped to [-pi, pi]. */
double wrappedAngle(double from, double to)
{
    return std::remainder(to - from, 2 * std::numbers::pi);
}

/**
 * Folds a leg about its knee's hinge until its ankle is as far from the hip as `end`, then swings
 * it from the hip onto `end`; the foot takes `end`'s rotation. The hinge is the rest leg's foot
 * forward x shin down, carried by the thigh: turning the shin positively about it bends the knee
 * forwards (the ankle goes back).
 */
void foldKnee(const Skeleton &sk, const std::vector<RigidTransform> &rest, const Limb &foot,
              const RigidTransform &end, Pose &pose)
{
    if (foot.joints.size() < 2)
        return;
    Vec3 forward = rest[foot.joints[1]].translation - rest[foot.end].translation;
    forward.y() = 0;
    const Vec3 restHinge = forward.cross(rest[foot.end].translation - rest[foot.middle].translation);
    if (restHinge.norm() < 1e-12)
        return;
    const std::vector<RigidTransform> world = worldTransforms(sk, pose);
    const Quat thigh = world[foot.upper].rotation * rest[foot.upper].rotation.conjugate();
    const Vec3 n = (thigh * restHinge.normalized()).normalized();
    const Vec3 h = world[foot.upper].translation, k = world[foot.middle].translation;
    const Vec3 shin = world[foot.end].translation - k;
    const double reach = (end.translation - h).norm();
    auto ankleAt = [&](double a) { return Vec3(k + turnAbout(n, a, shin)); };
    // The hip-to-ankle distance is a sinusoid of the turn a: largest with the leg straightest
    // (aStraight), smallest half a turn on either way. The knee folds further the way it bends
    // now (a line drawn with the knee behind keeps it there; a straight leg folds forwards),
    // along the falling half, never past it.
    const Vec3 across = shin - shin.dot(n) * n;
    const double aStraight = std::atan2((k - h).dot(n.cross(across)), (k - h).dot(across));
    const double now = wrappedAngle(aStraight, 0); // > 0: bent forwards already
    double lo = 0, hi = 0;
    if ((ankleAt(0) - h).norm() > reach) {
        hi = now >= -1e-9 ? std::numbers::pi - now : -std::numbers::pi - now;
        for (int i = 0; i < 50; ++i) {
            const double mid = 0.5 * (lo + hi);
            ((ankleAt(mid) - h).norm() > reach ? lo : hi) = mid;
        }
    }
    const Quat knee(Eigen::AngleAxisd(hi, n));
    const Quat hip = Quat::FromTwoVectors(ankleAt(hi) - h, end.translation - h);
    const int parent = sk.parents[foot.upper];
    const Quat wUpper = hip * world[foot.upper].rotation, wMiddle = hip * knee * world[foot.middle].rotation;
    pose.rotations[foot.upper] =
        localRotation(sk, foot.upper, parent >= 0 ? world[parent].rotation : Quat::Identity(), wUpper);
    pose.rotations[foot.middle] = localRotation(sk, foot.middle, wUpper, wMiddle);
    pose.rotations[foot.end] = localRotation(sk, foot.end, wMiddle, end.rotation);
}

} // namespace

void StrokeSolver::findHolds(const Character &character, const Stroke &stroke, const Pose &start)
{
    const Skeleton &sk = character.skeleton;
    mHolds.clear();
    mPins.clear();
    for (const JointPin &pin : stroke.pins)
        if (const int j = sk.find(pin.joint); j >= 0 && pin.position.allFinite())
            mPins.emplace_back(j, pin.position);
    const std::vector<Limb> limbs = humanoidLimbs(character);
    mFeet.clear();
    for (const Limb &limb : limbs)
        if (limb.extremity == Extremity::LeftFoot || limb.extremity == Extremity::RightFoot)
            mFeet.push_back(limb);
    if (mOptions.floor)
        mFloorHeights = footStandingHeights(character);
    else
        mFloorHeights.clear();
    // The limits and guards depend on the rig alone: made again only for another one (they cost
    // a fifth of a fixed solve on the mannequin when made on every stroke).
    LimitsKey key{&character, character.skeleton.size(), character.height, character.spec, {}};
    key.humanoid.fill(-1);
    if (character.humanoid) {
        key.humanoid[0] = character.humanoid->root;
        std::copy(character.humanoid->extremities.begin(), character.humanoid->extremities.end(),
                  key.humanoid.begin() + 1);
    }
    if (!(key == mLimitsKey)) {
        mLimitsKey = key;
        mRigLimits = humanoidJointLimits(character);
        mRigGuards = footGuards(character);
    }
    mLimits = mOptions.jointLimits ? mRigLimits : JointLimits{};
    mGuards = mOptions.jointLimits && mOptions.floor ? mRigGuards : std::vector<FootGuard>{};
    const std::vector<JointPin> touching =
        mOptions.floor ? plantedContacts(character, start, kContactTolerance) : std::vector<JointPin>{};
    for (const Limb &limb : limbs) {
        Hold hold;
        hold.limb = limb;
        hold.end = mWorld[limb.end];
        for (const JointPin &c : touching)
            if (std::any_of(limb.joints.begin(), limb.joints.end(), [&](int j) { return sk.names[j] == c.joint; }))
                hold.planted.push_back(c.joint);
        const auto pinned = std::find_if(mPins.begin(), mPins.end(), [&](const auto &p) { return p.first == limb.end; });
        hold.pinned = pinned != mPins.end();
        if (hold.pinned)
            hold.end.translation = pinned->second; // a pin wins over the floor contact
        else if (hold.planted.empty())
            continue;
        mHolds.push_back(std::move(hold));
    }
}

void StrokeSolver::markHolds(std::span<const int> path)
{
    const int n = static_cast<int>(mWorld.size());
    mFloorSkip.assign(n, 0);
    mHeld.clear();
    mTethers.clear();
    for (const Hold &hold : mHolds) {
        if (onPath(path, hold.limb.end) || onPath(path, hold.limb.middle))
            continue; // a limb on the drawn line follows the stroke
        mFloorSkip[hold.limb.middle] = 1;
        for (int j : hold.limb.joints)
            mFloorSkip[j] = 1;
        // Two-bone IK reaches the end only from within the limb's length (less a little, or
        // the knee would lock straight).
        const Vec3 upper = mWorld[hold.limb.upper].translation, middle = mWorld[hold.limb.middle].translation;
        // Never asks for more than the start pose has: a straight rest leg is already at full length.
        const double reach =
            std::max(0.995 * ((middle - upper).norm() + (mWorld[hold.limb.end].translation - middle).norm()),
                     (hold.end.translation - upper).norm());
        // A foot on the floor may let go (a jump); a hand on it is the body's support, and a pin
        // is the user's.
        const bool foot = hold.limb.extremity == Extremity::LeftFoot || hold.limb.extremity == Extremity::RightFoot;
        mTethers.push_back({hold.limb.upper, hold.end.translation, reach, foot && !hold.pinned});
    }
    for (const auto &pin : mPins)
        if (!mFloorSkip[pin.first])
            mHeld.push_back(pin);
}

void StrokeSolver::plantHolds(const Character &character, std::span<const int> path, const Vec3 &axis,
                              unsigned released, Pose &out, std::vector<std::string> &contacts) const
{
    int tether = 0; // markHolds made one tether per hold off the path, in this order
    for (const Hold &hold : mHolds) {
        if (onPath(path, hold.limb.end) || onPath(path, hold.limb.middle))
            continue;
        if (released >> tether++ & 1u)
            continue; // the stroke lifted the body off it: the limb rides along
        plantInViewPlane(character.skeleton, hold.limb, hold.end, axis, out);
        contacts.insert(contacts.end(), hold.planted.begin(), hold.planted.end());
    }
}

// A line drawn down a leg is shorter than hip-to-toes wherever the foot turns forward (from the
// side, the body line bends at the ankle; the stroke does not): the solve folds the foot back up
// to end the line on the stroke's end, toes towards the shin, far past what an ankle bends. Two
// rules put the foot back where an animator would: the ankle bends up at most kDorsiflexion past
// its rest angle to the shin (toes as at rest), and an ankle down at its standing height (within
// the contact tolerance) lands its foot on the floor: flat, toes on the floor. Only there: a foot
// put on the floor is planted by the next stroke, and a take-off foot an inch up must stay free
// to leave.
void StrokeSolver::landFeet(const Character &character, std::span<const int> path, Pose &out) const
{
    constexpr double kDorsiflexion = 20 * std::numbers::pi / 180;
    if (!mOptions.floor || mFloorHeights.empty())
        return; // problem (1) alone (the accuracy bench's figures) stays problem (1)
    const Skeleton &sk = character.skeleton;
    const double h = character.height;
    const std::vector<RigidTransform> rest = restWorldTransforms(sk);
    for (const Limb &foot : mFeet) {
        if (!onPath(path, foot.end) || foot.joints.size() < 2)
            continue;
        std::vector<RigidTransform> world = worldTransforms(sk, out);
        // A foot the solve left as it was (locked under a secondary stroke) is not the stroke's to turn.
        if ((world[foot.end].translation - mWorld[foot.end].translation).norm() <= 1e-9 * h &&
            world[foot.end].rotation.angularDistance(mWorld[foot.end].rotation) <= 1e-9)
            continue;
        const int toe = foot.joints[1];
        auto bones = [&](const std::vector<RigidTransform> &w) {
            return std::pair<Vec3, Vec3>(w[foot.end].translation - w[foot.middle].translation,
                                         w[toe].translation - w[foot.end].translation);
        };
        const auto [restShin, restFoot] = bones(rest);
        const auto [shin, footDir] = bones(world);
        if (restShin.norm() < 1e-9 || restFoot.norm() < 1e-9 || footDir.norm() < 1e-9)
            continue;
        const double restAngle = std::acos(std::clamp(restShin.normalized().dot(restFoot.normalized()), -1.0, 1.0));
        const double angle = std::acos(std::clamp(shin.normalized().dot(footDir.normalized()), -1.0, 1.0));
        // Toes towards the knee widen the shin-to-foot angle (a pointed foot closes it).
        if (angle > restAngle + kDorsiflexion) {
            // Back to the rest angle plus the limit, bent in the rest foot's own plane: turning the
            // folded foot the short way could swing it past the shin, heel first.
            const Vec3 lateral = rest[foot.end].rotation.conjugate() * restShin.cross(restFoot).normalized();
            out.rotations[foot.end] = Quat(Eigen::AngleAxisd(kDorsiflexion, lateral));
            for (size_t i = 1; i < foot.joints.size(); ++i)
                out.rotations[foot.joints[i]] = Quat::Identity(); // toes as they are at rest
            world = worldTransforms(sk, out);
        }
        if (world[foot.end].translation.y() > mFloorHeights[foot.end] + kContactTolerance * h)
            continue;
        // Landing: flat (the rest foot turned to the heading the solve gave it), then pitched
        // toes-down about the ankle until the lowest foot joint stands on the floor.
        auto heading = [&](const std::vector<RigidTransform> &w) {
            Vec3 v = w[foot.joints.back()].translation - w[foot.end].translation;
            v.y() = 0;
            return v;
        };
        const Vec3 restForward = heading(rest);
        Vec3 forward = heading(world);
        // The foot points up or down, or the solve turned it back past the ankle (the line's end
        // pulled the toes to the stroke's end): keep its heading from before. No stroke turns a
        // foot round, and a heading half a turn away made the flat foot upside down.
        const Vec3 before = heading(mWorld);
        if (forward.norm() < 0.3 * restForward.norm() || forward.dot(before) < 0)
            forward = before;
        if (restForward.norm() < 1e-9 || forward.norm() < 1e-9)
            continue;
        // A turn about the vertical alone (FromTwoVectors picks any axis for opposite vectors).
        const double yaw = std::atan2(restForward.cross(forward).y(), restForward.dot(forward));
        const Quat flat = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitY())) * rest[foot.end].rotation;
        const Vec3 lateral = Vec3::UnitY().cross(forward).normalized();
        const Vec3 ankle = world[foot.end].translation;
        // The lowest foot joint over its standing height, the foot pitched down by a.
        auto clearance = [&](double a) {
            const Quat q = Quat(Eigen::AngleAxisd(a, lateral)) * flat;
            double c = std::numeric_limits<double>::infinity();
            for (size_t i = 1; i < foot.joints.size(); ++i) {
                const int j = foot.joints[i];
                const Vec3 p = ankle + q * (rest[foot.end].rotation.conjugate() *
                                            (rest[j].translation - rest[foot.end].translation));
                c = std::min(c, p.y() - mFloorHeights[j]);
            }
            return c;
        };
        double lo = 0, hi = 0;
        if (clearance(0) > 0) {
            hi = 70 * std::numbers::pi / 180;
            for (int i = 0; i < 40; ++i) {
                const double mid = 0.5 * (lo + hi);
                (clearance(mid) > 0 ? lo : hi) = mid;
            }
        }
        const int parent = sk.parents[foot.end];
        out.rotations[foot.end] = localRotation(sk, foot.end, parent >= 0 ? world[parent].rotation : Quat::Identity(),
                                                Quat(Eigen::AngleAxisd(hi, lateral)) * flat);
        for (size_t i = 1; i < foot.joints.size(); ++i)
            out.rotations[foot.joints[i]] = Quat::Identity();
    }
}

// A secondary stroke cannot move the root. Drawn down a leg to the floor from a hip the line of
// action left lower than the drawing's (Boxing_Toes' pelvis, rolled by the line through it), the
// leg is longer in the view than the room the stroke gives it, and turning about the view axis
// can shorten it only by bowing the knee sideways: with the floor on, problem (1) bowed it a tenth
// of the height off the drawn leg, where without the floor the foot went through it. A knee is a
// hinge: such a leg is posed from the angles the line converged to before the floor joined, its
// foot lifted onto the floor and the knee folded about its hinge to reach it (unseen from the
// front, where the leg still lies on the drawn line; along the drawing from the side). Not for a
// line of action (the root rises instead) nor where a planted limb's reach was watched (the free
// angles ignore it).
void StrokeSolver::foldFloorLegs(const Character &character, const Candidate &winner, const Pose &start,
                                 Pose &out) const
{
    if (!mOptions.floor || mFloorHeights.empty() || winner.setup.moveRoot || !winner.state.hasFree)
        return;
    for (const LineSetup::Point &point : winner.setup.points)
        if (point.kind == LineSetup::Point::Tether)
            return;
    const Skeleton &sk = character.skeleton;
    const double h = character.height;
    LineState free = winner.state;
    free.theta = free.freeTheta;
    Pose folded;
    mSolver.writePose(winner.setup, free, start, folded);
    const std::vector<RigidTransform> rest = restWorldTransforms(sk);
    bool lifted = false;
    for (const Limb &foot : mFeet) {
        const std::vector<RigidTransform> world = worldTransforms(sk, folded);
        double lift = 0;
        for (int j : foot.joints)
            lift = std::max(lift, mFloorHeights[j] - world[j].translation.y());
        if (lift <= 1e-6 * h)
            continue;
        RigidTransform end = world[foot.end];
        end.translation.y() += lift;
        foldKnee(sk, rest, foot, end, folded);
        lifted = true;
    }
    if (!lifted)
        return;
    // Every joint on or over the floor (a knee the free angles put under it), or the floor's solve stands.
    const std::vector<Vec3> world = worldPositions(sk, folded);
    for (int j = 0; j < sk.size(); ++j)
        if (world[j].y() < mFloorHeights[j] - 1e-6 * h)
            return;
    out = std::move(folded);
}

Status StrokeSolver::checkStray(const Character &character, const Stroke &stroke) const
{
    if (!(mOptions.strayDistance > 0) || mPrepared.samples.empty() || !(character.height > 0))
        return {};
    const Projector projector(stroke.camera, stroke.viewport);
    // The character's height on screen, at the depth of its nearest joint to the camera's axis.
    double nearest = std::numeric_limits<double>::infinity(), depth = 0;
    for (const RigidTransform &w : mWorld) {
        const double z = (w.translation - projector.eye).dot(projector.frame.forward);
        if (z > Projector::kMinDepth)
            depth = depth == 0 ? z : std::min(depth, z);
    }
    if (depth <= 0)
        return {};
    const double reach = mOptions.strayDistance * character.height * projector.sy / depth;
    for (const RigidTransform &w : mWorld) {
        const Vec2 q = projector.project(w.translation);
        for (const Vec2 &p : mPrepared.samples)
            nearest = std::min(nearest, (p - q).norm());
        if (nearest <= reach)
            return {};
    }
    return makeError("the stroke is too far from the character to pose it: draw over or near the body");
}

void StrokeSolver::keepWithinLimits(const Character &character, std::span<const int> path, Pose &out)
{
    // The line is fitted first and the body brought within its ranges after: problem (1) has no
    // term for them, and a knee that the line bends backwards has a forward twin with the same
    // ankle (anim/jointlimits.h), which the stroke cannot tell apart from the side. Only the
    // joints this stroke moved: a secondary stroke moves nothing outside its chain.
    auto lockedJoint = [&](int j) { return size_t(j) < mLocked.size() && mLocked[size_t(j)]; };
    mPathLimits.joints.clear();
    for (const JointLimit &limit : mLimits.joints)
        if (onPath(path, limit.joint) && onPath(path, limit.parent) && !lockedJoint(limit.joint) &&
            !lockedJoint(limit.parent))
            mPathLimits.joints.push_back(limit);
    if (!enforceJointLimits(character.skeleton, mPathLimits, out))
        return;
    for (const FootGuard &guard : mGuards)
        if (onPath(path, guard.ankle))
            applyFootGuard(character.skeleton, guard, out);
}

} // namespace linea
