#include "anim/strokeops.h"

#include "anim/keyframeops.h"
#include "anim/posedata.h"
#include "solve/strokehistory.h"

namespace linea {

namespace {

/** The body line of the last line-of-action stroke: what a secondary stroke must leave alone. */
std::string lastLineOfAction(const Keyframe &key)
{
    for (auto it = key.strokes.rbegin(); it != key.strokes.rend(); ++it)
        if (it->kind == StrokeKind::LineOfAction && it->result)
            return it->result->bodyLine;
    return {};
}

} // namespace

Pose keyframeStartPose(const Project &project, const Skeleton &skeleton, int index)
{
    if (index < 0 || index >= static_cast<int>(project.keyframes.size()))
        return Pose::rest(skeleton);
    const Keyframe &key = project.keyframes[index];
    if (key.basePose)
        return toPose(skeleton, *key.basePose);
    return index > 0 ? keyframeFinalPose(project, skeleton, index - 1) : Pose::rest(skeleton);
}

Pose keyframeFinalPose(const Project &project, const Skeleton &skeleton, int index)
{
    if (index >= 0 && index < static_cast<int>(project.keyframes.size()) && project.keyframes[index].pose)
        return toPose(skeleton, *project.keyframes[index].pose);
    return keyframeStartPose(project, skeleton, index);
}

Expected<StrokeSolveSummary> appendStroke(Project &project, const Character &character, int frame, Stroke stroke,
                                          StrokeSolver &solver, const IterationCallback &callback)
{
    const int index = findKeyframe(project, frame);
    if (index < 0)
        return makeError("there is no keyframe at frame " + std::to_string(frame) + "; add one first");
    Keyframe &key = project.keyframes[index];
    const Skeleton &sk = character.skeleton;
    const Pose start = keyframeFinalPose(project, sk, index);
    const std::string primary = stroke.kind == StrokeKind::Secondary ? lastLineOfAction(key) : std::string();
    Pose solved;
    auto summary = solver.solve(character, stroke, start, primary, solved, callback);
    if (!summary)
        return summary.error();
    if (!key.basePose) // the pose this first stroke started from: the key's own (a mocap key) or its start
        key.basePose = toPoseData(sk, start);
    stroke.result = summary->result;
    key.strokes.push_back(std::move(stroke));
    key.pose = toPoseData(sk, solved);
    return summary;
}

Status replayKeyframe(Project &project, const Character &character, int index, StrokeSolver &solver)
{
    if (index < 0 || index >= static_cast<int>(project.keyframes.size()))
        return makeError("no keyframe number " + std::to_string(index));
    const Skeleton &sk = character.skeleton;
    Keyframe replayed = project.keyframes[index];
    Pose current = keyframeStartPose(project, sk, index);
    if (!replayed.basePose && !replayed.strokes.empty())
        replayed.basePose = toPoseData(sk, current);
    std::string primary;
    Pose next;
    for (size_t s = 0; s < replayed.strokes.size(); ++s) {
        Stroke &stroke = replayed.strokes[s];
        const std::string locked = stroke.kind == StrokeKind::Secondary ? primary : std::string();
        auto summary = solver.solve(character, stroke, current, locked, next);
        if (!summary)
            return makeError("keyframe at frame " + std::to_string(replayed.frame) + ", stroke " +
                             std::to_string(s + 1) + ": " + summary.message());
        stroke.result = summary->result;
        if (stroke.kind == StrokeKind::LineOfAction)
            primary = summary->result.bodyLine;
        current = next;
    }
    replayed.pose = toPoseData(sk, current);
    project.keyframes[index] = std::move(replayed);
    return {};
}

Expected<Stroke> removeLastStroke(Project &project, const Character &character, int frame, StrokeSolver &solver)
{
    const int index = findKeyframe(project, frame);
    if (index < 0)
        return makeError("there is no keyframe at frame " + std::to_string(frame));
    if (project.keyframes[index].strokes.empty())
        return makeError("the keyframe at frame " + std::to_string(frame) + " has no stroke to remove");
    const Keyframe before = project.keyframes[index];
    Stroke removed = project.keyframes[index].strokes.back();
    project.keyframes[index].strokes.pop_back();
    if (Status s = replayKeyframe(project, character, index, solver); !s) {
        project.keyframes[index] = before;
        return s.error();
    }
    return removed;
}

Status changeCharacter(Project &project, const Character &character, const std::string &spec,
                       const SolveOptions &options)
{
    Project changed = project;
    changed.character = spec;
    changed.humanoid.clear(); // it names the old rig's joints
    for (Keyframe &key : changed.keyframes) {
        key.basePose.reset(); // a pose of the old rig: its joints and proportions are not the new one's
        if (!key.strokes.empty())
            key.pose.reset();
        for (Stroke &stroke : key.strokes)
            stroke.result.reset();
    }
    if (Status s = solveKeyframes(changed, character, options); !s)
        return s;
    project = std::move(changed);
    return {};
}

} // namespace linea
