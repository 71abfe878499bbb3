// The foot lock between keys: which limbs two neighbouring keys plant at the same place, and the
// two-bone IK that keeps them there at the frames between (docs/export.md, "Contacts and the foot lock").
#include "anim/footlock.h"

#include "anim/pinops.h"
#include "anim/sampler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace linea {

namespace {

/** upper->middle x middle->end, or zero when the limb is straight. */
Vec3 bendNormal(const std::vector<RigidTransform> &world, const LimbLock &lock)
{
    const Vec3 thigh = world[lock.middle].translation - world[lock.upper].translation;
    const Vec3 shin = world[lock.end].translation - world[lock.middle].translation;
    const Vec3 n = thigh.cross(shin);
    return n.norm() > 1e-3 * thigh.norm() * shin.norm() ? Vec3(n.normalized()) : Vec3::Zero();
}

/** The bend axis in upper's frame: from whichever key bends the limb, else the world's X (knees forward). */
Vec3 bendAxis(const std::vector<RigidTransform> &a, const std::vector<RigidTransform> &b,
              const LimbLock &lock)
{
    if (const Vec3 n = bendNormal(a, lock); !n.isZero())
        return a[lock.upper].rotation.conjugate() * n;
    if (const Vec3 n = bendNormal(b, lock); !n.isZero())
        return b[lock.upper].rotation.conjugate() * n;
    return a[lock.upper].rotation.conjugate() * Vec3::UnitX();
}

RigidTransform localOf(const Skeleton &s, const Pose &pose, int j)
{
    RigidTransform local{s.restRotations[j] * pose.rotations[j], s.restTranslations[j]};
    if (s.parents[j] < 0)
        local.translation += pose.root - s.restTranslations[0];
    return local;
}

/** World transform of joint j by walking up its ancestors; false past 64 of them. */
bool worldOf(const Skeleton &s, const Pose &pose, int j, RigidTransform &out)
{
    std::array<int, 64> chain;
    int n = 0;
    for (int i = j; i >= 0; i = s.parents[i]) {
        if (n == static_cast<int>(chain.size()))
            return false;
        chain[n++] = i;
    }
    out = RigidTransform{};
    for (int c = n - 1; c >= 0; --c)
        out = out * localOf(s, pose, chain[c]);
    return true;
}

} // namespace

std::vector<LimbLock> findLimbLocks(const Character &character, const std::vector<SequenceKey> &keys,
                                    const std::vector<std::vector<JointPin>> &contacts,
                                    const LimbLockOptions &options)
{
    std::vector<LimbLock> locks;
    const std::vector<Limb> limbs = humanoidLimbs(character);
    if (limbs.empty() || keys.size() < 2 || contacts.size() != keys.size())
        return locks;
    const Skeleton &s = character.skeleton;
    const double tolerance = options.tolerance * character.height;
    std::vector<RigidTransform> a, b = worldTransforms(s, keys[0].pose);
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        a = std::move(b);
        b = worldTransforms(s, keys[k + 1].pose);
        if (keys[k].interpolation == Interpolation::Step)
            continue; // the segment holds key k, planted feet and all
        for (const Limb &limb : limbs) {
            LimbLock lock;
            for (int j : limb.joints) {
                const JointPin *pa = findPin(contacts[k], s.names[j]);
                const JointPin *pb = findPin(contacts[k + 1], s.names[j]);
                if (pa && pb && (pa->position - pb->position).norm() <= tolerance) {
                    lock.anchor = j;
                    break;
                }
            }
            if (lock.anchor < 0)
                continue;
            lock.segment = static_cast<int>(k);
            lock.extremity = limb.extremity;
            lock.upper = limb.upper;
            lock.middle = limb.middle;
            lock.end = limb.end;
            lock.anchorA = a[lock.anchor].translation;
            lock.anchorB = b[lock.anchor].translation;
            lock.endA = a[lock.end].rotation;
            lock.endB = b[lock.end].rotation;
            lock.offsetA = lock.endA.conjugate() * (lock.anchorA - a[lock.end].translation);
            lock.offsetB = lock.endB.conjugate() * (lock.anchorB - b[lock.end].translation);
            lock.bendAxis = bendAxis(a, b, lock);
            locks.push_back(lock);
        }
    }
    return locks;
}

void applyLimbLock(const Skeleton &s, const LimbLock &lock, double u, Pose &pose)
{
    RigidTransform wParent;
    if (s.parents[lock.upper] >= 0 && !worldOf(s, pose, s.parents[lock.upper], wParent))
        return;
    const RigidTransform wUpper = wParent * localOf(s, pose, lock.upper);
    const RigidTransform wMiddle = wUpper * localOf(s, pose, lock.middle);
    const RigidTransform wEnd = wMiddle * localOf(s, pose, lock.end);

    // Where the end joint must be for the anchor to sit on its planted line, turned as planted.
    const Quat endRotation = lock.endA.slerp(u, lock.endB).normalized();
    const Vec3 anchor = (1 - u) * lock.anchorA + u * lock.anchorB;
    const Vec3 target = anchor - endRotation * ((1 - u) * lock.offsetA + u * lock.offsetB);

    const Vec3 h = wUpper.translation, k = wMiddle.translation, a = wEnd.translation;
    const double l1 = (k - h).norm(), l2 = (a - k).norm();
    if (l1 == 0 || l2 == 0)
        return;
    Vec3 n = (k - h).cross(a - k);
    if (n.norm() <= 1e-6 * l1 * l2) { // straight: bend where the keys bend it, across the limb
        const Vec3 along = (a - h).normalized();
        n = wUpper.rotation * lock.bendAxis;
        n -= n.dot(along) * along;
        if (n.norm() <= 1e-6)
            return;
    }
    n.normalize();
    // The knee's interior angle that puts the end at the target's distance from the hip (law of
    // cosines), reached by turning the lower bone about the bend normal; then the hip swings it on.
    const double reach = std::clamp((target - h).norm(), std::abs(l1 - l2) * (1 + 1e-9), (l1 + l2) * (1 - 1e-9));
    const double cosWanted = std::clamp((l1 * l1 + l2 * l2 - reach * reach) / (2 * l1 * l2), -1.0, 1.0);
    const double cosNow = std::clamp((h - k).dot(a - k) / (l1 * l2), -1.0, 1.0);
    const Quat knee(Eigen::AngleAxisd(std::acos(cosNow) - std::acos(cosWanted), n));
    const Vec3 bentEnd = k + knee * (a - k);
    const Quat hip = Quat::FromTwoVectors(bentEnd - h, target - h);

    // World changes back to rotations relative to rest: local = rest · rotation.
    pose.rotations[lock.upper] =
        (s.restRotations[lock.upper].conjugate() * wParent.rotation.conjugate() * hip * wUpper.rotation).normalized();
    pose.rotations[lock.middle] =
        (s.restRotations[lock.middle].conjugate() * wUpper.rotation.conjugate() * knee * wMiddle.rotation)
            .normalized();
    const Quat middleNow = hip * knee * wMiddle.rotation;
    pose.rotations[lock.end] =
        (s.restRotations[lock.end].conjugate() * middleNow.conjugate() * endRotation).normalized();
}

void plantChain(const Skeleton &skeleton, int upper, int middle, int end, const RigidTransform &to,
                const Vec3 &bendAxis, Pose &pose)
{
    LimbLock hold;
    hold.upper = upper;
    hold.middle = middle;
    hold.end = hold.anchor = end;
    hold.anchorA = hold.anchorB = to.translation;
    hold.endA = hold.endB = to.rotation;
    hold.bendAxis = bendAxis;
    applyLimbLock(skeleton, hold, 0, pose);
}

bool jointWorld(const Skeleton &skeleton, const Pose &pose, int j, RigidTransform &out)
{
    return worldOf(skeleton, pose, j, out);
}

namespace {
/** plantLimb on the three joints alone (no Limb, no allocation), a straight limb bent about world X. */
void plantEnd(const Skeleton &skeleton, int upperJoint, int middle, int end, const RigidTransform &to, Pose &pose)
{
    RigidTransform upper;
    if (!worldOf(skeleton, pose, upperJoint, upper))
        return;
    plantChain(skeleton, upperJoint, middle, end, to, upper.rotation.conjugate() * Vec3::UnitX(), pose);
}
} // namespace

void plantLimb(const Skeleton &skeleton, const Limb &limb, const RigidTransform &end, Pose &pose)
{
    plantEnd(skeleton, limb.upper, limb.middle, limb.end, end, pose);
}

std::vector<FootGuard> footGuards(const Character &character)
{
    std::vector<FootGuard> guards;
    const std::vector<double> standing = footStandingHeights(character);
    const JointLimits limits = humanoidJointLimits(character);
    for (const Limb &limb : humanoidLimbs(character)) {
        if (limb.extremity != Extremity::LeftFoot && limb.extremity != Extremity::RightFoot)
            continue;
        FootGuard guard;
        guard.ankle = limb.end;
        guard.knee = limb.middle;
        guard.hip = limb.upper;
        guard.ankleStanding = standing[size_t(limb.end)];
        guard.slack = 1e-4 * character.height;
        guard.ankleLimit.joint = -1;
        for (const JointLimit &l : limits.joints) {
            if (l.kind == LimitKind::Ankle && l.joint == limb.end)
                guard.ankleLimit = l;
            if (l.kind == LimitKind::Knee && l.joint == limb.middle)
                guard.kneeHinge = (l.restWorld * character.skeleton.restRotations[size_t(l.joint)].conjugate()).conjugate() *
                                  l.along.cross(l.bend);
        }
        for (int j : limb.joints)
            if (j != limb.end && guard.toeCount < int(guard.toes.size())) {
                guard.toes[size_t(guard.toeCount)] = j;
                guard.standing[size_t(guard.toeCount++)] = standing[size_t(j)];
            }
        if (guard.toeCount > 0)
            guards.push_back(guard);
    }
    return guards;
}

namespace {
/** The guard's two-bone IK: a straight leg bends its knee about its hinge when it has one. */
void liftAnkle(const Skeleton &s, const FootGuard &guard, const RigidTransform &to, Pose &pose)
{
    if (guard.kneeHinge.isZero()) {
        plantEnd(s, guard.hip, guard.knee, guard.ankle, to, pose);
        return;
    }
    // kneeHinge is fixed in the hip's frame: the hip's turn carries it (applyLimbLock's bend axis).
    plantChain(s, guard.hip, guard.knee, guard.ankle, to, guard.kneeHinge, pose);
}
} // namespace

void applyFootGuard(const Skeleton &s, const FootGuard &guard, Pose &pose)
{
    RigidTransform ankle;
    if (!worldOf(s, pose, guard.ankle, ankle))
        return;
    if (ankle.translation.y() < guard.ankleStanding - guard.slack) {
        // The whole foot is down (a crouch blended with a stand straightens the legs late): the
        // knee bends to put the ankle back at its standing height, the foot turned as it was.
        RigidTransform up = ankle;
        up.translation.y() = guard.ankleStanding;
        liftAnkle(s, guard, up, pose);
        if (!worldOf(s, pose, guard.ankle, ankle) || ankle.translation.y() < guard.ankleStanding - 1e-9)
            return; // out of the leg's reach
    }
    // The toes' positions from the ankle, and the foot's heading (ankle to its farthest toe, level).
    std::array<Vec3, 8> offset{};
    Vec3 forward = Vec3::Zero();
    double under = 0;
    for (int t = 0; t < guard.toeCount; ++t) {
        RigidTransform toe;
        if (!worldOf(s, pose, guard.toes[size_t(t)], toe))
            return;
        offset[size_t(t)] = toe.translation - ankle.translation;
        under = std::max(under, guard.standing[size_t(t)] - toe.translation.y());
        if (Vec3(offset[size_t(t)].x(), 0, offset[size_t(t)].z()).norm() > forward.norm())
            forward = Vec3(offset[size_t(t)].x(), 0, offset[size_t(t)].z());
    }
    const bool limited = guard.ankleLimit.joint == guard.ankle;
    if (!(under > guard.slack) || (!limited && forward.norm() < 1e-9))
        return;
    RigidTransform parent;
    const int p = s.parents[guard.ankle];
    if (p >= 0 && !worldOf(s, pose, p, parent))
        return;
    // Turning about it lifts the toes: the ankle's own axis of dorsiflexion, carried by the shin,
    // where the ankle has one. The level axis across the foot's heading flipped with the heading
    // when a foot pointed nearly straight down, and the guard turned it toes-behind-heel (issue 27).
    Vec3 axis = forward.norm() > 1e-9 ? Vec3(forward.normalized().cross(Vec3::UnitY())) : Vec3::UnitX();
    if (limited) {
        const JointLimit &l = guard.ankleLimit;
        const Quat shinRest = l.restWorld * s.restRotations[size_t(guard.ankle)].conjugate();
        axis = (parent.rotation * shinRest.conjugate() * l.along.cross(l.bend)).normalized();
    }
    auto clearance = [&](double a) {
        const Quat q(Eigen::AngleAxisd(a, axis));
        double c = std::numeric_limits<double>::infinity();
        for (int t = 0; t < guard.toeCount; ++t)
            c = std::min(c, ankle.translation.y() + (q * offset[size_t(t)]).y() - guard.standing[size_t(t)]);
        return c;
    };
    auto turnedBy = [&](double a) {
        return (s.restRotations[guard.ankle].conjugate() * parent.rotation.conjugate() *
                Quat(Eigen::AngleAxisd(a, axis)) * ankle.rotation)
            .normalized();
    };
    // The furthest the ankle lets the foot turn up, from where it is (within range, or as far
    // out as it already was: the guard never takes an ankle further out of range).
    double reach = std::numbers::pi / 2;
    if (limited) {
        const Quat was = pose.rotations[guard.ankle];
        auto excessAt = [&](double a) {
            pose.rotations[guard.ankle] = turnedBy(a);
            const double e = rangeExcess(guard.ankleLimit.range, jointAngles(guard.ankleLimit, pose));
            pose.rotations[guard.ankle] = was;
            return e;
        };
        const double allowed = std::max(excessAt(0), kLimitSlack);
        if (excessAt(reach) > allowed) {
            double in = 0, out = reach;
            for (int i = 0; i < 30; ++i) {
                const double mid = 0.5 * (in + out);
                (excessAt(mid) > allowed ? out : in) = mid;
            }
            reach = in;
        }
    }
    double lo = 0, hi = reach;
    if (clearance(hi) < 0) {
        if (reach >= std::numbers::pi / 2)
            return; // not even a foot pointing up clears it
        // As far as the ankle goes, then the leg lifts the ankle by what is still under.
        const double still = -clearance(hi);
        pose.rotations[guard.ankle] = turnedBy(hi);
        RigidTransform up;
        if (!worldOf(s, pose, guard.ankle, up))
            return;
        up.translation.y() += still;
        liftAnkle(s, guard, up, pose);
        return;
    }
    for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (clearance(mid) < 0 ? lo : hi) = mid;
    }
    pose.rotations[guard.ankle] = turnedBy(hi);
}

} // namespace linea
