#include "eval/reach.h"

#include "eval/accuracy.h"

#include "anim/motionimport.h"

#include <algorithm>
#include <cmath>

namespace linea {

std::vector<ReachStep> reachProtocol(const Character &ch, const Pose &target)
{
    if (!ch.humanoid)
        return {};
    const auto world = worldPositions(ch.skeleton, target);
    const HumanoidMap &map = *ch.humanoid;
    const bool leftLower = world[map.joint(Extremity::LeftFoot)].y() <= world[map.joint(Extremity::RightFoot)].y();
    const std::string primary = leftLower ? "head-left_foot" : "head-right_foot";
    using K = StrokeKind;
    return {{primary, ViewKind::Front, K::LineOfAction},          {primary, ViewKind::Left, K::LineOfAction},
            {"left_foot-right_foot", ViewKind::Front, K::Secondary}, {"left_foot-right_foot", ViewKind::Left, K::Secondary},
            {"left_hand-right_hand", ViewKind::Front, K::Secondary}, {"left_hand-right_hand", ViewKind::Left, K::Secondary}};
}

double rootRelativeError(const Character &ch, const Pose &a, const Pose &b)
{
    const auto pa = worldPositions(ch.skeleton, a), pb = worldPositions(ch.skeleton, b);
    if (pa.empty())
        return 0;
    double sum = 0;
    for (size_t j = 0; j < pa.size(); ++j)
        sum += ((pa[j] - pa[0]) - (pb[j] - pb[0])).norm();
    return sum / double(pa.size()) / std::max(ch.height, 1e-12);
}

ReachResult reachTarget(StrokeSolver &solver, const Character &ch, const Pose &target, const ReachOptions &o)
{
    ReachResult result;
    Pose pose = Pose::rest(ch.skeleton);
    result.startError = rootRelativeError(ch, pose, target);
    const auto steps = reachProtocol(ch, target);
    if (steps.empty())
        return result;
    std::mt19937 rng(7);
    const Vec3 centre = restCentre(ch), facing = restFacing(ch);
    const std::string primary = steps.front().line;
    Pose next;
    for (int round = 0; round < std::max(o.rounds, 1); ++round) {
        for (const ReachStep &step : steps) {
            const BodyLine *line = ch.findBodyLine(step.line);
            if (!line)
                continue;
            Stroke stroke;
            stroke.kind = step.kind;
            stroke.bodyLine = step.line;
            stroke.viewport = o.viewport;
            stroke.camera = viewCamera(centre, facing, step.view, 1, 0, o.distanceHeights * ch.height);
            stroke.points = traceThrough(projectJoints(ch.skeleton, target, line->joints, stroke.camera, o.viewport),
                                         o.trace, rng);
            auto solved = solver.solve(ch, stroke, pose, step.kind == StrokeKind::Secondary ? primary : "", next);
            if (solved)
                pose = next;
            result.errorAfter.push_back(rootRelativeError(ch, pose, target));
            const BodyLine *posed = solved ? ch.findBodyLine(solved->result.bodyLine) : line;
            result.adherenceAfter.push_back(strokeAdherence(ch, (posed ? posed : line)->joints, pose, stroke));
        }
    }
    return result;
}

std::vector<Pose> mocapTargets(const Character &ch, const BvhClip &clip, int count)
{
    std::vector<Pose> out;
    const int frames = int(clip.frames.size());
    if (frames == 0 || count < 1)
        return out;
    std::vector<int> clipJointOf(ch.skeleton.size(), -1);
    for (int j = 0; j < ch.skeleton.size(); ++j)
        clipJointOf[j] = clip.skeleton.find(ch.skeleton.names[j]);
    const Pose rest = Pose::rest(ch.skeleton);
    const Quat restRoot = ch.skeleton.restRotations[0];
    for (int i = 0; i < count; ++i) {
        const int f = std::min(frames - 1, int((i + 0.5) * frames / count));
        Pose pose = retargetPose(ch.skeleton, clip, clipJointOf, clip.frames[f]);
        // Over the rest root, and facing as at rest: the twist about the vertical of the hips'
        // change of orientation from rest is taken off.
        pose.root.x() = rest.root.x();
        pose.root.z() = rest.root.z();
        const Quat world = restRoot * pose.rotations[0];
        const Quat change = world * restRoot.conjugate();
        Quat twist(change.w(), 0, change.y(), 0);
        if (twist.norm() < 1e-9)
            twist = Quat::Identity();
        twist.normalize();
        pose.rotations[0] = (restRoot.conjugate() * (twist.conjugate() * world)).normalized();
        out.push_back(pose);
    }
    return out;
}

} // namespace linea
