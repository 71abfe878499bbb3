#pragma once
// Where a character stands at rest, for the rest-placement and upright tests.

#include "character/character.h"

#include <algorithm>

namespace linea::test {

/** The lowest joint's height in the rest pose. */
inline double lowestJoint(const Character &c)
{
    double lowest = 1e300;
    for (const Vec3 &p : worldPositions(c.skeleton, Pose::rest(c.skeleton)))
        lowest = std::min(lowest, p.y());
    return lowest;
}

/** The lowest bind-pose vertex's height over every mesh. */
inline double lowestVertex(const Character &c)
{
    double lowest = 1e300;
    for (const SkinnedMesh &mesh : c.meshes)
        for (const Vec3f &p : mesh.positions)
            lowest = std::min(lowest, double(p.y()));
    return lowest;
}

} // namespace linea::test
