#pragma once
// io/: file formats and the file-system primitives they share (atomic replacement of a file).

#include "math/types.h"

namespace linea {

/**
 * The rotation order BVH (`Zrotation Yrotation Xrotation`) and FBX (eEulerXYZ) files get from us,
 * Maya's default "xyz": R = Rz(z) · Ry(y) · Rx(x), column vectors. Angles (x, y, z) in degrees.
 */
Quat quatFromEulerXYZDegrees(const Vec3 &xyz);

/**
 * Angles (x, y, z) in degrees with quatFromEulerXYZDegrees(angles) = q. Of the two solutions and
 * their ±360° unwrappings, returns the one closest to `previous` (the previous frame's angles),
 * so a curve sampled frame by frame never jumps by ±180° or ±360°. At gimbal lock (y = ±90°)
 * only x ∓ z is defined: x keeps its previous value.
 */
Vec3 eulerXYZDegrees(const Quat &q, const Vec3 &previous = Vec3::Zero());

} // namespace linea
