#pragma once
// eval/: what playback does wrong, frame by frame (issue 27, item 5 "Motion figures"): joints under
// the floor, planted feet that slide, joints that turn more in one frame than the keys' blend, and
// joints beyond their anatomical limits.

#include "anim/sampler.h"
#include "character/character.h"
#include "project/project.h"

#include <optional>
#include <vector>

namespace linea {

/** One integer frame's figures, each the worst joint's (joint -1 when the figure is 0). */
struct MotionFrame {
    int frame = 0;
    /// The deepest any joint is under the lowest it may go (footStandingHeights for foot
    /// joints, the floor y = 0 for every other), in the character's units; 0 when none is under.
    double floorDepth = 0;
    int floorJoint = -1;
    /// The farthest a planted joint (a foot-lock span's anchor) is from where it was at the
    /// span's first frame, in the character's units; 0 when no span is active.
    double plantedSlide = 0;
    int slideJoint = -1;
    /// The largest turn of a joint's local rotation from the previous frame beyond the turn the
    /// keys' plain blend gives it over the same frame, in degrees, clipped at 0 (0 at the first frame).
    double flipDeg = 0;
    int flipJoint = -1;
    /// How far the worst limited joint (knee, elbow, ankle: humanoidJointLimits) is beyond its
    /// range, in degrees (rangeExcess); 0 within every range and for a rig without limits.
    double limitExcessDeg = 0;
    int limitJoint = -1;
};

/** The worst frame of one figure. */
struct MotionWorst {
    double value = 0;
    int frame = 0;
    int joint = -1;
};

/** Every frame's figures and the worst of each over the sequence. */
struct MotionFigures {
    std::vector<MotionFrame> frames; ///< every integer frame from the first key to the last
    MotionWorst floorDepth, plantedSlide, flip, limitExcess;
    double height = 0; ///< the character's, for percentages
};

/**
 * A limb planted over consecutive segments: the foot-lock spans of a BakedSequence (its
 * limbLocks()), neighbouring segments that lock the same limb at the same anchor joint merged,
 * since the foot stays down across their shared key.
 */
struct PlantedSpan {
    int anchor = -1;
    double firstFrame = 0, lastFrame = 0; ///< the first segment's first key, the last one's last key
};

/** The spans of sequence's limb locks, in order of their first segment. */
std::vector<PlantedSpan> plantedSpans(const BakedSequence &sequence);

/**
 * Measures a sequence (ozz-style job: validate(), then run()). `sequence` is what playback
 * samples (bakeProject(character, project): locks and, with the floor on, foot guards); `blend`
 * is the same track baked without either (bakeProject(skeleton, project)), the keys' own blend.
 * Allocates once, up front.
 */
struct MotionCheckJob {
    const Character *character = nullptr;
    const BakedSequence *sequence = nullptr;
    const BakedSequence *blend = nullptr;
    MotionFigures *output = nullptr;

    /** All set, both sequences with the character's joint count and the same keys. */
    bool validate() const;
    /** Fills output; false (output untouched) when validate() fails. */
    bool run() const;
};

/**
 * Bakes a project as playback does and measures it. `floor` overrides the project's floor
 * setting (which decides whether foot guards apply). Fails when the keys do not bake.
 */
Expected<MotionFigures> checkMotion(const Character &character, const Project &project,
                                    std::optional<bool> floor = std::nullopt);

/** The motion bars of issue 27, in the character's units, and whether figures meet them. */
struct MotionBars {
    double floorTolerance = 0; ///< 1e-4 × height: the foot guard's own slack
    /// 0.5 cm; for a rig whose file gives no unit (metresPerUnit 0), 0.5 cm of a 1.75 m
    /// character: 0.29 % of its height.
    double slideTolerance = 0;
    bool slideUnitless = false; ///< true when slideTolerance is that share of the height
    /// Degrees a joint may turn in one frame beyond the keys' blend. The foot lock and the floor
    /// guard turn hips, knees and ankles away from the blend on purpose; eased over a segment, a
    /// 10-20 degree correction of a knee adds 1 degree or so per frame. The flips issue 27 lists
    /// (a foot swinging toes-back, a knee snapping through straight) are 30-90 degrees in one
    /// frame. 2 degrees lets the first through and a fraction of the faintest flip fails. (A
    /// correction that starts at full speed, as the floor guard's knee does one frame after the
    /// jump's landing key, 6.6 degrees, is a kink an animator sees, and fails too.)
    double flipSlackDeg = 2;
    /// Degrees beyond a joint's range: none, but for rounding (kLimitSlack, a millionth of a radian).
    double limitToleranceDeg = 0;
    bool floorPass = true, slidePass = true, flipPass = true, limitPass = true;

    bool pass() const { return floorPass && slidePass && flipPass && limitPass; }
};

/** The bars for character, checked against figures. */
MotionBars motionBars(const Character &character, const MotionFigures &figures);

} // namespace linea
