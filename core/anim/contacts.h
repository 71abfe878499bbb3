#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "character/character.h"
#include "stroke/stroke.h"

#include <vector>

namespace linea {

/**
 * A humanoid limb as contacts and the foot lock see it: the extremity joint (ankle, wrist), the
 * two joints above it that two-bone IK turns (knee and hip, elbow and shoulder), and the joints
 * that touch the floor (the extremity and everything below it: toes, fingers, end sites).
 */
struct Limb {
    Extremity extremity = Extremity::LeftFoot;
    int upper = -1;          ///< hip or shoulder: parent of `middle`
    int middle = -1;         ///< knee or elbow: parent of `end`
    int end = -1;            ///< ankle or wrist: the humanoid's extremity joint
    std::vector<int> joints; ///< `end` and its descendants, in skeleton order
};

/**
 * The feet and hands of a humanoid (left foot, right foot, left hand, right hand) that have two
 * bones of non-zero length above their extremity joint. Empty for a non-humanoid rig.
 */
std::vector<Limb> humanoidLimbs(const Character &character);

/**
 * The feet (ankle, toes) and hands (wrist, fingers) that touch the floor in `pose`, each joint with
 * its world position, limb by limb in the order of humanoidLimbs and joint order within a limb.
 *
 * A joint touches the floor when it is within `tolerance` × the character's height of the height
 * it has when standing on the floor: a foot joint's own rest height (the rest pose stands on the
 * floor, so an ankle 8 cm up at rest is planted at 8 cm: a flat foot plants ankle and toes, a
 * raised heel only the toes), capped at a tenth of the height; a hand joint's, the rest pose's
 * lowest joint (the sole's thickness: 2 cm for the mannequin, 0 for a BVH rig).
 *
 * The stroke-history replay fills Keyframe::contacts with it after each solve; the solver calls
 * it when a stroke starts (issue 13, "Contacts").
 */
std::vector<JointPin> plantedContacts(const Character &character, const Pose &pose, double tolerance);

/**
 * Per joint, the height a foot joint has when the character stands on the floor: its rest height
 * (the rest pose stands on it), capped at a tenth of the character's height; 0 for every other
 * joint. It is where a foot joint touches the floor (plantedContacts) and the lowest the solve
 * lets it go: the heel and sole are under the ankle, so an ankle on y = 0 is a heel through the floor.
 */
std::vector<double> footStandingHeights(const Character &character);

/** The tolerance Linea plants with: 1 % of the height (issue 13's bars are 1 % too). */
constexpr double kContactTolerance = 0.01;

} // namespace linea
