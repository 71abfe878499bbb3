#pragma once

#include "skeleton/humanoid.h"

#include <optional>
#include <string>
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

/** Path of joints between two joints through the tree (empty when they are not connected). */
std::vector<int> jointPath(const Skeleton &skeleton, int from, int to);

} // namespace linea
