#include "anim/sampler.h"

#include "anim/posedata.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace linea {

Status AnimationTrack::validate(const Skeleton &skeleton) const
{
    const size_t joints = skeleton.names.size();
    for (size_t k = 0; k < keys.size(); ++k) {
        const SequenceKey &key = keys[k];
        const std::string where = "key " + std::to_string(k) + " (frame " + std::to_string(key.frame) + ")";
        if (!std::isfinite(key.frame))
            return makeError(where + " has a non-finite frame");
        if (k > 0 && !(key.frame > keys[k - 1].frame))
            return makeError(where +
                             " is not after the previous key; keys must be sorted with unique frames");
        if (key.pose.rotations.size() != joints)
            return makeError(where + " has " + std::to_string(key.pose.rotations.size()) +
                             " joint rotations but the skeleton has " + std::to_string(joints) + " joints");
        if (!key.pose.isFinite())
            return makeError(where + " has a non-finite pose");
        for (const Quat &q : key.pose.rotations)
            if (q.norm() < 1e-9)
                return makeError(where + " has a zero rotation quaternion");
    }
    return {};
}

namespace {

/** The tangent at key k (keyTangent) for segment displacements delta(s). */
template <typename Delta>
KeyTangent tangentAt(const std::vector<SequenceKey> &keys, size_t k, Delta delta)
{
    auto side = [&](size_t s) {
        return std::optional<KeySide>(KeySide{keys[s].interpolation, delta(s), keys[s + 1].frame - keys[s].frame});
    };
    return keyTangent(k > 0 ? side(k - 1) : std::nullopt, k + 1 < keys.size() ? side(k) : std::nullopt);
}

} // namespace

Expected<BakedSequence> BakedSequence::bake(const Skeleton &skeleton, const AnimationTrack &track)
{
    if (Status s = track.validate(skeleton); !s)
        return s.error();
    const int n = skeleton.size();
    const size_t keyCount = track.keys.size();
    BakedSequence baked;
    baked.mJointCount = n;
    baked.mRest = Pose::rest(skeleton);
    baked.mFrames.reserve(keyCount);
    baked.mRoots.reserve(keyCount);
    baked.mRotations.reserve(keyCount * n);
    for (size_t k = 0; k < keyCount; ++k) {
        baked.mFrames.push_back(track.keys[k].frame);
        baked.mRoots.push_back(track.keys[k].pose.root);
        for (int j = 0; j < n; ++j) {
            Quat q = track.keys[k].pose.rotations[j].normalized();
            if (k > 0)
                q = alignedTo(q, baked.mRotations[(k - 1) * n + j]);
            baked.mRotations.push_back(q);
        }
    }
    if (keyCount < 2)
        return baked;

    const auto &keys = track.keys;
    const size_t segments = keyCount - 1;
    // Root: displacements between keys, velocities, then one cubic per segment.
    auto rootDelta = [&](size_t s) { return Vec3(baked.mRoots[s + 1] - baked.mRoots[s]); };
    std::vector<KeyTangent> rootTangent(keyCount);
    for (size_t k = 0; k < keyCount; ++k)
        rootTangent[k] = tangentAt(keys, k, rootDelta);
    for (size_t s = 0; s < segments; ++s)
        baked.mRootSegments.push_back(segmentFor(keys[s].interpolation, rootDelta(s), rootTangent[s],
                                                 rootTangent[s + 1], keys[s + 1].frame - keys[s].frame));

    // Rotations, joint by joint: the rotation vector from key s to s + 1 is the same in both keys'
    // body frames, so Catmull-Rom velocities can add neighbouring ones.
    baked.mRotationSegments.resize(segments * n);
    std::vector<Vec3> deltas(segments);
    std::vector<KeyTangent> tangent(keyCount);
    for (int j = 0; j < n; ++j) {
        auto rot = [&](size_t k) -> const Quat & { return baked.mRotations[k * n + j]; };
        for (size_t s = 0; s < segments; ++s)
            deltas[s] = rotationLog(rot(s).conjugate() * rot(s + 1));
        auto delta = [&](size_t s) { return deltas[s]; };
        for (size_t k = 0; k < keyCount; ++k)
            tangent[k] = tangentAt(keys, k, delta);
        for (size_t s = 0; s < segments; ++s) {
            const KeyTangent end{inverseRightJacobian(deltas[s]) * tangent[s + 1].velocity, tangent[s + 1].free};
            baked.mRotationSegments[s * n + j] = segmentFor(keys[s].interpolation, deltas[s], tangent[s], end,
                                                            keys[s + 1].frame - keys[s].frame);
        }
    }
    return baked;
}

void BakedSequence::setLimbLocks(const Skeleton &skeleton, std::vector<LimbLock> locks)
{
    std::stable_sort(locks.begin(), locks.end(),
                     [](const LimbLock &a, const LimbLock &b) { return a.segment < b.segment; });
    mLocks = std::move(locks);
    mLockSkeleton = mLocks.empty() && mGuards.empty() && mLimits.empty() ? Skeleton{} : skeleton;
}

void BakedSequence::setFootGuards(const Skeleton &skeleton, std::vector<FootGuard> guards)
{
    mGuards = std::move(guards);
    mLockSkeleton = mLocks.empty() && mGuards.empty() && mLimits.empty() ? Skeleton{} : skeleton;
}

void BakedSequence::setJointLimits(const Skeleton &skeleton, JointLimits limits)
{
    mLimits = std::move(limits);
    mLockSkeleton = mLocks.empty() && mGuards.empty() && mLimits.empty() ? Skeleton{} : skeleton;
}

bool SamplingJob::validate() const
{
    return sequence && output && std::isfinite(frame) &&
           output->rotations.size() == static_cast<size_t>(sequence->mJointCount);
}

bool SamplingJob::run() const
{
    if (!validate())
        return false;
    const BakedSequence &seq = *sequence;
    const int n = seq.mJointCount;
    Pose &out = *output;
    const size_t keys = seq.mFrames.size();
    if (keys == 0) {
        out.root = seq.mRest.root;
        std::copy(seq.mRest.rotations.begin(), seq.mRest.rotations.end(), out.rotations.begin());
        return true;
    }
    auto copyKey = [&](size_t k) {
        out.root = seq.mRoots[k];
        std::copy_n(seq.mRotations.begin() + k * n, n, out.rotations.begin());
    };
    // Before the first key and after the last the sequence holds the key, within the limits.
    if (frame <= seq.mFrames.front() || frame >= seq.mFrames.back()) {
        copyKey(frame <= seq.mFrames.front() ? 0 : keys - 1);
        enforceJointLimits(seq.mLockSkeleton, seq.mLimits, out);
        return true;
    }
    // Segment s with frames[s] <= frame < frames[s + 1].
    const auto it = std::upper_bound(seq.mFrames.begin(), seq.mFrames.end(), frame);
    const size_t s = static_cast<size_t>(it - seq.mFrames.begin()) - 1;
    const double u = (frame - seq.mFrames[s]) / (seq.mFrames[s + 1] - seq.mFrames[s]);
    out.root = seq.mRoots[s] + seq.mRootSegments[s].evaluate(u);
    const Quat *key = seq.mRotations.data() + s * n;
    const CubicSegment *segment = seq.mRotationSegments.data() + s * n;
    for (int j = 0; j < n; ++j)
        out.rotations[j] = key[j] * rotationExp(segment[j].evaluate(u));
    const auto first = std::lower_bound(seq.mLocks.begin(), seq.mLocks.end(), static_cast<int>(s),
                                        [](const LimbLock &lock, int segment) { return lock.segment < segment; });
    for (auto lock = first; lock != seq.mLocks.end() && lock->segment == static_cast<int>(s); ++lock)
        applyLimbLock(seq.mLockSkeleton, *lock, u, out);
    enforceJointLimits(seq.mLockSkeleton, seq.mLimits, out);
    for (const FootGuard &guard : seq.mGuards)
        applyFootGuard(seq.mLockSkeleton, guard, out);

    return true;
}

AnimationTrack trackFromProject(const Skeleton &skeleton, const Project &project, int *missingPoses)
{
    AnimationTrack track;
    int missing = 0;
    for (const Keyframe &keyframe : project.keyframes) {
        SequenceKey key;
        key.frame = keyframe.frame;
        key.interpolation = keyframe.interpolation;
        if (keyframe.pose) {
            key.pose = toPose(skeleton, *keyframe.pose);
        } else {
            key.pose = Pose::rest(skeleton);
            ++missing;
        }
        track.keys.push_back(std::move(key));
    }
    if (missingPoses)
        *missingPoses = missing;
    return track;
}

Expected<BakedSequence> bakeProject(const Skeleton &skeleton, const Project &project, int *missingPoses)
{
    return BakedSequence::bake(skeleton, trackFromProject(skeleton, project, missingPoses));
}

Expected<BakedSequence> bakeProject(const Character &character, const Project &project, int *missingPoses)
{
    const AnimationTrack track = trackFromProject(character.skeleton, project, missingPoses);
    auto baked = BakedSequence::bake(character.skeleton, track);
    if (!baked)
        return baked;
    std::vector<std::vector<JointPin>> contacts;
    contacts.reserve(project.keyframes.size());
    for (const Keyframe &keyframe : project.keyframes)
        contacts.push_back(keyframe.contacts);
    baked->setLimbLocks(character.skeleton, findLimbLocks(character, track.keys, contacts));
    baked->setJointLimits(character.skeleton, humanoidJointLimits(character));
    if (project.floor)
        baked->setFootGuards(character.skeleton, footGuards(character));
    return baked;
}

Pose samplePose(const BakedSequence &sequence, double frame)
{
    Pose pose;
    pose.rotations.resize(sequence.jointCount());
    SamplingJob job{&sequence, frame, &pose};
    job.run();
    return pose;
}

} // namespace linea
