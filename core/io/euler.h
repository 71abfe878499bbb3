#pragma once
// io/: file formats and the file-system primitives they share (atomic replacement of a file).

#include "math/types.h"

namespace linea {

/**
 * Euler angles of the BVH channel order we write: R = Rz(z) · Rx(x) · Ry(y), column vectors.
 * Vectors hold (z, x, y) in radians, in channel order.
 */
Quat quatFromEulerZXY(const Vec3 &zxy);

/** One set of (z, x, y) angles for q, each in (-pi, pi]; x in [-pi/2, pi/2]. */
Vec3 eulerZXYFromQuat(const Quat &q);

/**
 * The (z, x, y) angles for q closest to `previous` (the previous frame's angles): picks between
 * the two Euler solutions and unwraps each angle by whole turns, so consecutive frames never jump
 * by ±360° or flip through the equivalent solution. At gimbal lock it keeps previous z-free angle.
 */
Vec3 eulerZXYNearest(const Quat &q, const Vec3 &previous);

} // namespace linea
