#include "anim/posedata.h"

#include <cmath>

namespace linea {

Quat normalizedRotation(const Quat &q)
{
    const double norm = q.norm();
    if (!std::isfinite(norm) || norm == 0)
        return Quat::Identity();
    if (std::abs(norm - 1.0) <= 1e-12)
        return q;
    return Quat(q.coeffs() / norm);
}

Pose toPose(const Skeleton &skeleton, const PoseData &data)
{
    Pose pose = Pose::rest(skeleton);
    pose.root = data.root;
    // Look joints up in the map rather than names in the skeleton: O(n log m), and names the
    // skeleton lacks are skipped without a second pass.
    for (int i = 0; i < skeleton.size(); ++i) {
        const auto it = data.rotations.find(skeleton.names[i]);
        if (it != data.rotations.end())
            pose.rotations[i] = normalizedRotation(it->second);
    }
    return pose;
}

PoseData toPoseData(const Skeleton &skeleton, const Pose &pose)
{
    PoseData data;
    data.root = pose.root;
    for (int i = 0; i < skeleton.size(); ++i) {
        const bool has = static_cast<size_t>(i) < pose.rotations.size();
        data.rotations[skeleton.names[i]] = has ? pose.rotations[i] : Quat::Identity();
    }
    return data;
}

Status checkPoseMatches(const Skeleton &skeleton, const PoseData &data)
{
    std::string unknown;
    int count = 0;
    for (const auto &[name, rotation] : data.rotations) {
        if (skeleton.find(name) >= 0)
            continue;
        unknown += (count++ ? ", " : "") + name;
    }
    if (count == 0)
        return {};
    return makeError(std::string(count == 1 ? "the pose names a joint" : "the pose names joints") +
                     " the character does not have: " + unknown);
}

} // namespace linea
