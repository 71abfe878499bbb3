#pragma once
// Private to character/: turning an aiScene into Linea's skeleton and skinned meshes.

#include "skeleton/mesh.h"
#include "skeleton/skeleton.h"

#include <assimp/scene.h>

#include <map>
#include <string>
#include <vector>

namespace linea {

/** The scene's joints in topological order, with their world bind transforms (may hold scale). */
struct SceneSkeleton {
    std::vector<const aiNode *> nodes;
    Skeleton skeleton;
    std::vector<Mat4> bindWorld;          ///< full affine world bind matrix of each joint
    std::map<const aiNode *, Mat4> world; ///< world transform of every node of the scene
    std::map<std::string, int> jointByName;
};

/** Chooses the joint set (docs in assimpskeleton.cpp) and the rest pose; error if there is none. */
Expected<SceneSkeleton> sceneSkeleton(const aiScene &scene, const std::string &fileName);

/** The scene's triangle meshes in world bind space, skinned to the skeleton's joints. */
std::vector<SkinnedMesh> sceneMeshes(const aiScene &scene, const SceneSkeleton &skeleton);

Mat4 toMat4(const aiMatrix4x4 &m);

} // namespace linea
