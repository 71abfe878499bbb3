#include "solve/strokehistory.h"

#include "anim/contacts.h"
#include "anim/posedata.h"

#include <algorithm>
#include <string>

namespace linea {

namespace {

Expected<Pose> storedPose(const Skeleton &sk, const PoseData &data, const std::string &where)
{
    // Joint names the character lacks are kept in the file and ignored (docs/project-format.md).
    Pose pose = toPose(sk, data);
    if (!pose.isFinite())
        return makeError(where + ": the pose has a non-finite value");
    return pose;
}

} // namespace

SolveOptions projectSolveOptions(const Project &project, SolveOptions base)
{
    base.floor = project.floor;
    return base;
}

void followProject(StrokeSolver &solver, const Project &project)
{
    if (solver.options().floor != project.floor)
        solver = StrokeSolver(projectSolveOptions(project, solver.options()));
}

std::vector<JointPin> solvedContacts(const Character &character, const Pose &pose,
                                     const std::vector<std::string> &planted)
{
    std::vector<JointPin> contacts = plantedContacts(character, pose, kContactTolerance);
    if (planted.empty())
        return contacts;
    const Skeleton &sk = character.skeleton;
    const std::vector<Vec3> world = worldPositions(sk, pose);
    for (const std::string &name : planted) {
        const int j = sk.find(name);
        const bool listed =
            std::any_of(contacts.begin(), contacts.end(), [&](const JointPin &c) { return c.joint == name; });
        if (j >= 0 && !listed)
            contacts.push_back({name, world[j]});
    }
    return contacts;
}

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

Status solveKeyframe(Project &project, const Character &character, int k, StrokeSolver &solver,
                     const ProgressFn &progress)
{
    followProject(solver, project);
    const Skeleton &sk = character.skeleton;
    Keyframe &key = project.keyframes[k];
    const std::string where = "keyframes[" + std::to_string(k) + "]";
    Pose current = k > 0 ? keyframeFinalPose(project, sk, k - 1) : Pose::rest(sk);
    if (key.basePose) {
        auto base = storedPose(sk, *key.basePose, where + ".base_pose");
        if (!base)
            return base.error();
        current = std::move(base.value());
    } else if (!key.strokes.empty()) {
        key.basePose = toPoseData(sk, current);
    }
    if (key.strokes.empty() && key.pose) {
        auto pose = storedPose(sk, *key.pose, where + ".pose");
        if (!pose)
            return pose.error();
        current = std::move(pose.value());
    }
    std::string lastLineOfAction;
    std::vector<std::string> planted; // by the last stroke's solve
    Pose next;
    for (size_t s = 0; s < key.strokes.size(); ++s) {
        Stroke &stroke = key.strokes[s];
        SolveProgress info{k, key.frame, int(s)};
        IterationCallback onIteration;
        if (progress)
            onIteration = [&](const IterationInfo &it) {
                SolveProgress p = info;
                p.iteration = it.iteration;
                p.energy = it.energy;
                progress(p);
                return true;
            };
        const std::string_view primary =
            stroke.kind == StrokeKind::Secondary ? std::string_view(lastLineOfAction) : std::string_view();
        auto summary = solver.solve(character, stroke, current, primary, next, onIteration);
        if (!summary)
            return makeError(where + ".strokes[" + std::to_string(s) + "]: " + summary.message());
        stroke.result = summary->result;
        planted = summary->result.contacts;
        if (stroke.kind == StrokeKind::LineOfAction && !isLimbLineId(summary->result.bodyLine))
            lastLineOfAction = summary->result.bodyLine; // a limb line is no line of action
        current = next;
        if (progress) {
            info.energy = summary->result.energy;
            info.done = &summary.value();
            progress(info);
        }
    }
    if (!key.strokes.empty() || !key.pose)
        key.pose = toPoseData(sk, current);
    if (!key.basePose && key.strokes.empty())
        key.basePose = toPoseData(sk, current);
    key.contacts = solvedContacts(character, current, planted); // for the foot lock
    return {};
}

Status solveKeyframes(Project &project, const Character &character, const SolveOptions &options,
                      const ProgressFn &progress)
{
    StrokeSolver solver(projectSolveOptions(project, options));
    for (size_t k = 0; k < project.keyframes.size(); ++k)
        if (Status s = solveKeyframe(project, character, int(k), solver, progress); !s)
            return s;
    return {};
}

Status solveMissingPoses(Project &project, const Character &character)
{
    bool needed = false;
    for (const Keyframe &k : project.keyframes)
        needed = needed || (!k.pose && !k.strokes.empty());
    if (!needed)
        return {};
    Project solved = project;
    if (Status s = solveKeyframes(solved, character); !s)
        return s;
    for (size_t i = 0; i < project.keyframes.size(); ++i)
        if (!project.keyframes[i].pose) {
            project.keyframes[i].pose = solved.keyframes[i].pose;
            project.keyframes[i].contacts = solved.keyframes[i].contacts;
        }
    return {};
}

} // namespace linea
