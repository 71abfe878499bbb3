#pragma once
// eval/: the accuracy figures of a solved stroke against the pose that made it (issue 12).

#include "eval/bendcases.h"
#include "solve/bodylinechoice.h"

#include <string>
#include <vector>

namespace linea {

/** Figures of one solved case (fractions of lengths, angles in degrees). */
struct CaseFigures {
    /// Mean over the generating line's joints (tips included) of |solved - generating| on screen,
    /// over the generating line's projected length. Secondary cases: over its free joints.
    double jointError = 0;
    double restJointError = 0; ///< the same for the start pose: what doing nothing gives
    /// Secondary cases: the same mean over the joints that moved, over the whole generating
    /// line's projected length (issue 12's definition; jointError divides by the moved part's).
    double lineJointError = 0;
    /// Issue 26's acc_detail_err: the mean distance on screen of every joint beyond the line's ends
    /// (lineRiders: face, fingers, toes) from where it would be riding rigidly with its end
    /// joint as solved, over the generating line's projected length. 0 when the line has none.
    double detailError = 0;
    bool hasDetail = false;
    double restLineJointError = 0; ///< the same for the start pose
    /// Bone-length-weighted mean angle between each projected bone of the line and the stroke's
    /// tangent at the stroke point nearest the bone's middle, minus the same for the target.
    double tangentExcess = 0;
    /// Mean distance from the solved projected line (resampled evenly) to the stroke, over the
    /// stroke's length.
    double adherence = 0;
    bool lineRight = false;    ///< the solve used the generating line
    /// Secondary cases: the largest move of a joint outside the chain the stroke may move
    /// (eval/secondary.h, movedChain), as a fraction of the solved line's length.
    double outsideMove = 0;
    bool shoulderIntoHead = false; ///< secondary cases: a clavicle shrugged a shoulder into the head
    /// The pelvis-to-head direction turned over when the stroke's shape did not ask for it
    /// (eval/upsidedown.h).
    bool turnedOverUnasked = false;
    double ms = 0;             ///< solve time
};

/** Figures of a solved pose; `solvedLine` is the body line the solver chose. */
CaseFigures measureCase(const Character &character, const BendCase &c, const Pose &solved,
                        const std::string &solvedLine);

/** Mean distance of the projected line of `pose` (resampled, tips included) to the stroke, over its length. */
double strokeAdherence(const Character &character, const BodyLine &line, const Pose &pose, const Stroke &stroke);

/** Aggregates over many cases (medians and 90th percentiles). */
struct AccuracySummary {
    int cases = 0, unscaled = 0, scaled = 0, distinguishable = 0;
    double errMedian = 0, errP90 = 0;             ///< unscaled cases
    double errScaledMedian = 0, errScaledP90 = 0; ///< scaled cases, same measure
    double errLineMedian = 0, errLineP90 = 0;     ///< unscaled, lineJointError
    double tangentExcess = 0;                     ///< median, unscaled cases
    double detailError = 0;                       ///< mean of CaseFigures::detailError over cases that have riders
    double adherenceMedian = 0, adherenceP90 = 0; ///< every case
    double autoRight = 0;                         ///< fraction of distinguishable cases
    int worseThanRest = 0;      ///< cases where the start was > 1 % off and the solve is not closer
    /// The same with the start's "> 1 % off" over the whole line's length (issue 12's definition);
    /// differs from worseThanRest on secondary cases only, whose moved part can be seen end-on.
    int worseThanRestLine = 0;
    double outsideMoveMax = 0;  ///< largest move of a joint outside the moved chain (fraction of the line)
    int shoulderIntoHead = 0;   ///< cases where a shoulder was shrugged into the head
    int turnedOverUnasked = 0;  ///< cases turned upside down though the stroke did not ask
    double msMedian = 0;
};

AccuracySummary summarise(const std::vector<BendCase> &cases, const std::vector<CaseFigures> &figures);

/** Median and percentile of a copy (0 for an empty set). */
double percentile(std::vector<double> values, double p);

/**
 * Solves every case with `solver` (Auto: the stroke's body line stays "auto"; fixed: the
 * generating line is asked for) and measures it. Secondary cases pass their primary line.
 */
std::vector<CaseFigures> solveCases(StrokeSolver &solver, const Character &character,
                                    const std::vector<BendCase> &cases, bool autoLine);

} // namespace linea
