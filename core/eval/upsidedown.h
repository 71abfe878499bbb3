#pragma once
// eval/: "no single stroke turns the character upside down unless the stroke's own shape asks for
// it" (issue 12, section 4), measured on any solve, and random strokes to measure it on.

#include "character/character.h"
#include "solve/bodylinechoice.h"
#include "stroke/stroke.h"

#include <random>
#include <vector>

namespace linea {

/// A solve whose pelvis-to-head direction turned more than this from the start's turned the
/// character over.
constexpr double kTurnedOverDeg = 120.0;

/** Angle (degrees) between the pelvis-to-head direction (root to head joint) of two poses. */
double torsoTurnDeg(const Character &character, const Pose &a, const Pose &b);

/**
 * Whether the stroke's own shape asks for the character to be turned over on the body line its
 * solve took, whichever end of the stroke the solve gave the head: the stroke's outward direction
 * at both ends (over its last 15 % of length) points away (more than 90 degrees) from the start
 * pose's on-screen pelvis-to-head direction, a hook the head hangs from either way. On a line
 * without the head but with a foot, both ends pointing towards it ask (the legs up either way);
 * a hand-to-hand line never asks. Not the end the solve chose: of a stroke drawn straight up,
 * the end a head-down solve gives the head points down by construction.
 */
bool strokeAsksToTurnOver(const Character &character, const Stroke &stroke, const Pose &start,
                          const StrokeResult &result);

/** A solve that turned the character over (kTurnedOverDeg) when the stroke did not ask for it. */
bool turnedOverUnasked(const Character &character, const Stroke &stroke, const Pose &start, const Pose &solved,
                       const StrokeResult &result);

/** How random strokes are drawn around the character (randomStrokes). */
enum class RandomStrokePlace {
    Over,      ///< both ends anywhere over the character's box
    HeadFoot,  ///< from near the head to near a foot, or the other way up
    Beside,    ///< in the empty space beside it (within the stray distance)
    Anywhere,  ///< any start and direction around it, any length
};
constexpr int kRandomStrokePlaces = 4;

/**
 * `count` random smooth strokes (C and S cubic curves, 0.7 px noise) around the rest pose, in
 * random views; the places take turns, each drawn either way. Every fourth is a secondary stroke.
 * Body line "auto". Deterministic for a seed.
 */
std::vector<Stroke> randomStrokes(const Character &character, int count, unsigned seed,
                                  const Viewport &viewport = {1280, 720});

/** Counts of solves over strokes, for the bench and the tests. */
struct TurnOverCount {
    int solved = 0, refused = 0;
    int turnedOver = 0; ///< past kTurnedOverDeg, asked for or not
    int unasked = 0;    ///< of those, the ones the stroke did not ask for: the failures
};

/**
 * Solves every stroke from the rest pose (secondary ones with a head-to-foot line locked) with
 * Auto, or when `pickedLines` on a body line picked at random for each, and counts.
 */
TurnOverCount countTurnOvers(StrokeSolver &solver, const Character &character, const std::vector<Stroke> &strokes,
                             bool pickedLines, unsigned seed);

} // namespace linea
