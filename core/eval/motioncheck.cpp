// Motion figures (issue 27, item 5): every integer frame of what playback samples, measured
// against the floor, the foot lock's planted positions and the keys' plain blend.
#include "eval/motioncheck.h"

#include "anim/contacts.h"
#include "anim/jointlimits.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace linea {

namespace {

/** The angle in degrees of the rotation from a to b (shorter arc, so q and -q are alike). */
double turnDeg(const Quat &a, const Quat &b)
{
    const Quat d = a.conjugate() * b;
    return 2 * std::atan2(d.vec().norm(), std::abs(d.w())) * 180 / std::numbers::pi;
}

void keepWorst(MotionWorst &worst, double value, int frame, int joint)
{
    if (value > worst.value)
        worst = {value, frame, joint};
}

/** Per frame buffers, allocated once. */
struct Buffers {
    Pose pose, previous, blend, previousBlend;
    std::vector<RigidTransform> world;
    std::vector<Vec3> spanStart; ///< per span, its anchor at the span's first frame
    std::vector<bool> spanStarted;

    Buffers(size_t joints, size_t spans) : world(joints), spanStart(spans), spanStarted(spans, false)
    {
        for (Pose *p : {&pose, &previous, &blend, &previousBlend})
            p->rotations.resize(joints);
    }
};

/** `rounding`: depths below it are forward kinematics' rounding of a joint standing exactly there. */
void floorFigure(const std::vector<RigidTransform> &world, const std::vector<double> &standing,
                 double rounding, MotionFrame &out)
{
    for (size_t j = 0; j < world.size(); ++j) {
        const double under = standing[j] - world[j].translation.y();
        if (under > rounding && under > out.floorDepth) {
            out.floorDepth = under;
            out.floorJoint = static_cast<int>(j);
        }
    }
}

void slideFigure(const std::vector<PlantedSpan> &spans, Buffers &b, int frame, MotionFrame &out)
{
    for (size_t i = 0; i < spans.size(); ++i) {
        const PlantedSpan &span = spans[i];
        if (frame < span.firstFrame || frame > span.lastFrame)
            continue;
        const Vec3 &at = b.world[static_cast<size_t>(span.anchor)].translation;
        if (!b.spanStarted[i]) {
            b.spanStarted[i] = true;
            b.spanStart[i] = at;
        }
        const double slide = (at - b.spanStart[i]).norm();
        if (slide > out.plantedSlide) {
            out.plantedSlide = slide;
            out.slideJoint = span.anchor;
        }
    }
}

void flipFigure(const Buffers &b, MotionFrame &out)
{
    for (size_t j = 0; j < b.pose.rotations.size(); ++j) {
        const double beyond = turnDeg(b.previous.rotations[j], b.pose.rotations[j]) -
                              turnDeg(b.previousBlend.rotations[j], b.blend.rotations[j]);
        if (beyond > out.flipDeg) {
            out.flipDeg = beyond;
            out.flipJoint = static_cast<int>(j);
        }
    }
}

void limitFigure(const JointLimits &limits, const Pose &pose, MotionFrame &out)
{
    const LimitExcess excess = worstLimitExcess(limits, pose);
    out.limitExcessDeg = excess.radians * 180 / std::numbers::pi;
    out.limitJoint = excess.radians > 0 ? excess.joint : -1;
}

} // namespace

std::vector<PlantedSpan> plantedSpans(const BakedSequence &sequence)
{
    std::vector<PlantedSpan> spans;
    std::vector<int> lastSegment; // per span, the segment it reaches so far
    for (const LimbLock &lock : sequence.limbLocks()) {
        if (lock.segment < 0 || lock.segment + 1 >= sequence.keyCount() || lock.anchor < 0)
            continue;
        const double to = sequence.keyFrame(lock.segment + 1);
        bool merged = false;
        for (size_t i = 0; i < spans.size() && !merged; ++i)
            if (spans[i].anchor == lock.anchor && lastSegment[i] + 1 == lock.segment) {
                spans[i].lastFrame = to;
                lastSegment[i] = lock.segment;
                merged = true;
            }
        if (!merged) {
            spans.push_back({lock.anchor, sequence.keyFrame(lock.segment), to});
            lastSegment.push_back(lock.segment);
        }
    }
    return spans;
}

bool MotionCheckJob::validate() const
{
    if (!character || !sequence || !blend || !output)
        return false;
    const int n = character->skeleton.size();
    if (sequence->jointCount() != n || blend->jointCount() != n || sequence->keyCount() != blend->keyCount())
        return false;
    for (int k = 0; k < sequence->keyCount(); ++k)
        if (sequence->keyFrame(k) != blend->keyFrame(k))
            return false;
    return true;
}

bool MotionCheckJob::run() const
{
    if (!validate())
        return false;
    const Skeleton &s = character->skeleton;
    const size_t n = static_cast<size_t>(s.size());
    const std::vector<double> standing = footStandingHeights(*character);
    const std::vector<PlantedSpan> spans = plantedSpans(*sequence);
    const JointLimits limits = humanoidJointLimits(*character);
    Buffers b(n, spans.size());

    MotionFigures figures;
    figures.height = character->height;
    const int first = static_cast<int>(std::ceil(sequence->firstFrame()));
    const int last = static_cast<int>(std::floor(sequence->lastFrame()));
    for (MotionWorst *w : {&figures.floorDepth, &figures.plantedSlide, &figures.flip, &figures.limitExcess})
        w->frame = first;
    figures.frames.reserve(static_cast<size_t>(std::max(0, last - first + 1)));
    for (int f = first; f <= last; ++f) {
        SamplingJob{sequence, double(f), &b.pose}.run();
        SamplingJob{blend, double(f), &b.blend}.run();
        computeWorldTransforms(s, b.pose, b.world);
        MotionFrame frame;
        frame.frame = f;
        floorFigure(b.world, standing, 1e-9 * character->height, frame);
        slideFigure(spans, b, f, frame);
        if (f > first)
            flipFigure(b, frame);
        limitFigure(limits, b.pose, frame);
        keepWorst(figures.floorDepth, frame.floorDepth, f, frame.floorJoint);
        keepWorst(figures.plantedSlide, frame.plantedSlide, f, frame.slideJoint);
        keepWorst(figures.flip, frame.flipDeg, f, frame.flipJoint);
        keepWorst(figures.limitExcess, frame.limitExcessDeg, f, frame.limitJoint);
        figures.frames.push_back(frame);
        std::swap(b.pose, b.previous);
        std::swap(b.blend, b.previousBlend);
    }
    *output = std::move(figures);
    return true;
}

Expected<MotionFigures> checkMotion(const Character &character, const Project &project,
                                    std::optional<bool> floor)
{
    Project played = project;
    if (floor)
        played.floor = *floor;
    auto sequence = bakeProject(character, played);
    if (!sequence)
        return sequence.error();
    auto blend = bakeProject(character.skeleton, played);
    if (!blend)
        return blend.error();
    MotionFigures figures;
    if (!MotionCheckJob{&character, &*sequence, &*blend, &figures}.run())
        return Error{"the project's keys do not match its character's skeleton"};
    return figures;
}

MotionBars motionBars(const Character &character, const MotionFigures &figures)
{
    MotionBars bars;
    bars.floorTolerance = 1e-4 * character.height;
    bars.slideUnitless = !(character.metresPerUnit > 0);
    bars.slideTolerance =
        bars.slideUnitless ? 0.005 / 1.75 * character.height : 0.005 / character.metresPerUnit;
    bars.floorPass = figures.floorDepth.value <= bars.floorTolerance;
    bars.slidePass = figures.plantedSlide.value <= bars.slideTolerance;
    bars.flipPass = figures.flip.value <= bars.flipSlackDeg;
    bars.limitToleranceDeg = kLimitSlack * 180 / std::numbers::pi;
    bars.limitPass = figures.limitExcess.value <= bars.limitToleranceDeg;
    return bars;
}

} // namespace linea
