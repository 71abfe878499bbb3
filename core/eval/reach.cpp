#include "eval/reach.h"

#include "eval/accuracy.h"

#include "anim/motionimport.h"

#include <algorithm>
#include <cmath>
#include <random>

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

double rootRelativeError(const Character &ch, const Pose &a, const Pose &b, const std::vector<unsigned char> *joints)
{
    const auto pa = worldPositions(ch.skeleton, a), pb = worldPositions(ch.skeleton, b);
    if (pa.empty())
        return 0;
    double sum = 0;
    size_t count = 0;
    for (size_t j = 0; j < pa.size(); ++j) {
        if (joints && !(*joints)[j])
            continue;
        sum += ((pa[j] - pa[0]) - (pb[j] - pb[0])).norm();
        ++count;
    }
    return count ? sum / double(count) / std::max(ch.height, 1e-12) : 0.0;
}

namespace {

/** Per joint: not riding with any body line's end (what strokes pose). */
std::vector<unsigned char> posableJoints(const Character &ch)
{
    std::vector<unsigned char> posable(ch.skeleton.size(), 1);
    for (const BodyLine &line : ch.bodyLines)
        for (int r : lineRiders(ch.skeleton, line))
            posable[r] = 0;
    return posable;
}

} // namespace

ReachResult reachTarget(StrokeSolver &solver, const Character &ch, const Pose &target, const ReachOptions &o)
{
    ReachResult result;
    Pose pose = Pose::rest(ch.skeleton);
    result.startError = rootRelativeError(ch, pose, target);
    const auto steps = reachProtocol(ch, target);
    if (steps.empty())
        return result;
    std::mt19937 rng(o.seed);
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
            stroke.points = traceThrough(projectLine(ch.skeleton, target, *line, stroke.camera, o.viewport),
                                         o.trace, rng);
            auto solved = solver.solve(ch, stroke, pose, step.kind == StrokeKind::Secondary ? primary : "", next);
            if (solved)
                pose = next;
            result.errorAfter.push_back(rootRelativeError(ch, pose, target));
            const BodyLine *posed = solved ? ch.findBodyLine(solved->result.bodyLine) : line;
            result.adherenceAfter.push_back(strokeAdherence(ch, posed ? *posed : *line, pose, stroke));
        }
    }
    const std::vector<unsigned char> posable = posableJoints(ch);
    result.posableFinalError = rootRelativeError(ch, pose, target, &posable);
    return result;
}

namespace {

std::vector<Pose> targetsAt(const Character &ch, const BvhClip &clip, const std::vector<int> &picked)
{
    std::vector<Pose> out;
    const int frames = int(clip.frames.size());
    if (frames == 0 || picked.empty())
        return out;
    std::vector<int> clipJointOf(ch.skeleton.size(), -1);
    for (int j = 0; j < ch.skeleton.size(); ++j)
        clipJointOf[j] = clip.skeleton.find(ch.skeleton.names[j]);
    const Pose rest = Pose::rest(ch.skeleton);
    const Quat restRoot = ch.skeleton.restRotations[0];
    for (int f : picked) {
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

} // namespace

std::vector<Pose> mocapTargets(const Character &ch, const BvhClip &clip, int count)
{
    const int frames = int(clip.frames.size());
    std::vector<int> picked;
    for (int i = 0; i < count && frames > 0; ++i)
        picked.push_back(std::min(frames - 1, int((i + 0.5) * frames / count)));
    return targetsAt(ch, clip, picked);
}

std::vector<Pose> mocapTargets(const Character &ch, const BvhClip &clip, int count, unsigned seed)
{
    const int frames = int(clip.frames.size());
    std::vector<int> all(std::max(frames, 0));
    for (int f = 0; f < frames; ++f)
        all[f] = f;
    std::mt19937 rng(seed);
    std::shuffle(all.begin(), all.end(), rng);
    all.resize(std::min<size_t>(all.size(), size_t(std::max(count, 0))));
    std::sort(all.begin(), all.end());
    return targetsAt(ch, clip, all);
}

} // namespace linea
