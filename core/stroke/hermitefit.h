#pragma once
// stroke/: the LOA-shaped curve of paper §2: one or two cubic Hermite curves fitted to a stroke.

#include "math/types.h"

#include <array>
#include <cmath>
#include <span>

namespace linea {

/** A tangent in polar coordinates, the parametrisation §2 fits (angle in radians, pixels). */
struct PolarTangent {
    double angle = 0;
    double length = 0;
    Vec2 vector() const { return length * Vec2(std::cos(angle), std::sin(angle)); }
    static PolarTangent fromVector(const Vec2 &v) { return {std::atan2(v.y(), v.x()), v.norm()}; }
};

/** One cubic Hermite curve on u in [0, 1]: end points p0, p1 and end tangents m0, m1. */
struct HermiteSegment {
    Vec2 p0 = Vec2::Zero(), p1 = Vec2::Zero();
    Vec2 m0 = Vec2::Zero(), m1 = Vec2::Zero(); ///< Cartesian copies of the polar tangents (hot path)

    PolarTangent tangent0() const { return PolarTangent::fromVector(m0); }
    PolarTangent tangent1() const { return PolarTangent::fromVector(m1); }

    Vec2 position(double u) const;
    Vec2 derivative(double u) const;       ///< dH/du
    Vec2 secondDerivative(double u) const; ///< d2H/du2
};

/** §2: C has no inflexion, S one; anything wavier is reported as Multiple. */
enum class LoaShape { C, S, Multiple };
const char *loaShapeId(LoaShape shape); ///< "C", "S", "multiple"

constexpr int kMaxLoaSegments = 8;

/**
 * The fitted LOA-shaped curve: Hermite segments joined C1, each covering an equal share of the
 * stroke's arc length (two in the paper; more when the stroke has more detail than two follow).
 */
struct LoaCurve {
    std::array<HermiteSegment, kMaxLoaSegments> segments;
    int segmentCount = 1;
    double residualPx = 0; ///< RMS distance from the stroke samples to the curve, pixels
    LoaShape shape = LoaShape::C;
    int inflexions = 0;

    /** Position at t in [0, 1] over the whole curve (each segment covers half of t's range). */
    Vec2 position(double t) const;
    /** dC/dt. */
    Vec2 derivative(double t) const;
    Vec2 secondDerivative(double t) const;
};

struct HermiteFitOptions {
    int segments = 2;                 ///< at least this many (the paper uses two), 1..kMaxLoaSegments
    /// More segments (up to this many) while the RMS residual exceeds residualTolerance: §2 notes
    /// that fitting more curves gives the user more freedom; a drawn line is followed where it
    /// has detail that two cubics smooth away (solver.md, "Following the drawn line").
    int maxSegments = 8;
    double residualTolerancePx = 0.5;         ///< ... plus residualToleranceFraction of the length
    double residualToleranceFraction = 0.003;
    double inflexionDeadBand = 0.15;  ///< |curvature| x length below this counts as straight
};

/**
 * Fits the LOA-shaped curve of §2 to arc-length samples (prepareStroke's): end points at the
 * stroke's extremities (and, with k segments, at every (n-1)/k-th sample), tangents by least squares
 * on the squared sample-to-curve distances. The curve is linear in the tangent vectors, so the
 * minimum over (angle, length) in polar coordinates is the linear least-squares minimum: we solve
 * those normal equations exactly (no iteration, no local minima) and report polar tangents. With
 * two segments the middle tangent is shared, so the curve is C1 at the join.
 * Allocation-free; samples.size() must be at least 3.
 */
LoaCurve fitLoaCurve(std::span<const Vec2> samples, const HermiteFitOptions &options = {});

/**
 * The curve re-parametrised by normalised arc length w in [0, 1] (the LOA coordinate of §3),
 * extended linearly beyond its ends so the correspondence step always has a slope to follow.
 * Fixed-size table, no allocation.
 */
class ArcLengthCurve
{
public:
    static constexpr int kTable = 256;

    ArcLengthCurve() = default;
    explicit ArcLengthCurve(const LoaCurve &curve, bool reversed = false);

    /** x_loa(w), pixels; linear in the table (chord error well under 0.1 px for drawn strokes). */
    Vec2 position(double w) const;
    /** dx/dw: the unit tangent times the curve's length. */
    Vec2 derivative(double w) const;
    double length() const { return mLength; }
    const LoaCurve &curve() const { return mCurve; }

private:
    LoaCurve mCurve;
    double mLength = 0;
    std::array<Vec2, kTable + 1> mPoint{};   ///< x_loa at w = k / kTable
    std::array<Vec2, kTable + 1> mTangent{}; ///< unit tangent there
};

} // namespace linea
