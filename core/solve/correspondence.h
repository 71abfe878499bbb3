#pragma once
// solve/: the line-of-action solver: correspondence (§3), pose problem (1), body-line choice (§4)
// and the replay of a keyframe's stroke history.

#include "math/types.h"
#include "stroke/hermitefit.h"

#include <span>

namespace linea {

/**
 * Weights of problem (2), the piecewise warp between body-line and LOA coordinates (§3, appendix).
 * Pixel distances are divided by the stroke's length, so the weights are scale-free.
 */
struct CorrespondenceOptions {
    double positionWeight = 0.15;      ///< lambda^x: closest point on the line (solver.md: why small)
    double curvatureWeight = 0.0;      ///< lambda^kappa: rigid bones avoid covering high curvature (solver.md: off)
    double connectivityWeight = 2.0;   ///< lambda^C: consecutive bones meet; line ends meet the stroke's ends
    /// lambda^L: a rigid bone covers as much of the stroke as its own projected length (the
    /// rigidity §3 assumes), so a stroke as long as the body maps in proportion to arc length.
    double lengthWeight = 5.0;
    /// E_L's target span is the bone's share of the line's projected length (a stroke shorter or
    /// longer than the body spreads the difference over every bone) instead of its length over
    /// the stroke's.
    bool relativeLength = true;
    double endWeight = 2.0;            ///< weight of w_1^0 = 0 and w_m^1 = 1; < 0: connectivityWeight
    int iterations = 2;                ///< Gauss-Newton steps between two steps of problem (1), warm-started
    int initialIterations = 8;         ///< steps before the first step of problem (1)
    /** Closest point only (the "first idea" of §3 that Fig. 4 shows failing): no E_kappa, no E_C. */
    static CorrespondenceOptions closestPointOnly()
    {
        CorrespondenceOptions o;
        o.curvatureWeight = 0;
        o.connectivityWeight = 0;
        o.lengthWeight = 0;
        o.endWeight = 0;
        return o;
    }
};

/** One bone of the body line as the warp sees it. */
struct WarpBone {
    std::span<const Vec2> samples; ///< its n+1 projected sub-samples, divided by the stroke length
    double ds = 0;                 ///< its share of the body-line coordinate s (in-plane length fraction)
};

/**
 * Improves the warp W = {[w_i^0, w_i^1]} in place by `iterations` damped Gauss-Newton steps of
 * problem (2): E_x (sample to x_loa(w_ij)), E_kappa (second differences of x_loa along the bone
 * over ds_j^2) and E_C ((w_{i+1}^0 - w_i^1)^2, plus w_1^0 = 0 and w_m^1 = 1: the stroke's ends
 * are the body line's ends). The normal matrix is tridiagonal in the order w_1^0, w_1^1, w_2^0...,
 * so a step costs O(bones). Coordinates are kept in [0, 1] and non-decreasing along the line
 * (bones never fold back; gaps between them, the jumps of §3, are allowed). `warp` holds 2 values a bone.
 * Returns the final energy (2). No allocation.
 */
double solveCorrespondence(const CorrespondenceOptions &options, const ArcLengthCurve &curve,
                           std::span<const WarpBone> bones, std::span<double> warp, int iterations);

/** Energy (2) of a warp, for tests and the trace. */
double correspondenceEnergy(const CorrespondenceOptions &options, const ArcLengthCurve &curve,
                            std::span<const WarpBone> bones, std::span<const double> warp);

} // namespace linea
