#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "math/worldmapping.h"
#include "skeleton/skeleton.h"

#include <optional>
#include <vector>

namespace linea {

/**
 * How a skeleton is another one again (docs/project-format.md, "Changing the character"): the
 * same joints by name, the same parents, and rest joint positions, from the root, that are the
 * other's up to one scale (other units: Linea's BVH export writes centimetres). Where the root
 * stands at rest may differ: a rig stands on the floor by its lowest point, a mesh's soles or,
 * without a mesh, its toe joints (Character::floorOffset).
 */
struct SkeletonMatch {
    std::vector<int> fromJoint; ///< per joint of the new skeleton, the same joint of the old one
    WorldMapping mapping;       ///< the new rig's units per old unit
};

/**
 * Rest joint positions (relative to the root, after the scale) may differ by this fraction of
 * the rig's size: files written to 8 decimals and read back in floats, never an edit of a bone.
 */
constexpr double kSameSkeletonTolerance = 1e-4;

/**
 * The match of `to` with `from`, or nullopt when `to` is another rig. A joint of `to` matches
 * the joint of `from` with its name, or with the name Linea's BVH export gives it
 * ("mixamorig:Hips" is written "mixamorig_Hips"), or, named "EndSite_X", the only child of X
 * when that child is a leaf (Assimp names an End Site so, and Linea writes such a leaf as one),
 * and the other way round (back from the BVH to the rig it was written of).
 * Rest rotations may differ (a BVH export bakes them into offsets): only positions are compared.
 * A scale within 1e-6 of a power of ten (or 1) is taken as exactly that (floats read back).
 */
std::optional<SkeletonMatch> matchSameSkeleton(const Skeleton &from, const Skeleton &to);

} // namespace linea
