#include "skeleton/skinning.h"

namespace linea {

void computeSkinningTransforms(std::span<const RigidTransform> restWorld,
                               std::span<const RigidTransform> poseWorld, std::span<RigidTransform> out)
{
    for (size_t j = 0; j < out.size(); ++j)
        out[j] = poseWorld[j] * restWorld[j].inverse();
}

std::vector<RigidTransform> skinningTransforms(const Skeleton &skeleton, const Pose &pose)
{
    const auto rest = restWorldTransforms(skeleton);
    const auto posed = worldTransforms(skeleton, pose);
    std::vector<RigidTransform> out(rest.size());
    computeSkinningTransforms(rest, posed, out);
    return out;
}

std::vector<Vec3f> skinPositions(const SkinnedMesh &mesh, std::span<const RigidTransform> skinning)
{
    std::vector<Vec3f> out(mesh.positions.size());
    const int jointCount = static_cast<int>(skinning.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const Vec3 p = mesh.positions[v].cast<double>();
        Vec3 sum = Vec3::Zero();
        double total = 0;
        for (int k = 0; k < 4; ++k) {
            const int j = mesh.joints[v][k];
            const double w = mesh.weights[v][k];
            if (w <= 0 || j < 0 || j >= jointCount)
                continue;
            sum += w * skinning[j].apply(p);
            total += w;
        }
        out[v] = (total > 0 ? Vec3(sum / total) : p).cast<float>();
    }
    return out;
}

} // namespace linea
