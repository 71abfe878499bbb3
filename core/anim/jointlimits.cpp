// Anatomical ranges of a humanoid's knees, elbows and ankles (issue 27), how far a pose is outside
// them, and the projection that brings it back (docs/solver.md, "Joint limits").
#include "anim/jointlimits.h"

#include "anim/contacts.h"
#include "anim/footlock.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace linea {

namespace {

/**
 * Ranges from the anatomy literature (docs/solver.md, "Joint limits", cites them), widened where
 * real motion capture goes past them, since the limits are read from each rig's own rest pose and
 * that rest is not the anatomical zero (tuned on CMU 01_01 and Boxing_Toes; 01_03 held out):
 * - knee flexion 0-150 (AAOS 0-135, 150-160 passive; Boxing_Toes kneels at 164, so 165); the
 *   rest's hinge axis is a guess (across the body), so 30 degrees out of its plane and 35 of
 *   tibial rotation, which real knees and rigs' rests show (Boxing_Toes: 28 and 33);
 * - elbow flexion 0-150 (AAOS), forearm pronation and supination about 80-90 each, which rigs
 *   put at the elbow or the wrist; the forearm's hinge leans from the rest's (CMU 30, Boxing 54);
 * - ankle plantarflexion 50 (AAOS), dorsiflexion 20 unloaded but about 45 in a weight-bearing
 *   lunge (Bennell et al. 1998), which a crouch on flat feet needs (CMU's jumps reach 41-43);
 *   inversion and eversion 35 and 15 about the foot's own axis, forefoot adduction 20 and
 *   abduction 10, widened to 45 and 40 by rests that turn the foot (Boxing_Toes: 40, 35).
 * What the limits are for is what no body does: a knee or elbow bent backwards, a foot turned
 * toes-behind-heel or folded flat against the shin. The swivel a hinge's fix may give its limb is
 * the hip's rotation (45 in and out, AAOS) and the shoulder's (70-90).
 */
constexpr JointRange kKnee{0.0, degrees(165), degrees(30), degrees(35), degrees(45)};
constexpr JointRange kElbow{0.0, degrees(150), degrees(55), degrees(90), degrees(90)};
constexpr JointRange kAnkle{degrees(-55), degrees(45), degrees(40), degrees(45)};

bool isFoot(Extremity e)
{
    return e == Extremity::LeftFoot || e == Extremity::RightFoot;
}

/** `v` without its component along unit `along`, normalised; zero when nearly parallel. */
Vec3 normalPart(const Vec3 &v, const Vec3 &along)
{
    const Vec3 n = v - v.dot(along) * along;
    return n.norm() > 0.2 * v.norm() ? Vec3(n.normalized()) : Vec3::Zero();
}

/** The character's facing at rest: across from its right limbs to its left ones, level. */
Vec3 restFacing(const HumanoidMap &map, const std::vector<Vec3> &rest)
{
    const Vec3 left = 0.5 * (rest[map.joint(Extremity::LeftHand)] + rest[map.joint(Extremity::LeftFoot)]);
    const Vec3 right = 0.5 * (rest[map.joint(Extremity::RightHand)] + rest[map.joint(Extremity::RightFoot)]);
    Vec3 f = (left - right).cross(Vec3::UnitY());
    f.y() = 0;
    return f.norm() > 1e-9 ? Vec3(f.normalized()) : Vec3(Vec3::UnitZ());
}

/** The joint's turn from rest, in the body's axes at rest (the parent held at rest). */
Quat bodyTurn(const JointLimit &limit, const Pose &pose)
{
    return (limit.restWorld * pose.rotations[size_t(limit.joint)] * limit.restWorld.conjugate()).normalized();
}

double wrapAngle(double a)
{
    while (a > std::numbers::pi)
        a -= 2 * std::numbers::pi;
    while (a < -std::numbers::pi)
        a += 2 * std::numbers::pi;
    return a;
}

/** The twist about `along` left when the swing of `along` is taken out of `turn`. */
double twistAngle(const Quat &turn, const Vec3 &along)
{
    const Vec3 swung = turn * along;
    const Quat twist = Quat::FromTwoVectors(along, swung).conjugate() * turn;
    return wrapAngle(2 * std::atan2(twist.vec().dot(along), twist.w()));
}

/** Writes the limited joint's rotation from a turn in the body's axes. */
void setTurn(const JointLimit &limit, const Quat &turn, Pose &pose)
{
    pose.rotations[size_t(limit.joint)] = (limit.restWorld.conjugate() * turn * limit.restWorld).normalized();
}

/**
 * Spins the limb (parent, joint, end) about the line from parent to end, by at most the range's
 * swivel, so that the joint comes as near `was` as it can; the end stays where it is.
 */
void swivelTowards(const Skeleton &skeleton, const JointLimit &limit, const Vec3 &was, Pose &pose)
{
    RigidTransform parent, middle, end;
    if (limit.range.maxSwivel <= 0 || !jointWorld(skeleton, pose, limit.parent, parent) ||
        !jointWorld(skeleton, pose, limit.joint, middle) || !jointWorld(skeleton, pose, limit.end, end))
        return;
    const Vec3 line = end.translation - parent.translation;
    if (line.norm() < 1e-12)
        return;
    const Vec3 u = line.normalized();
    Vec3 now = middle.translation - parent.translation, then = was - parent.translation;
    now -= now.dot(u) * u;
    then -= then.dot(u) * u;
    // A nearly straight limb has no knee to keep and an ill-posed spin: rounding in its tiny
    // offsets swung the whole leg (a rig in centimetres replayed 0.24 px from the same in metres).
    // The spin fades in from 2 % to 10 % of the line's length off it.
    const double offset = std::min(now.norm(), then.norm()) / line.norm();
    const double fade = std::clamp((offset - 0.02) / 0.08, 0.0, 1.0);
    if (fade <= 0)
        return;
    const double spin = fade * std::clamp(std::atan2(u.dot(now.cross(then)), now.dot(then)), -limit.range.maxSwivel,
                                          limit.range.maxSwivel);
    const int grand = skeleton.parents[size_t(limit.parent)];
    RigidTransform above;
    if (grand >= 0 && !jointWorld(skeleton, pose, grand, above))
        return;
    pose.rotations[size_t(limit.parent)] =
        (skeleton.restRotations[size_t(limit.parent)].conjugate() * above.rotation.conjugate() *
         Quat(Eigen::AngleAxisd(spin, u)) * parent.rotation)
            .normalized();
}

/** The knee or elbow as a hinge bent forwards, the ankle or wrist kept where it was. */
void enforceHinge(const Skeleton &skeleton, const JointLimit &limit, const JointAngles &angles, Pose &pose)
{
    RigidTransform end;
    if (!jointWorld(skeleton, pose, limit.end, end))
        return;
    const Quat endOnBone = pose.rotations[size_t(limit.end)];
    RigidTransform middleWas;
    if (!jointWorld(skeleton, pose, limit.joint, middleWas))
        return;
    const Quat turn = bodyTurn(limit, pose);
    const double bent = std::acos(std::clamp(limit.along.dot(turn * limit.along), -1.0, 1.0));
    const double flex = std::clamp(bent, limit.range.minFlex, limit.range.maxFlex - kLimitSlack);
    const double twist = std::clamp(angles.twist, -limit.range.maxTwist + kLimitSlack, limit.range.maxTwist - kLimitSlack);
    const Vec3 hinge = limit.along.cross(limit.bend);
    setTurn(limit, Quat(Eigen::AngleAxisd(flex, hinge)) * Quat(Eigen::AngleAxisd(twist, limit.along)), pose);
    // The hinge's axis in the parent's frame is constant: the parent's turn carries it.
    const int parent = limit.parent;
    const Quat parentRest = limit.restWorld * skeleton.restRotations[size_t(limit.joint)].conjugate();
    plantChain(skeleton, parent, limit.joint, limit.end, end, parentRest.conjugate() * hinge, pose);
    swivelTowards(skeleton, limit, middleWas.translation, pose);
    if (end.translation.y() > limit.endOnFloor) {
        pose.rotations[size_t(limit.end)] = endOnBone;
    } else if (RigidTransform middle; jointWorld(skeleton, pose, limit.joint, middle)) {
        pose.rotations[size_t(limit.end)] =
            (skeleton.restRotations[size_t(limit.end)].conjugate() * middle.rotation.conjugate() * end.rotation)
                .normalized();
    }
    // An end nearer than the folded hinge reaches cannot stay: the hinge keeps its fold instead.
    const JointAngles now = jointAngles(limit, pose);
    if (rangeExcess(limit.range, now) > kLimitSlack)
        setTurn(limit,
                Quat(Eigen::AngleAxisd(std::clamp(now.flex, limit.range.minFlex, limit.range.maxFlex - kLimitSlack),
                                       hinge)) *
                    Quat(Eigen::AngleAxisd(twist, limit.along)),
                pose);
}

void enforceAnkle(const JointLimit &limit, const JointAngles &angles, Pose &pose)
{
    const JointRange &r = limit.range;
    const double s = kLimitSlack;
    const double flex = std::clamp(angles.flex, r.minFlex + s, r.maxFlex - s);
    const double side = std::clamp(angles.side, -r.maxSide + s, r.maxSide - s);
    const double twist = std::clamp(angles.twist, -r.maxTwist + s, r.maxTwist - s);
    const Vec3 hinge = limit.along.cross(limit.bend);
    const Vec3 swung =
        std::cos(side) * (std::cos(flex) * limit.along + std::sin(flex) * limit.bend) + std::sin(side) * hinge;
    setTurn(limit, Quat::FromTwoVectors(limit.along, swung) * Quat(Eigen::AngleAxisd(twist, limit.along)), pose);
}

} // namespace

JointLimits humanoidJointLimits(const Character &character)
{
    JointLimits limits;
    if (!character.humanoid)
        return limits;
    const Skeleton &s = character.skeleton;
    const std::vector<RigidTransform> rest = restWorldTransforms(s);
    std::vector<Vec3> at(rest.size());
    for (size_t j = 0; j < rest.size(); ++j)
        at[j] = rest[j].translation;
    const Vec3 facing = restFacing(*character.humanoid, at);
    double sole = at.empty() ? 0.0 : at.front().y(); // where a hand on the floor is (contacts.h)
    for (const Vec3 &p : at)
        sole = std::min(sole, p.y());
    sole = std::max(sole, 0.0);
    for (const Limb &limb : humanoidLimbs(character)) {
        const bool foot = isFoot(limb.extremity);
        JointLimit hinge;
        hinge.kind = foot ? LimitKind::Knee : LimitKind::Elbow;
        hinge.limb = limb.extremity;
        hinge.joint = limb.middle;
        hinge.parent = limb.upper;
        hinge.end = limb.end;
        hinge.restWorld = rest[size_t(limb.middle)].rotation;
        hinge.along = (at[size_t(limb.end)] - at[size_t(limb.middle)]).normalized();
        // A knee folds the shin back, an elbow the forearm forward.
        hinge.bend = normalPart(foot ? Vec3(-facing) : facing, hinge.along);
        hinge.range = foot ? kKnee : kElbow;
        hinge.endOnFloor = (foot ? std::clamp(at[size_t(limb.end)].y(), 0.0, 0.1 * character.height) : sole) +
                           kContactTolerance * character.height;
        if (!hinge.bend.isZero())
            limits.joints.push_back(hinge);
        if (!foot)
            continue;
        // The foot's bone: from the ankle to what lies farthest below it (toe tip, end site).
        JointLimit ankle;
        ankle.kind = LimitKind::Ankle;
        ankle.limb = limb.extremity;
        ankle.joint = limb.end;
        ankle.parent = limb.middle;
        ankle.restWorld = rest[size_t(limb.end)].rotation;
        Vec3 toe = Vec3::Zero();
        for (int j : limb.joints)
            if ((at[size_t(j)] - at[size_t(limb.end)]).norm() > toe.norm())
                toe = at[size_t(j)] - at[size_t(limb.end)];
        ankle.along = toe.norm() > 1e-9 ? Vec3(toe.normalized()) : facing;
        ankle.bend = normalPart(Vec3::UnitY(), ankle.along);
        ankle.range = kAnkle;
        if (!ankle.bend.isZero())
            limits.joints.push_back(ankle);
    }
    // Hinges before ankles: a hinge's fix keeps its end turned as it was, which the ankle then clamps.
    std::stable_partition(limits.joints.begin(), limits.joints.end(),
                          [](const JointLimit &l) { return l.kind != LimitKind::Ankle; });
    return limits;
}

JointAngles jointAngles(const JointLimit &limit, const Pose &pose)
{
    const Quat turn = bodyTurn(limit, pose);
    const Vec3 swung = turn * limit.along;
    const Vec3 hinge = limit.along.cross(limit.bend);
    JointAngles a;
    a.flex = std::atan2(swung.dot(limit.bend), swung.dot(limit.along));
    a.side = std::asin(std::clamp(swung.dot(hinge), -1.0, 1.0));
    a.twist = twistAngle(turn, limit.along);
    return a;
}

double rangeExcess(const JointRange &range, const JointAngles &a)
{
    return std::max({0.0, range.minFlex - a.flex, a.flex - range.maxFlex, std::abs(a.side) - range.maxSide,
                     std::abs(a.twist) - range.maxTwist});
}

LimitExcess worstLimitExcess(const JointLimits &limits, const Pose &pose)
{
    LimitExcess worst;
    for (const JointLimit &limit : limits.joints) {
        const double e = rangeExcess(limit.range, jointAngles(limit, pose));
        if (e > worst.radians)
            worst = {e, limit.joint, limit.kind};
    }
    return worst;
}

std::string_view limitKindName(LimitKind kind)
{
    switch (kind) {
    case LimitKind::Knee: return "knee";
    case LimitKind::Elbow: return "elbow";
    case LimitKind::Ankle: return "ankle";
    }
    return "joint";
}

bool enforceJointLimits(const Skeleton &skeleton, const JointLimits &limits, Pose &pose)
{
    bool changed = false;
    for (const JointLimit &limit : limits.joints) {
        if (limit.joint >= skeleton.size() || size_t(limit.joint) >= pose.rotations.size())
            continue;
        const JointAngles angles = jointAngles(limit, pose);
        if (rangeExcess(limit.range, angles) <= kLimitSlack)
            continue;
        if (limit.kind == LimitKind::Ankle)
            enforceAnkle(limit, angles, pose);
        else
            enforceHinge(skeleton, limit, angles, pose);
        changed = true;
    }
    return changed;
}

} // namespace linea
