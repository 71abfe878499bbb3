#pragma once
// The pose converging after a stroke: the solver's per-iteration poses, played back over ~0.3 s.

#include "skeleton/skeleton.h"
#include "solve/posesolver.h"

#include <vector>

namespace linea {

/**
 * Records the skinning transforms of every solver iteration (through recorder(), the solver's
 * IterationCallback) and plays them back by time. The first frame is the starting pose and the
 * last the final one, so the playback ends exactly where the document's pose is.
 */
class SolveAnimation
{
public:
    static constexpr double kDurationMs = 300;

    /** Starts a recording from the pose the stroke was drawn on. */
    void begin(const Skeleton &skeleton, const Pose &start);
    /** The callback to give the solver; it appends one frame per iteration. */
    IterationCallback recorder();
    /** Ends the recording with the final pose. */
    void finish(const Pose &final);
    void clear() { mFrames.clear(); }

    int frameCount() const { return static_cast<int>(mFrames.size()); }
    /** True while elapsedMs is inside the playback. */
    bool playing(double elapsedMs) const { return mFrames.size() > 1 && elapsedMs < kDurationMs; }
    /** The skinning transforms to show elapsedMs after release (the last frame afterwards). */
    const std::vector<RigidTransform> &skinningAt(double elapsedMs) const;

private:
    void push(std::span<const RigidTransform> world);

    const Skeleton *mSkeleton = nullptr;
    std::vector<RigidTransform> mRestWorld, mWorld;
    std::vector<std::vector<RigidTransform>> mFrames;
};

} // namespace linea
