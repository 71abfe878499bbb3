#pragma once
// eval/: strokes traced through generated poses: C and S bends of a body line (issue 12's protocol).

#include "eval/tracing.h"
#include "stroke/stroke.h"

#include <string>
#include <vector>

namespace linea {

/** How bend cases are generated (defaults: docs/solver.md, "Measuring"). */
struct BendCaseOptions {
    double minBendDeg = 30, maxBendDeg = 120; ///< total turning along the line
    double tiltDeg = 15;                      ///< +- at the line's common ancestor
    double maxElevationDeg = 20;
    double rootShift = 0.02;                  ///< +- fraction of the height, in the viewing plane
    double reversedFraction = 0.3;
    double scaledFraction = 0.25;             ///< of the cases, half x0.88 and half x1.12
    double scaleDown = 0.88, scaleUp = 1.12;
    double distanceHeights = 2.4;             ///< camera distance, in character heights
    /// Views where less of the line's length than this lies across the view (the line seen
    /// end-on, as the arms of a T-pose from the side) are drawn again: nobody poses a line there.
    double minInPlaneShare = 0.5;
    /// Targets whose bend goes under the floor (y = 0; a foot's joints at their rest heights,
    /// footStandingHeights) are lifted onto it: issue 13's floor forbids them, and the accuracy
    /// figures are for poses a solve may reach.
    bool aboveFloor = true;
    TraceStyle trace;                         ///< smoothing, spacing, noise (scale, reversal set per case)
    Viewport viewport{1280, 720};
};

/** One stroke traced through a known pose, and what solving it should give. */
struct BendCase {
    int line = 0;                 ///< index of the generating line in character.bodyLines (limbLines)
    bool limb = false;            ///< a limb line (issue 15): `line` indexes character.limbLines
    ViewKind view = ViewKind::Front;
    bool sShape = false;
    double bendDeg = 0;
    double scale = 1;
    bool reversed = false;
    Pose start;                   ///< where the solve starts
    Pose target;                  ///< the generating pose
    Stroke stroke;                ///< bodyLine "auto"; kind Secondary for secondary cases
    std::string primaryLine;      ///< secondary cases: the keyframe's line of action (locked)
    /// No other body line of the target lies along the stroke (symmetric mean distance > 2 % of
    /// its length): the view tells the lines apart, so Auto can be asked to find this one.
    bool distinguishable = true;
};

/**
 * `count` line-of-action cases on `character`: lines in turn, random views, bends, tilts, noise,
 * reversal and scale, from the rest pose. Deterministic for a seed.
 */
std::vector<BendCase> makeBendCases(const Character &character, int count, unsigned seed,
                                    const BendCaseOptions &options = {});

/**
 * `count` secondary-stroke cases: from a start pose bent along a head-to-foot line (the primary,
 * locked), a bend of another line's free joints (arms, the other leg), drawn as a secondary
 * stroke. Humanoids only (empty otherwise).
 */
std::vector<BendCase> makeSecondaryCases(const Character &character, int count, unsigned seed,
                                         const BendCaseOptions &options = {});

/**
 * `count` limb-line cases (issue 15): a C or S bend of one limb line's joints from rest, the rest
 * of the body still, drawn from the limb's first joint out (or, reversed, from its tip: Auto is
 * then not asked to find it, `distinguishable` false).
 */
std::vector<BendCase> makeLimbCases(const Character &character, int count, unsigned seed,
                                    const BendCaseOptions &options = {});

/** The line a case was drawn along: a body line, or a limb line. */
const BodyLine &caseLine(const Character &character, const BendCase &c);

/**
 * Per joint: the angle (radians, about the view axis) that bends `line` by `turning` at each of
 * its interior nodes (turning[k] for path node k), converted from turning along the path to
 * joint rotations (a node above the common ancestor on the first side turns the part before it).
 */
std::vector<double> bendAngles(const Skeleton &skeleton, const std::vector<int> &path,
                               const std::vector<double> &turning, double lcaTilt);

/** Symmetric mean distance between two polylines (pixels), each resampled to `samples` points. */
double polylineDistance(const std::vector<Vec2> &a, const std::vector<Vec2> &b, int samples = 48);

} // namespace linea
