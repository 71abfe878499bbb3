#pragma once

#include "math/types.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace linea {

/**
 * A skinned triangle mesh in world bind space: vertex positions are where they sit when the
 * skeleton is at rest. A joint j deforms a vertex by world_pose(j) * world_rest(j)^-1, so the
 * canvas and the exporters need no separate inverse-bind matrices.
 */
struct SkinnedMesh {
    std::string name;
    std::vector<Vec3f> positions;
    std::vector<Vec3f> normals;
    std::vector<Vec3f> colors;                  ///< per-vertex base colour (linear RGB)
    std::vector<std::array<int, 4>> joints;     ///< up to 4 influencing joints a vertex
    std::vector<std::array<float, 4>> weights;  ///< their weights, summing to 1
    std::vector<std::uint32_t> indices;         ///< triangles
    /// Every surface closed and wound counter-clockwise seen from outside: back faces can be
    /// culled (halves what software GL rasterises). False for imported meshes, which may be open.
    bool closed = false;
    /// Made by Linea for a rig that came without a surface (boneDisplayMesh); finishCharacter
    /// rebuilds it, so a character finished twice (import, then a humanoid override) is the same.
    bool standIn = false;

    size_t vertexCount() const { return positions.size(); }
};

} // namespace linea
