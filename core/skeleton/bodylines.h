#pragma once

#include "skeleton/humanoid.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace linea {

/**
 * A body line (paper §2): a maximal linear chain of bones. `joints` is the path of joints from
 * the first end's tip to the second end's tip; consecutive joints are parent and child, and
 * each consecutive pair is one bone.
 */
struct BodyLine {
    std::string id;
    std::vector<int> joints;
};

/** The leaf below an extremity joint along its own bone (head -> head top, foot -> toe tip). */
int extremityTip(const Skeleton &skeleton, int joint);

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
