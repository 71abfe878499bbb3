#include "skeleton/skeleton.h"

#include <cmath>

namespace linea {

int Skeleton::find(std::string_view name) const
{
    for (int i = 0; i < size(); ++i)
        if (names[i] == name)
            return i;
    return -1;
}

std::vector<std::vector<int>> Skeleton::children() const
{
    std::vector<std::vector<int>> result(names.size());
    for (int i = 0; i < size(); ++i)
        if (parents[i] >= 0)
            result[parents[i]].push_back(i);
    return result;
}

int Skeleton::addJoint(std::string name, int parent, const Vec3 &restTranslation, const Quat &restRotation)
{
    names.push_back(std::move(name));
    parents.push_back(parent);
    restTranslations.push_back(restTranslation);
    restRotations.push_back(restRotation.normalized());
    return size() - 1;
}

Status Skeleton::validate() const
{
    const size_t n = names.size();
    if (n == 0)
        return makeError("the skeleton has no joints");
    if (parents.size() != n || restTranslations.size() != n || restRotations.size() != n)
        return makeError("the skeleton's joint arrays have different sizes");
    if (n > static_cast<size_t>(kMaxJoints))
        return makeError("the skeleton has " + std::to_string(n) + " joints; Linea poses rigs of up to " +
                         std::to_string(kMaxJoints));
    if (parents[0] != -1)
        return makeError("joint 0 (" + names[0] + ") must be a root");
    std::vector<int> depth(n, 0);
    for (size_t i = 0; i < n; ++i) {
        if (parents[i] >= static_cast<int>(i) || parents[i] < -1)
            return makeError("joint " + names[i] + " comes before its parent");
        depth[i] = parents[i] < 0 ? 0 : depth[parents[i]] + 1;
        if (depth[i] > kMaxJointDepth)
            return makeError("joint " + names[i] + " is more than " + std::to_string(kMaxJointDepth) +
                             " joints below its root; Linea poses chains of up to that");
        if (!restTranslations[i].allFinite() || !restRotations[i].coeffs().allFinite())
            return makeError("joint " + names[i] + " has a non-finite rest transform");
        if (std::abs(restRotations[i].norm() - 1.0) > 1e-6)
            return makeError("joint " + names[i] + " has a non-unit rest rotation");
    }
    return {};
}

Pose Pose::rest(const Skeleton &skeleton)
{
    Pose pose;
    pose.root = skeleton.size() > 0 ? skeleton.restTranslations[0] : Vec3::Zero();
    pose.rotations.assign(skeleton.names.size(), Quat::Identity());
    return pose;
}

bool Pose::isFinite() const
{
    if (!root.allFinite())
        return false;
    for (const Quat &q : rotations)
        if (!q.coeffs().allFinite())
            return false;
    return true;
}

void computeWorldTransforms(const Skeleton &skeleton, const Pose &pose, std::span<RigidTransform> out)
{
    const int n = skeleton.size();
    const Vec3 rootShift = n > 0 ? Vec3(pose.root - skeleton.restTranslations[0]) : Vec3::Zero();
    const bool hasRotations = pose.rotations.size() == static_cast<size_t>(n);
    for (int i = 0; i < n; ++i) {
        const Quat local = hasRotations ? skeleton.restRotations[i] * pose.rotations[i]
                                        : skeleton.restRotations[i];
        const int p = skeleton.parents[i];
        if (p < 0) {
            out[i].rotation = local;
            out[i].translation = skeleton.restTranslations[i] + rootShift;
        } else {
            out[i].rotation = out[p].rotation * local;
            out[i].translation = out[p].apply(skeleton.restTranslations[i]);
        }
    }
}

std::vector<RigidTransform> worldTransforms(const Skeleton &skeleton, const Pose &pose)
{
    std::vector<RigidTransform> out(skeleton.names.size());
    computeWorldTransforms(skeleton, pose, out);
    return out;
}

std::vector<Vec3> worldPositions(const Skeleton &skeleton, const Pose &pose)
{
    const auto world = worldTransforms(skeleton, pose);
    std::vector<Vec3> positions(world.size());
    for (size_t i = 0; i < world.size(); ++i)
        positions[i] = world[i].translation;
    return positions;
}

std::vector<RigidTransform> restWorldTransforms(const Skeleton &skeleton)
{
    return worldTransforms(skeleton, Pose::rest(skeleton));
}

} // namespace linea
