#include "stroke/hermitefit.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

// Cubic Hermite basis h00, h10, h01, h11 and their derivatives.
Eigen::Vector4d basis(double u)
{
    const double u2 = u * u, u3 = u2 * u;
    return {2 * u3 - 3 * u2 + 1, u3 - 2 * u2 + u, -2 * u3 + 3 * u2, u3 - u2};
}
Eigen::Vector4d basisD1(double u) { return {6 * u * u - 6 * u, 3 * u * u - 4 * u + 1, -6 * u * u + 6 * u, 3 * u * u - 2 * u}; }
Eigen::Vector4d basisD2(double u) { return {12 * u - 6, 6 * u - 4, -12 * u + 6, 6 * u - 2}; }

Vec2 combine(const HermiteSegment &s, const Eigen::Vector4d &h)
{
    return h[0] * s.p0 + h[1] * s.m0 + h[2] * s.p1 + h[3] * s.m1;
}

// Which segment a global t falls in, and the local parameter there.
int locate(const LoaCurve &c, double t, double &u)
{
    const int count = std::max(c.segmentCount, 1);
    const double x = t * count;
    const int k = std::clamp(static_cast<int>(std::floor(x)), 0, count - 1);
    u = x - k;
    return k;
}

void classifyShape(LoaCurve &curve, double deadBand)
{
    // Inflexions of §2: sign changes of the signed curvature, ignoring near-straight stretches.
    constexpr int kSamples = 128;
    double length = 0;
    Vec2 prev = curve.position(0);
    for (int k = 1; k <= kSamples; ++k) {
        const Vec2 p = curve.position(double(k) / kSamples);
        length += (p - prev).norm();
        prev = p;
    }
    int lastSign = 0, changes = 0;
    for (int k = 0; k <= kSamples; ++k) {
        const double t = std::clamp(double(k) / kSamples, 1e-6, 1 - 1e-6);
        const Vec2 d1 = curve.derivative(t), d2 = curve.secondDerivative(t);
        const double speed = d1.norm();
        if (speed < 1e-12)
            continue;
        const double kappa = (d1.x() * d2.y() - d1.y() * d2.x()) / (speed * speed * speed);
        if (std::abs(kappa) * length < deadBand)
            continue;
        const int sign = kappa > 0 ? 1 : -1;
        if (lastSign != 0 && sign != lastSign)
            ++changes;
        lastSign = sign;
    }
    curve.inflexions = changes;
    curve.shape = changes == 0 ? LoaShape::C : changes == 1 ? LoaShape::S : LoaShape::Multiple;
}

} // namespace

const char *loaShapeId(LoaShape shape)
{
    switch (shape) {
    case LoaShape::C: return "C";
    case LoaShape::S: return "S";
    case LoaShape::Multiple: return "multiple";
    }
    return "C";
}

Vec2 HermiteSegment::position(double u) const { return combine(*this, basis(u)); }
Vec2 HermiteSegment::derivative(double u) const { return combine(*this, basisD1(u)); }
Vec2 HermiteSegment::secondDerivative(double u) const { return combine(*this, basisD2(u)); }

Vec2 LoaCurve::position(double t) const
{
    double u;
    const int k = locate(*this, t, u);
    return segments[k].position(u);
}

Vec2 LoaCurve::derivative(double t) const
{
    double u;
    const int k = locate(*this, t, u);
    return segments[k].derivative(u) * double(segmentCount);
}

Vec2 LoaCurve::secondDerivative(double t) const
{
    double u;
    const int k = locate(*this, t, u);
    return segments[k].secondDerivative(u) * double(segmentCount * segmentCount);
}

namespace {

/**
 * The C1 chain of `segments` Hermite curves through the samples at every (n-1)/segments-th index
 * whose shared tangents minimise the squared distance to every sample (exact linear least
 * squares: the curve is linear in its tangents). Returns the RMS residual.
 */
double fitSegments(std::span<const Vec2> samples, int segments, LoaCurve &curve)
{
    const int n = static_cast<int>(samples.size());
    curve.segmentCount = segments;
    std::array<int, kMaxLoaSegments + 1> knot{};
    for (int k = 0; k <= segments; ++k)
        knot[k] = int(std::lround(double(k) * (n - 1) / segments));
    using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLoaSegments + 1, kMaxLoaSegments + 1>;
    using Rhs = Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxLoaSegments + 1, 2>;
    const int unknowns = segments + 1;
    Matrix normal = Matrix::Zero(unknowns, unknowns);
    Rhs rhs = Rhs::Zero(unknowns, 2);
    for (int s = 0; s < segments; ++s) {
        const Vec2 a = samples[knot[s]], b = samples[knot[s + 1]];
        const int from = knot[s], to = knot[s + 1];
        for (int k = from; k <= to; ++k) {
            const double u = double(k - from) / double(std::max(to - from, 1));
            const Eigen::Vector4d h = basis(u);
            const Vec2 target = samples[k] - h[0] * a - h[2] * b; // what the tangents must explain
            normal(s, s) += h[1] * h[1];
            normal(s, s + 1) += h[1] * h[3];
            normal(s + 1, s) += h[1] * h[3];
            normal(s + 1, s + 1) += h[3] * h[3];
            rhs.row(s) += h[1] * target.transpose();
            rhs.row(s + 1) += h[3] * target.transpose();
        }
    }
    // A tiny ridge keeps degenerate inputs (all samples on the chord ends) finite.
    for (int i = 0; i < unknowns; ++i)
        normal(i, i) += 1e-9;
    const Rhs tangents = normal.ldlt().solve(rhs);
    for (int s = 0; s < segments; ++s)
        curve.segments[s] = {samples[knot[s]], samples[knot[s + 1]], Vec2(tangents.row(s).transpose()),
                             Vec2(tangents.row(s + 1).transpose())};
    double sum = 0;
    for (int s = 0; s < segments; ++s) {
        const int from = knot[s], to = knot[s + 1];
        for (int k = (s == 0 ? from : from + 1); k <= to; ++k) {
            const double u = double(k - from) / double(std::max(to - from, 1));
            sum += (curve.segments[s].position(u) - samples[k]).squaredNorm();
        }
    }
    return std::sqrt(sum / n);
}

} // namespace

LoaCurve fitLoaCurve(std::span<const Vec2> samples, const HermiteFitOptions &options)
{
    LoaCurve curve;
    const int n = static_cast<int>(samples.size());
    // Each segment needs a few samples of its own.
    const int most = std::clamp(std::min(options.maxSegments, (n - 1) / 4), 1, kMaxLoaSegments);
    int segments = std::clamp(options.segments, 1, most);
    double length = 0;
    for (int k = 1; k < n; ++k)
        length += (samples[k] - samples[k - 1]).norm();
    const double tolerance = options.residualTolerancePx + options.residualToleranceFraction * length;
    curve.residualPx = fitSegments(samples, segments, curve);
    while (curve.residualPx > tolerance && segments < most) {
        LoaCurve finer;
        ++segments;
        finer.residualPx = fitSegments(samples, segments, finer);
        curve = finer;
    }
    classifyShape(curve, options.inflexionDeadBand);
    return curve;
}

ArcLengthCurve::ArcLengthCurve(const LoaCurve &curve, bool reversed) : mCurve(curve)
{
    // Cumulative length on a fine uniform-t grid, inverted at uniform arc length.
    constexpr int kFine = 4 * kTable;
    std::array<double, kFine + 1> cumulative{};
    Vec2 prev = curve.position(0);
    for (int k = 1; k <= kFine; ++k) {
        const Vec2 p = curve.position(double(k) / kFine);
        cumulative[k] = cumulative[k - 1] + (p - prev).norm();
        prev = p;
    }
    mLength = cumulative[kFine];
    int j = 0;
    for (int k = 0; k <= kTable; ++k) {
        const double s = mLength * (reversed ? kTable - k : k) / kTable;
        j = reversed ? 0 : j;
        while (j + 1 < kFine && cumulative[j + 1] < s)
            ++j;
        const double span = cumulative[j + 1] - cumulative[j];
        const double f = span > 0 ? std::clamp((s - cumulative[j]) / span, 0.0, 1.0) : 0.0;
        const double t = std::clamp((j + f) / kFine, 0.0, 1.0);
        mPoint[k] = curve.position(t);
        Vec2 d = curve.derivative(t);
        if (d.squaredNorm() < 1e-18) // a cusp: fall back to the chord direction
            d = curve.position(std::min(t + 1e-3, 1.0)) - curve.position(std::max(t - 1e-3, 0.0));
        const double len = d.norm();
        mTangent[k] = (len > 0 ? Vec2(d / len) : Vec2(1, 0)) * (reversed ? -1.0 : 1.0);
    }
    mPoint[0] = curve.position(reversed ? 1.0 : 0.0);
    mPoint[kTable] = curve.position(reversed ? 0.0 : 1.0);
}

Vec2 ArcLengthCurve::position(double w) const
{
    if (w < 0)
        return mPoint[0] + (w * mLength) * mTangent[0];
    if (w > 1)
        return mPoint[kTable] + ((w - 1) * mLength) * mTangent[kTable];
    const double x = w * kTable;
    const int k = std::min(static_cast<int>(x), kTable - 1);
    const double f = x - k;
    return mPoint[k] + f * (mPoint[k + 1] - mPoint[k]);
}

Vec2 ArcLengthCurve::derivative(double w) const
{
    const double x = std::clamp(w, 0.0, 1.0) * kTable;
    const int k = std::min(static_cast<int>(x), kTable - 1);
    const double f = x - k;
    return mLength * ((1 - f) * mTangent[k] + f * mTangent[k + 1]);
}

} // namespace linea
