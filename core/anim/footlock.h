#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "anim/contacts.h"
#include "anim/jointlimits.h"
#include "skeleton/skeleton.h"

#include <array>
#include <vector>

namespace linea {

struct SequenceKey;

/**
 * A limb held planted over one segment of a sequence (issue 13, "Foot lock between keys"): its
 * two keys plant the same joint at the same place, so every frame between keeps that joint
 * there and the extremity turned as planted, by two-bone IK on upper-middle-end.
 */
struct LimbLock {
    int segment = 0; ///< between keys segment and segment + 1
    Extremity extremity = Extremity::LeftFoot;
    int upper = -1, middle = -1, end = -1;
    int anchor = -1;                               ///< the planted joint that stays put
    Vec3 anchorA = Vec3::Zero(), anchorB = Vec3::Zero(); ///< its world position at both keys
    Vec3 offsetA = Vec3::Zero(), offsetB = Vec3::Zero(); ///< anchor from `end`, in end's world frame
    Quat endA = Quat::Identity(), endB = Quat::Identity(); ///< end's world rotation at both keys
    /// The bend-plane normal (upper->middle x middle->end) in upper's world frame, from a key
    /// where the limb is bent: used when the sampled limb is straight and has no plane of its own.
    Vec3 bendAxis = Vec3::UnitX();
};

/** When two keys plant a limb at "the same place". */
struct LimbLockOptions {
    double tolerance = 0.01; ///< × the character's height, between the two keys' contact positions
};

/**
 * The locks of a sequence: for every segment that moves (not a step) and every limb, the first
 * joint of the limb that both keys list among their contacts within tolerance of each other.
 * `contacts[k]` belongs to `keys[k]` (Keyframe::contacts); key poses give the positions held.
 */
std::vector<LimbLock> findLimbLocks(const Character &character, const std::vector<SequenceKey> &keys,
                                    const std::vector<std::vector<JointPin>> &contacts,
                                    const LimbLockOptions &options = {});

/**
 * Applies a lock at fraction u of its segment to an interpolated pose: the anchor goes to the
 * straight line between its two key positions, the end joint to the slerp of its key rotations,
 * the knee bends in the pose's own bend plane. Allocation-free (sampling calls it every frame).
 */
void applyLimbLock(const Skeleton &skeleton, const LimbLock &lock, double u, Pose &pose);

/**
 * Puts a limb's end joint (ankle, wrist) at `end` (world position and rotation) by the same IK,
 * bending in the pose's plane, or about the world's X axis (a knee forward) when the limb is straight.
 */
void plantLimb(const Skeleton &skeleton, const Limb &limb, const RigidTransform &end, Pose &pose);

/**
 * plantLimb on three joints (upper, its child middle, its grandchild end), allocation-free: a
 * straight limb bends about `bendAxis`, given in upper's frame (a knee's or elbow's hinge).
 */
void plantChain(const Skeleton &skeleton, int upper, int middle, int end, const RigidTransform &to,
                const Vec3 &bendAxis, Pose &pose);

/** World transform of joint j, by walking up its ancestors (no allocation); false past 64 of them. */
bool jointWorld(const Skeleton &skeleton, const Pose &pose, int j, RigidTransform &out);

/**
 * A foot kept on or above the floor between keys. Two keys can each stand on the floor while the
 * frames between swing a foot's toes through it: a walk's contact, front foot pointing down the
 * line, blended with the mirrored contact, its foot flat behind, put the passing frames' toes
 * 11 cm under the floor; the example jump's landing blended with its stand, the ankles 5.8 cm.
 * The sampler lifts such a foot back onto the floor.
 */
struct FootGuard {
    int hip = -1, knee = -1, ankle = -1;
    double ankleStanding = 0;     ///< the ankle's standing height (footStandingHeights)
    std::array<int, 8> toes{};    ///< the joints below the ankle (toes, end sites)
    std::array<double, 8> standing{}; ///< ... and the lowest each may go
    int toeCount = 0;
    /// Sinks smaller than this are left alone (1e-4 of the character's height): a foot the lock
    /// holds at its standing height sits a rounding error under it, and turning it would undo
    /// the lock's exact planted turn.
    double slack = 0;
    /// The ankle's range (issue 27): the foot turns up about the ankle no further than it allows,
    /// and the knee and hip lift the rest. kind is Ankle when set; joint -1 for a rig without it.
    JointLimit ankleLimit;
    /// The knee's hinge axis in the hip's frame (issue 27): a straight leg the guard bends folds
    /// its knee forwards about it, within the knee's range; world X (in the hip's rest frame) without limits.
    Vec3 kneeHinge = Vec3::Zero();
};

/** The humanoid's feet (humanoidLimbs) as guards, with their ankles' ranges; empty for a rig with no feet. */
std::vector<FootGuard> footGuards(const Character &character);

/**
 * An ankle under its standing height first goes back up to it by the foot lock's two-bone IK
 * (the knee bends, the foot keeps its turn); then the foot turns up about the ankle, about its
 * horizontal axis across the foot, until no joint below the ankle is under its standing height,
 * but no further than the ankle's range: what is still under then lifts the ankle by the same IK
 * (the knee bends; a foot never spins about its ankle to clear the floor, issue 27). Nothing when
 * neither is needed. Allocation-free.
 */
void applyFootGuard(const Skeleton &skeleton, const FootGuard &guard, Pose &pose);

} // namespace linea
