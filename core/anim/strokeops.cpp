#include "anim/strokeops.h"

#include "anim/contacts.h"
#include "anim/keyframeops.h"
#include "anim/posedata.h"
#include "solve/strokehistory.h"

namespace linea {

namespace {

/** The body line of the last line-of-action stroke: what a secondary stroke must leave alone. */
std::string lastLineOfAction(const Keyframe &key)
{
    for (auto it = key.strokes.rbegin(); it != key.strokes.rend(); ++it)
        if (it->kind == StrokeKind::LineOfAction && it->result && !isLimbLineId(it->result->bodyLine))
            return it->result->bodyLine;
    return {};
}

} // namespace

Expected<StrokeSolveSummary> appendStroke(Project &project, const Character &character, int frame, Stroke stroke,
                                          StrokeSolver &solver, const IterationCallback &callback)
{
    const int index = findKeyframe(project, frame);
    if (index < 0)
        return makeError("there is no keyframe at frame " + std::to_string(frame) + "; add one first");
    followProject(solver, project);
    Keyframe &key = project.keyframes[index];
    const Skeleton &sk = character.skeleton;
    const Pose start = keyframeFinalPose(project, sk, index);
    const std::string primary = stroke.kind == StrokeKind::Secondary ? lastLineOfAction(key) : std::string();
    if (stroke.pins.empty()) // a new stroke; one appended again by undo keeps the pins it had
        stroke.pins = key.pins;
    Pose solved;
    auto summary = solver.solve(character, stroke, start, primary, solved, callback);
    if (!summary)
        return summary.error();
    if (!key.basePose) // the pose this first stroke started from: the key's own (a mocap key) or its start
        key.basePose = toPoseData(sk, start);
    stroke.result = summary->result;
    key.strokes.push_back(std::move(stroke));
    key.pose = toPoseData(sk, solved);
    key.contacts = solvedContacts(character, solved, summary->result.contacts);
    return summary;
}

Status replayKeyframe(Project &project, const Character &character, int index, StrokeSolver &solver)
{
    if (index < 0 || index >= static_cast<int>(project.keyframes.size()))
        return makeError("no keyframe number " + std::to_string(index));
    const Keyframe before = project.keyframes[index];
    Keyframe &key = project.keyframes[index];
    if (!key.strokes.empty() || key.basePose)
        key.pose.reset(); // the strokes (or, with none left, the start pose) give the pose again
    if (Status s = solveKeyframe(project, character, index, solver); !s) {
        project.keyframes[index] = before;
        return s;
    }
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

} // namespace linea
