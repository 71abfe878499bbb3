#include "anim/motionimport.h"

#include "anim/posedata.h"
#include "io/bvhwriter.h"

#include <cmath>

namespace linea {

std::vector<int> matchClipJoints(const Skeleton &character, const BvhClip &clip)
{
    const std::vector<std::string> exported = bvhJointNames(character);
    std::vector<int> clipJointOf(character.size(), -1);
    for (int j = 0; j < character.size(); ++j) {
        clipJointOf[j] = clip.skeleton.find(character.names[j]);
        if (clipJointOf[j] < 0)
            clipJointOf[j] = clip.skeleton.find(exported[j]);
    }
    return clipJointOf;
}

double clipUnitScale(const Skeleton &character, const BvhClip &clip, const std::vector<int> &clipJointOf)
{
    double ours = 0, theirs = 0;
    for (int j = 0; j < character.size(); ++j) {
        const int c = clipJointOf[j];
        if (c < 0 || character.parents[j] < 0 || clip.skeleton.parents[c] < 0)
            continue;
        ours += character.restTranslations[j].norm();
        theirs += clip.skeleton.restTranslations[c].norm();
    }
    if (!(ours > 0 && theirs > 0))
        return 1.0;
    const double ratio = ours / theirs;
    if (ratio >= 0.5 && ratio <= 2.0)
        return 1.0;
    for (double unit : {10.0, 100.0, 1000.0, 39.3700787, 3.2808399, 2.54, 30.48, 25.4})
        for (double candidate : {unit, 1.0 / unit})
            if (std::abs(ratio / candidate - 1.0) < 0.02)
                return candidate;
    return ratio;
}

namespace {

/** The 24 rotations that take world axes to world axes (signed permutations with determinant 1). */
std::vector<Mat3> axisTurns()
{
    std::vector<Mat3> turns;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto &perm : perms)
        for (int signs = 0; signs < 8; ++signs) {
            Mat3 m = Mat3::Zero();
            for (int r = 0; r < 3; ++r)
                m(r, perm[r]) = (signs >> r & 1) ? -1.0 : 1.0;
            if (m.determinant() > 0)
                turns.push_back(m);
        }
    return turns;
}

} // namespace

Quat clipTurn(const Skeleton &character, const BvhClip &clip, const std::vector<int> &clipJointOf)
{
    const std::vector<Vec3> ours = worldPositions(character, Pose::rest(character));
    const std::vector<Vec3> theirs = worldPositions(clip.skeleton, Pose::rest(clip.skeleton));
    // Bones both rigs have (a joint and its parent matched), as unit directions, weighted by length.
    std::vector<std::pair<Vec3, Vec3>> bones;
    std::vector<double> weights;
    double total = 0;
    for (int j = 0; j < character.size(); ++j) {
        const int p = character.parents[j];
        if (p < 0 || clipJointOf[j] < 0 || clipJointOf[p] < 0)
            continue;
        const Vec3 a = theirs[clipJointOf[j]] - theirs[clipJointOf[p]], b = ours[j] - ours[p];
        if (a.norm() < 1e-12 || b.norm() < 1e-12)
            continue;
        bones.emplace_back(a.normalized(), b.normalized());
        weights.push_back(b.norm());
        total += b.norm();
    }
    auto score = [&](const Mat3 &m) {
        double s = 0;
        for (size_t i = 0; i < bones.size(); ++i)
            s += weights[i] * (m * bones[i].first).dot(bones[i].second);
        return s;
    };
    const double identity = score(Mat3::Identity());
    Mat3 best = Mat3::Identity();
    double bestScore = identity;
    for (const Mat3 &m : axisTurns())
        if (const double s = score(m); s > bestScore) {
            best = m;
            bestScore = s;
        }
    // Only a clear win turns the clip: proportions and rest poses that differ (a T-pose clip on an
    // A-pose rig) move the score by far less than a quarter turn of the whole skeleton does.
    if (bestScore - identity < 0.25 * total)
        return Quat::Identity();
    return Quat(best).normalized();
}

Pose retargetPose(const Skeleton &character, const BvhClip &clip, const std::vector<int> &clipJointOf,
                  const Pose &clipPose, double clipScale, const Quat &turn)
{
    const int n = character.size();
    const std::vector<RigidTransform> clipRest = restWorldTransforms(clip.skeleton);
    const std::vector<RigidTransform> clipWorld = worldTransforms(clip.skeleton, clipPose);
    const std::vector<RigidTransform> charRest = restWorldTransforms(character);
    Pose pose = Pose::rest(character);
    std::vector<Quat> world(n);
    for (int j = 0; j < n; ++j) {
        const int p = character.parents[j];
        const Quat parentWorld = p < 0 ? Quat::Identity() : world[p];
        const int c = clipJointOf[j];
        if (c < 0) {
            world[j] = parentWorld * character.restRotations[j];
            continue;
        }
        // The clip joint's change of world orientation from rest, in our axes, applied to our rest.
        const Quat delta = turn * clipWorld[c].rotation * clipRest[c].rotation.conjugate() * turn.conjugate();
        world[j] = (delta * charRest[j].rotation).normalized();
        pose.rotations[j] =
            (character.restRotations[j].conjugate() * parentWorld.conjugate() * world[j]).normalized();
    }
    const int rootClip = clipJointOf.empty() ? -1 : clipJointOf[0];
    if (rootClip >= 0)
        pose.root = turn * clipWorld[rootClip].translation * clipScale;
    else
        pose.root = character.restTranslations[0] +
                    turn * (clipPose.root - clip.skeleton.restTranslations[0]) * clipScale;
    return pose;
}

Expected<ImportedMotion> motionToKeyframes(const Skeleton &character, const BvhClip &clip,
                                           const MotionImportOptions &options)
{
    if (Status s = character.validate(); !s)
        return makeError("cannot import motion: " + s.message());
    if (options.every < 1)
        return makeError("keep every N-th frame needs N >= 1");
    const int clipFrames = static_cast<int>(clip.frames.size());
    if (clipFrames == 0)
        return makeError("the motion clip has no frames");
    const int last = options.lastClipFrame < 0 ? clipFrames - 1 : options.lastClipFrame;
    if (options.firstClipFrame < 0 || options.firstClipFrame > last || last >= clipFrames)
        return makeError("the clip frame range " + std::to_string(options.firstClipFrame) + " to " +
                         std::to_string(last) + " is outside the clip's " + std::to_string(clipFrames) +
                         " frames");
    if (options.firstKeyframe < 0)
        return makeError("the first keyframe must be at frame 0 or later");

    ImportedMotion result;
    const std::vector<int> clipJointOf = matchClipJoints(character, clip);
    for (int c : clipJointOf)
        result.matchedJoints += c >= 0;
    if (result.matchedJoints == 0)
        return makeError("the clip shares no joint names with the character (clip root: " +
                         clip.skeleton.names[0] + ", character root: " + character.names[0] + ")");
    if (!(options.clipScale >= 0) || !std::isfinite(options.clipScale))
        return makeError("the clip's unit scale must be a positive number (or 0 to find it)");
    result.clipScale = options.clipScale > 0 ? options.clipScale : clipUnitScale(character, clip, clipJointOf);
    result.fps = clip.fps() / options.every;
    result.turn = clipTurn(character, clip, clipJointOf);
    int frame = options.firstKeyframe;
    for (int f = options.firstClipFrame; f <= last; f += options.every, ++frame) {
        Keyframe key;
        key.frame = frame;
        key.interpolation = options.interpolation;
        key.pose = toPoseData(character, retargetPose(character, clip, clipJointOf, clip.frames[f],
                                                      result.clipScale, result.turn));
        result.keyframes.push_back(std::move(key));
    }
    return result;
}

Expected<ImportedMotion> importBvhMotion(const Skeleton &character, const std::filesystem::path &path,
                                         const MotionImportOptions &options)
{
    auto clip = readBvh(path);
    if (!clip)
        return clip.error();
    return motionToKeyframes(character, *clip, options);
}

} // namespace linea
