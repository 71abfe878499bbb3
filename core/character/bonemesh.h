#pragma once
// Private to character/: the stand-in surface of a rig that comes without a mesh.

#include "skeleton/mesh.h"
#include "skeleton/skeleton.h"

namespace linea {

/**
 * One tapered spindle per bone, rigidly skinned to the bone's parent joint: what the canvas draws
 * for a mesh-less rig (a BVH file), and what gives glTF readers a skin to build an armature from.
 */
SkinnedMesh boneDisplayMesh(const Skeleton &skeleton, double characterHeight);

} // namespace linea
