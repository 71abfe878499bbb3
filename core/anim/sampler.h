#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "anim/footlock.h"
#include "anim/interpolation.h"
#include "project/project.h"
#include "skeleton/skeleton.h"

#include <vector>

namespace linea {

/** One key of an AnimationTrack: a whole-skeleton pose at a (real) frame. */
struct SequenceKey {
    double frame = 0;
    Interpolation interpolation = Interpolation::Smooth; ///< governs the segment towards the next key
    Pose pose;
};

/**
 * The editable, unbaked form of a sequence (ozz's RawAnimation): keys sorted by frame. Built
 * from a project's keyframes (trackFromProject) or from motion data.
 */
struct AnimationTrack {
    std::vector<SequenceKey> keys;

    /** Keys strictly increasing in frame, finite, one rotation per joint of skeleton. */
    Status validate(const Skeleton &skeleton) const;
};

/**
 * The baked form of an AnimationTrack, sampled by SamplingJob. Every segment between two keys is
 * stored as a cubic offset from its first key: the root as a displacement, each joint as a
 * rotation vector applied on the right of the key's rotation, q(u) = q_k · Exp(c(u)).
 *
 * - `Step` segments hold the first key; `Linear` ones lerp the root and slerp rotations.
 * - `Smooth` segments are cubic Hermite with Catmull-Rom velocities at keys (body angular
 *   velocity for rotations, through SO(3)'s right Jacobian), so root position and angular
 *   velocity are C1 across keys. At a key next to a linear segment the smooth side takes the
 *   linear speed; next to a step, at the first and at the last key the speed is zero.
 * - `EaseIn`, `EaseOut`, `EaseInOut` are smooth segments at rest at their start, end or both,
 *   and so is the neighbouring curve at that key (keyTangent, segmentFor in interpolation.h).
 * - Quaternions of neighbouring keys are put in one hemisphere, so q and -q do not spin and no
 *   segment turns the long way round.
 * - Before the first key and after the last, the sequence holds; with no key it is the rest pose.
 */
class BakedSequence
{
public:
    BakedSequence() = default;
    /** Bakes track for skeleton; fails when the track does not validate against it. */
    static Expected<BakedSequence> bake(const Skeleton &skeleton, const AnimationTrack &track);

    int jointCount() const { return mJointCount; }
    int keyCount() const { return static_cast<int>(mFrames.size()); }
    /** Frame of key k, 0 <= k < keyCount(): segment k runs from keyFrame(k) to keyFrame(k + 1). */
    double keyFrame(int k) const { return mFrames[static_cast<size_t>(k)]; }
    /** Frame of the first and last key (0 with no key). */
    double firstFrame() const { return mFrames.empty() ? 0.0 : mFrames.front(); }
    double lastFrame() const { return mFrames.empty() ? 0.0 : mFrames.back(); }

    /**
     * Limbs held planted between keys (anim/footlock.h): SamplingJob applies them at every frame
     * inside their segment. `skeleton` is the one the sequence was baked for.
     */
    void setLimbLocks(const Skeleton &skeleton, std::vector<LimbLock> locks);
    const std::vector<LimbLock> &limbLocks() const { return mLocks; }
    /**
     * Feet kept on or above the floor between keys (applyFootGuard), after the locks; set when the
     * project's floor is on. `skeleton` is the one the sequence was baked for.
     */
    void setFootGuards(const Skeleton &skeleton, std::vector<FootGuard> guards);
    const std::vector<FootGuard> &footGuards() const { return mGuards; }
    /**
     * A humanoid's joint limits (issue 27): every frame is brought within them after the locks
     * and before the foot guards, so no sampled frame bends a knee backwards or turns a foot
     * toes-behind-heel, whatever its keys do. `skeleton` is the one the sequence was baked for.
     */
    void setJointLimits(const Skeleton &skeleton, JointLimits limits);
    const JointLimits &jointLimits() const { return mLimits; }

private:
    friend struct SamplingJob;

    int mJointCount = 0;
    Pose mRest;
    std::vector<double> mFrames;
    std::vector<Vec3> mRoots;                    ///< per key
    std::vector<Quat> mRotations;                ///< key-major: key * joints + joint
    std::vector<CubicSegment> mRootSegments;     ///< per segment (keys - 1)
    std::vector<CubicSegment> mRotationSegments; ///< segment-major: segment * joints + joint
    std::vector<LimbLock> mLocks;                ///< sorted by segment
    std::vector<FootGuard> mGuards;
    JointLimits mLimits;
    Skeleton mLockSkeleton;                      ///< for the locks' IK, the limits and the guards; empty without them
};

/**
 * Samples a BakedSequence at a real frame into a caller-owned pose (ozz's SamplingJob). run()
 * does not allocate: output->rotations must already hold one entry per joint.
 */
struct SamplingJob {
    const BakedSequence *sequence = nullptr;
    double frame = 0; ///< time in frames of the sequence (seconds · fps)
    Pose *output = nullptr;

    /** True when sequence and output are set, frame is finite and output has the right size. */
    bool validate() const;
    /** Writes the pose at frame; returns false (and writes nothing) when validate() fails. */
    bool run() const;
};

/**
 * The keys of a project's keyframes, posed through toPose (anim/posedata.h). A keyframe whose
 * pose is missing (not solved yet) is keyed at the rest pose; missingPoses, if given, counts them.
 */
AnimationTrack trackFromProject(const Skeleton &skeleton, const Project &project,
                                int *missingPoses = nullptr);
/** trackFromProject, then BakedSequence::bake. */
Expected<BakedSequence> bakeProject(const Skeleton &skeleton, const Project &project,
                                    int *missingPoses = nullptr);
/**
 * The same for a character, with the foot lock: limbs that neighbouring keyframes plant at the
 * same place (Keyframe::contacts) stay there at every frame between (findLimbLocks); with a
 * humanoid's joint limits, and its foot guards when the project's floor is on. What the canvas,
 * playback and every export sample.
 */
Expected<BakedSequence> bakeProject(const Character &character, const Project &project,
                                    int *missingPoses = nullptr);

/** Convenience for tests and tools: allocates the pose and samples once. */
Pose samplePose(const BakedSequence &sequence, double frame);

} // namespace linea
