#pragma once
// math/: vector types, rigid transforms and the camera projection of docs/conventions.md.

#include "math/types.h"

namespace linea {

/**
 * A change of world units, p -> scale * p about the origin, so the floor (y = 0) stays the floor:
 * what the same skeleton in other units does to world space (anim/sameskeleton.h). Mapping a
 * camera's eye and target by it keeps every pixel.
 */
struct WorldMapping {
    double scale = 1;

    Vec3 apply(const Vec3 &p) const { return scale * p; }
    WorldMapping inverse() const { return {1.0 / scale}; }
    bool isIdentity() const { return scale == 1; }
};

} // namespace linea
