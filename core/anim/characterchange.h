#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "anim/sameskeleton.h"
#include "character/character.h"
#include "project/project.h"
#include "solve/bodylinechoice.h"

#include <map>
#include <optional>
#include <string>

namespace linea {

/**
 * How a character is another one's again: the same skeleton (anim/sameskeleton.h) with the same
 * body and limb lines through the same joints, so that every stroke means what it meant.
 */
struct CharacterMatch {
    SkeletonMatch skeleton;
    std::map<std::string, std::string> lineIds; ///< each old line's id -> its id on the new rig
};

/** The match, or nullopt when `to` is another rig (or its extremities were chosen otherwise). */
std::optional<CharacterMatch> matchSameCharacter(const Character &from, const Character &to);

/**
 * Carries the project onto the same character again: every pose and base pose keeps its
 * rotations (re-expressed where the new rig's rest rotations differ) and its root position, in
 * the new units (the match's scale, about the origin: the floor stays the floor, so replaying a
 * stroke solves as before and an export writes the same motion). Stroke cameras, pins and
 * contacts are scaled alike, so each stroke projects where it did onto the pose it posed. Joint
 * names and line ids become the new rig's. Nothing is solved.
 */
void carryOverProject(Project &project, const Character &from, const Character &to,
                      const CharacterMatch &match);

/**
 * Scales every stroke's camera and the shot camera (eye and target) by `to.height /
 * from.height` about the origin, for another rig of another size: each stroke keeps its pixels
 * and now sees the world as if it were that much larger, so the new rig is solved onto the
 * strokes at the size the old one had on screen, and the shot frames it as it framed the old
 * one (a rig in centimetres is neither solved nor seen from inside). The same height changes
 * nothing; up vectors, fields of view and viewports stay.
 */
void scaleViews(Project &project, const Character &from, const Character &to);

/** What a character change did. */
struct CharacterChange {
    /// Set when the new character was the old one again (matchSameCharacter): the project was
    /// carried over in these units, not solved. A view of the old character sees the new one
    /// as it was through the mapped camera (eye and target scaled).
    std::optional<WorldMapping> sameSkeleton;
};

/**
 * Puts the character `to` (spec `spec`) under a project posed for `from` (nullptr: unknown, so
 * another rig). The same skeleton again (another file of it, in other units, standing at rest on
 * another lowest point): the project is carried over (carryOverProject), and `to` is placed where
 * `from` stood, with its height (Project::characterPlacement, kept in the file so that the rig
 * loads so again), so that every later solve, floor and contacts included, is the old rig's.
 * Another rig: the same strokes pose it; the old rig's base poses, poses, results, pins,
 * humanoid override and placement are forgotten and every keyframe is re-solved in order,
 * keyframes without strokes keeping their stored pose (joints matched by name), the views first
 * scaled to the new rig's height (scaleViews) when `from` is known. Changes nothing (`to`
 * included) on error.
 */
Expected<CharacterChange> changeCharacter(Project &project, const Character *from, Character &to,
                                          const std::string &spec, const SolveOptions &options = {});

} // namespace linea
