#pragma once
// anim/: keyframes, sampling a pose at any time, and converting the poses a project stores.

#include "math/types.h"
#include "project/project.h"

#include <optional>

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

/**
 * The velocity that the curved segments on both sides of a key share there (units per frame).
 * `free` when no neighbour sets it (an end key, or next to a step): a smooth segment then stops
 * at the key, while an ease segment's fast end keeps its own natural speed (see segmentFor).
 */
struct KeyTangent {
    Vec3 velocity = Vec3::Zero();
    bool free = false;
};

/** One side of a key: the segment's mode, its displacement and its length in frames. */
struct KeySide {
    Interpolation mode = Interpolation::Smooth;
    Vec3 delta = Vec3::Zero();
    double frames = 1;
};

/**
 * The tangent at a key between the segments `before` and `after` (either absent at an end).
 * Two curved sides (smooth or ease) take the Catmull-Rom velocity (delta sum / frame sum); a
 * linear side imposes its constant speed; an ease side that is slow at this key (the end of an
 * EaseOut or EaseInOut before it, the start of an EaseIn or EaseInOut after it) imposes rest,
 * so the curve on the other side leaves or arrives at rest too and stays C1.
 */
KeyTangent keyTangent(const std::optional<KeySide> &before, const std::optional<KeySide> &after);

/**
 * The segment 0 -> delta over `frames` for mode, between the tangents at its two keys (the end
 * tangent already in the segment's parameter space; for rotations through the inverse right
 * Jacobian). Step holds (all zero), Linear is linearSegment, Smooth is Hermite between the two
 * tangents; the ease modes are Hermite with zero velocity at their slow ends and, at a fast end
 * whose tangent is free, the natural speed 2·delta/frames (zero second derivative there: an
 * EaseIn alone is u², an EaseOut 2u − u², an EaseInOut the smoothstep 3u² − 2u³).
 */
CubicSegment segmentFor(Interpolation mode, const Vec3 &delta, const KeyTangent &start, const KeyTangent &end,
                        double frames);

} // namespace linea
