#pragma once
// Private to character/: the built-in mannequin's skeleton and its procedural mesh.

#include "skeleton/mesh.h"
#include "skeleton/skeleton.h"

namespace linea {

/** The mannequin's joints and rest offsets (docs/mannequin.md), metres, identity rest rotations. */
Skeleton mannequinSkeleton();

/** The wooden body: tapered segments, joint balls, egg head, blocks, paddle hands, wedge feet. */
SkinnedMesh mannequinMesh(const Skeleton &skeleton);

} // namespace linea
