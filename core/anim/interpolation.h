#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "math/types.h"

namespace linea {

/** Rotation vector (axis · angle, radians) of q, taking the shorter arc (angle <= pi). */
Vec3 rotationLog(const Quat &q);
/** The unit quaternion of a rotation vector; rotationExp(rotationLog(q)) == ±q. */
Quat rotationExp(const Vec3 &v);
/**
 * Inverse of SO(3)'s right Jacobian at v: for R(t) = Exp(v(t)) with body angular velocity w,
 * v'(t) = inverseRightJacobian(v) · w. Finite up to |v| = pi.
 */
Mat3 inverseRightJacobian(const Vec3 &v);

/** Flips q to -q when that puts it in the same hemisphere as reference (dot >= 0). */
inline Quat alignedTo(const Quat &q, const Quat &reference)
{
    return q.dot(reference) < 0 ? Quat(-q.w(), -q.x(), -q.y(), -q.z()) : q;
}

/**
 * A cubic without constant term, c(u) = a·u + b·u² + c·u³ for u in [0, 1]: the offset of a
 * segment from its first key (a root displacement, or a rotation vector relative to the key).
 */
struct CubicSegment {
    Vec3 a = Vec3::Zero();
    Vec3 b = Vec3::Zero();
    Vec3 c = Vec3::Zero();

    Vec3 evaluate(double u) const { return ((c * u + b) * u + a) * u; }
    /** Derivative with respect to u. */
    Vec3 derivative(double u) const { return (3 * c * u + 2 * b) * u + a; }
};

/**
 * The cubic Hermite segment from 0 to `delta` over `duration` whose derivatives with respect to
 * time are `startVelocity` and `endVelocity` (units per frame).
 */
CubicSegment hermiteSegment(const Vec3 &delta, const Vec3 &startVelocity, const Vec3 &endVelocity,
                            double duration);
/** The segment 0 -> delta at constant speed (lerp; on rotation vectors, slerp). */
inline CubicSegment linearSegment(const Vec3 &delta)
{
    return {delta, Vec3::Zero(), Vec3::Zero()};
}

} // namespace linea
