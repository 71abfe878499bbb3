#pragma once

#include "skeleton/mesh.h"
#include "skeleton/skeleton.h"

#include <span>
#include <vector>

namespace linea {

/**
 * Linear blend skinning transforms of a world-bind-space mesh (skeleton/mesh.h): for every
 * joint j, world_pose(j) * world_rest(j)^-1. out.size() must equal the skeleton's size.
 */
void computeSkinningTransforms(std::span<const RigidTransform> restWorld,
                               std::span<const RigidTransform> poseWorld, std::span<RigidTransform> out);
std::vector<RigidTransform> skinningTransforms(const Skeleton &skeleton, const Pose &pose);

/** CPU linear blend skinning of a mesh's positions, for bounds, picking and tests. */
std::vector<Vec3f> skinPositions(const SkinnedMesh &mesh, std::span<const RigidTransform> skinning);

} // namespace linea
