#pragma once

#include "skeleton/humanoid.h"

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace linea {

/**
 * Where a body line ends beyond its last joint (issue 26): a point fixed in `joint`'s frame, the
 * extremity's own tip when no single end site marks it (a head carrying a face rig, a hand its
 * fingers, a foot its toes and heel). Whatever hangs below `joint` rides with it rigidly: no
 * stroke on the line bends a face bone or a finger. joint -1: the line ends at its last joint.
 */
struct LineTip {
    int joint = -1;
    Vec3 offset = Vec3::Zero(); ///< in the joint's world frame: tip = world.translation + world.rotation * offset

    bool present() const { return joint >= 0; }
    Vec3 position(const RigidTransform &world) const { return world.translation + world.rotation * offset; }
};

/**
 * A body line (paper §2): a maximal linear chain of bones. `joints` is the path of joints from
 * the first end to the second; consecutive joints are parent and child, and each consecutive
 * pair is one bone. tips[0] (before joints.front()) and tips[1] (after joints.back()) add the
 * extremities' own bones where no end-site joint stands for them.
 */
struct BodyLine {
    std::string id;
    std::vector<int> joints;
    std::array<LineTip, 2> tips{};
};

/**
 * The line's points in order: tips[0], every joint, tips[1] (world positions of a pose's
 * transforms). What a stroke along the line is drawn through.
 */
std::vector<Vec3> linePoints(const BodyLine &line, std::span<const RigidTransform> world);

/**
 * The joints that ride with a line's ends: every descendant of an end joint that carries a tip
 * (face, eyes, fingers, toes, twist leaves), not on the line itself.
 */
std::vector<int> lineRiders(const Skeleton &skeleton, const BodyLine &line);

/** The leaf below an extremity joint along its own bone (head -> head top, foot -> toe tip). */
int extremityTip(const Skeleton &skeleton, int joint);

/**
 * An extremity's own tip (issue 26): the leaf of the one unbranched chain below it when it has
 * one (an end site, a foot's toe and its end site: `leaf` set, the chain's joints belong to the
 * line), else a point along its own bone as far as what it carries reaches (`tip`): a head or a
 * hand continues the bone before it (neck, forearm) to its farthest descendant along that
 * direction; a foot reaches its farthest leaf (the toes). What branches below (a face rig, eyes,
 * fingers, toes and a heel) then rides with the extremity.
 */
struct ExtremityEnd {
    int leaf = -1; ///< the end-site joint that is the tip, or -1
    LineTip tip;   ///< the virtual tip when there is no such leaf (and the joint has descendants)
};
ExtremityEnd extremityEnd(const Skeleton &skeleton, int joint, Extremity kind);

/**
 * What rides with an extremity, rigidly (issue 26; the import dialog lists them): every joint
 * below it but the end site that is its tip. Empty for a leaf or a joint with only an end site.
 */
std::vector<int> extremityRiders(const Skeleton &skeleton, int joint, Extremity kind);

/** The ten humanoid body lines, ids as in docs/conventions.md ("head-left_hand", ...). */
std::vector<BodyLine> humanoidBodyLines(const Skeleton &skeleton, const HumanoidMap &map);

/** leafBodyLines joins at most this many ends: 496 lines. */
constexpr int kMaxLineEnds = 32;

/**
 * Maximal chains between leaf bones of any rig; ids join the end joints' names with '-'. A rig
 * with more than kMaxLineEnds ends gets the lines between the kMaxLineEnds farthest from joint 0.
 */
std::vector<BodyLine> leafBodyLines(const Skeleton &skeleton);

/**
 * Limb lines (paper §7, issue 15): a chain from an interior joint out to a leaf's tip, posed
 * without a maximal line. The first joint stays where it is; only the joints below it move, and
 * a first joint with other children (the hips of the spine line) does not turn. Humanoids:
 * "left_arm" / "right_arm" (the upper arm, two bones above the hand, to the hand's tip),
 * "left_leg" / "right_leg" (the thigh, two bones above the foot, to the toe's tip), "neck" (the
 * neck's base, below where the arms join, to the head's tip) and "spine" (the root to the head's
 * tip), in that order (docs/conventions.md).
 */
std::vector<BodyLine> humanoidLimbLines(const Skeleton &skeleton, const HumanoidMap &map);

/**
 * Limb lines of any rig: for every end (as leafBodyLines), the chain from the child of its
 * nearest branching ancestor out to it; id "limb:" + the first joint's name.
 */
std::vector<BodyLine> leafLimbLines(const Skeleton &skeleton);

/** True for a limb line's id (the humanoid ones above, or "limb:..."). */
bool isLimbLineId(std::string_view id);

/** Path of joints between two joints through the tree (empty when they are not connected). */
std::vector<int> jointPath(const Skeleton &skeleton, int from, int to);

} // namespace linea
