#pragma once
// eval/: reaching real poses: mocap frames traced with six strokes as an artist would (issue 12).

#include "eval/tracing.h"
#include "io/bvhreader.h"
#include "solve/bodylinechoice.h"

#include <string>
#include <vector>

namespace linea {

/** One stroke of the protocol: which line, from where, primary or secondary. */
struct ReachStep {
    std::string line;
    ViewKind view = ViewKind::Front;
    StrokeKind kind = StrokeKind::LineOfAction;
};

/**
 * The six strokes: head to the lower foot as line of action from the front, the same from the
 * side, then secondary lines for the other leg (foot to foot) front and side, and for the arms
 * (hand to hand) front and side.
 */
std::vector<ReachStep> reachProtocol(const Character &character, const Pose &target);

struct ReachOptions {
    Viewport viewport{1280, 720};
    double distanceHeights = 2.4;
    TraceStyle trace;
    int rounds = 1; ///< the six strokes drawn this many times
    unsigned seed = 7; ///< the tracing noise's
};

/** Root-relative 3D joint error after each stroke, mean over all joints, fraction of the height. */
struct ReachResult {
    std::vector<double> errorAfter;
    /// Each stroke's adherence once solved (eval/accuracy.h, strokeAdherence: the solved line's
    /// mean distance to the stroke over the stroke's length): issue 12's "on real mocap frames".
    std::vector<double> adherenceAfter;
    double startError = 0;
    /// The final error over the joints strokes pose: every joint but those riding rigidly with
    /// a line's end (lineRiders: fingers beyond a hand's own tip, a face), which no stroke bends
    /// by design (issue 26), whatever the mocap frame did with them.
    double posableFinalError = 0;
    double finalError() const { return errorAfter.empty() ? startError : errorAfter.back(); }
};

/** Root-relative mean joint distance between two poses, over the height (`joints`: only those, when given). */
double rootRelativeError(const Character &character, const Pose &a, const Pose &b,
                         const std::vector<unsigned char> *joints = nullptr);

/** Traces the protocol through `target` and solves it from rest with `solver`. */
ReachResult reachTarget(StrokeSolver &solver, const Character &character, const Pose &target,
                        const ReachOptions &options = {});

/**
 * `count` frames of a clip spread evenly over it, on the character's skeleton (by joint name),
 * each moved over the rest root (horizontally) and with its hips turned to face as at rest.
 */
std::vector<Pose> mocapTargets(const Character &character, const BvhClip &clip, int count);

/**
 * The same with `count` frames drawn at random from the whole clip (issue 26: reach on any
 * frames, not only the bench's evenly spaced ones), distinct and in clip order; deterministic for
 * a seed.
 */
std::vector<Pose> mocapTargets(const Character &character, const BvhClip &clip, int count, unsigned seed);

} // namespace linea
