#pragma once
// eval/: what a secondary stroke must leave alone (issue 12, section 4): every joint outside the
// chain it moves, and the head, which a clavicle must not shrug a shoulder into.

#include "character/character.h"

#include <string>
#include <vector>

namespace linea {

/**
 * Per joint, 1 where a stroke solved on `line` may move it: the line's joints that nothing of
 * `primary` (locked; may be null) hangs below, and their descendants. With no primary, the
 * whole line and the root's subtree, that is every joint: a line of action moves the root.
 */
std::vector<unsigned char> movedChain(const Character &character, const BodyLine &line, const BodyLine *primary);

/**
 * The largest world distance any joint outside movedChain(solvedLine, primaryLine) moved between
 * `start` and `solved`, over the 3D length of the solved line (0 when a line is unknown).
 */
double outsideChainMove(const Character &character, const std::string &solvedLine, const std::string &primaryLine,
                        const Pose &start, const Pose &solved);

/// A shoulder ending nearer the neck and head than this fraction of its start distance less
/// than it was (and than the generating pose has it) is shrugged into the head.
constexpr double kShoulderShrugTolerance = 0.10;

/**
 * Whether a clavicle lifted a shoulder (the upper joint of an arm: LeftArm, RightArm) into the
 * head: the shoulder's distance to the neck and head (the polyline from the neck's base to the
 * head's tip) is smaller in `solved` than the smaller of `start`'s and `target`'s by more than
 * kShoulderShrugTolerance x `start`'s. Pass `start` as `target` when there is no generating pose.
 * False for rigs without a humanoid map.
 */
bool shoulderIntoHead(const Character &character, const Pose &start, const Pose &target, const Pose &solved);

} // namespace linea
