#pragma once

#include "math/types.h"

namespace linea::fbx {

/**
 * FBX's default rotation order eEulerXYZ: R = Rz * Ry * Rx (column vectors), angles in degrees.
 * Of the equivalent angle triples, returns the one closest to `previous`, so a curve sampled
 * frame by frame has no ±180° or ±360° jumps.
 */
Vec3 eulerXYZDegrees(const Quat &q, const Vec3 &previous = Vec3::Zero());

} // namespace linea::fbx
