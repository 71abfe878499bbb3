#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "character/character.h"

#include <array>
#include <string_view>
#include <vector>

namespace linea {

/**
 * The anatomical range of one joint of a humanoid (issue 27, "Joint limits"), read from the
 * joint's turn relative to its rest pose, expressed in the body's axes at rest (the character's
 * left, up and facing). The turn is split into a swing of the joint's bone and a twist about it:
 *
 * - `flex`: the swing's angle towards `bend` (a knee's shin towards the back, an elbow's forearm
 *   towards the front, a foot's toes up: dorsiflexion), negative away from it;
 * - `side`: the swing out of the plane of `along` and `bend`;
 * - `twist`: the turn about `along`.
 *
 * Angles are in radians; ranges in docs/solver.md, "Joint limits", with their sources.
 */
struct JointRange {
    double minFlex = 0, maxFlex = 0;
    double maxSide = 0;  ///< |side| beyond it is out of range
    double maxTwist = 0; ///< |twist| beyond it is out of range
};

enum class LimitKind { Knee, Elbow, Ankle };

struct JointLimit {
    LimitKind kind = LimitKind::Knee;
    Extremity limb = Extremity::LeftFoot;
    int joint = -1;  ///< the limited joint (knee, elbow, ankle)
    int parent = -1; ///< the joint above it (hip, shoulder, knee)
    int end = -1;    ///< for a hinge: the joint its bone leads to (ankle, wrist); else -1
    Quat restWorld = Quat::Identity(); ///< the joint's world rotation at rest
    Vec3 along = Vec3::UnitY();        ///< the joint's bone at rest, world, unit
    Vec3 bend = Vec3::UnitZ();         ///< where flexion swings it at rest, world, unit, normal to along
    JointRange range;
};

/** A humanoid's limited joints: knees, elbows and ankles. Empty for a rig with no humanoid map. */
struct JointLimits {
    std::vector<JointLimit> joints;
    bool empty() const { return joints.empty(); }
};

/** The limits of a character's knees, elbows and ankles (humanoidLimbs); empty for other rigs. */
JointLimits humanoidJointLimits(const Character &character);

/** A joint's turn as the limits read it (radians). */
struct JointAngles {
    double flex = 0, side = 0, twist = 0;
};
JointAngles jointAngles(const JointLimit &limit, const Pose &pose);

/** How far the angles are outside the range: the largest excess of the three, 0 within (radians). */
double rangeExcess(const JointRange &range, const JointAngles &angles);

/** The worst excess over every limited joint of a pose (radians), and which joint it is. */
struct LimitExcess {
    double radians = 0;
    int joint = -1;
    LimitKind kind = LimitKind::Knee;
};
LimitExcess worstLimitExcess(const JointLimits &limits, const Pose &pose);

/** "knee", "elbow", "ankle". */
std::string_view limitKindName(LimitKind kind);

/**
 * Brings every limited joint of a pose within its range, hinges first, then ankles:
 *
 * - a knee or elbow out of range (bent backwards, sideways, past its fold, twisted) becomes a
 *   hinge bent forwards by the same angle (within its fold) about its own axis, and the hip or
 *   shoulder swings it so that the ankle or wrist stays where it was, turned as it was: a knee
 *   bent backwards bends forwards, a leg bent sideways bends its knee forwards;
 * - an ankle out of range is clamped to it: the foot turns about the ankle.
 *
 * Joints within range are left bit for bit. Allocation-free (sampling calls it every frame).
 * Returns true when it changed anything.
 */
bool enforceJointLimits(const Skeleton &skeleton, const JointLimits &limits, Pose &pose);

/** Degrees to radians, for the ranges. */
constexpr double degrees(double d) { return d * 3.14159265358979323846 / 180.0; }

/** A small margin the solve and the sampler leave inside every range, so rounding never reads as out. */
constexpr double kLimitSlack = 1e-6;

} // namespace linea
