#include "solve/correspondence.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace linea {

namespace {

constexpr int kMaxBones = 64;
constexpr int kMaxUnknowns = 2 * kMaxBones;
constexpr int kMaxSub = 16; // sub-samples a bone (n + 1)

/** Symmetric tridiagonal normal equations: diag, upper off-diagonal, gradient. */
struct Tridiagonal {
    std::array<double, kMaxUnknowns> diag{}, off{}, grad{};
    void clear(int size)
    {
        std::fill_n(diag.begin(), size, 0.0);
        std::fill_n(off.begin(), size, 0.0);
        std::fill_n(grad.begin(), size, 0.0);
    }
};

// E_x and E_kappa of one bone (appendix, problem (2)); adds its rows to the normal equations.
double boneTerms(const CorrespondenceOptions &o, const ArcLengthCurve &curve, const WarpBone &bone,
                 double w0, double w1, int index, double lineLength, Tridiagonal *normal)
{
    const int n = std::min(static_cast<int>(bone.samples.size()) - 1, kMaxSub - 1);
    if (n < 1)
        return 0;
    const double invLength = 1.0 / curve.length();
    std::array<Vec2, kMaxSub> x, d;
    std::array<double, kMaxSub> t;
    double energy = 0;
    const double cx = std::sqrt(o.positionWeight / (n + 1));
    for (int j = 0; j <= n; ++j) {
        t[j] = double(j) / n;
        const double w = w0 + t[j] * (w1 - w0);
        x[j] = curve.position(w) * invLength;
        d[j] = curve.derivative(w) * invLength;
        const Vec2 r = cx * (bone.samples[j] - x[j]);
        energy += r.squaredNorm();
        if (normal) {
            const Vec2 j0 = -cx * (1 - t[j]) * d[j], j1 = -cx * t[j] * d[j];
            normal->diag[2 * index] += j0.squaredNorm();
            normal->diag[2 * index + 1] += j1.squaredNorm();
            normal->off[2 * index] += j0.dot(j1);
            normal->grad[2 * index] += j0.dot(r);
            normal->grad[2 * index + 1] += j1.dot(r);
        }
    }
    if (o.lengthWeight > 0) {
        // E_L: the span covers the bone's projected length (samples are over the stroke length).
        double length = 0;
        for (int j = 0; j < n; ++j)
            length += (bone.samples[j + 1] - bone.samples[j]).norm();
        const double c = o.lengthWeight;
        const double r = (w1 - w0) - length / lineLength;
        energy += c * r * r;
        if (normal) {
            normal->diag[2 * index] += c;
            normal->diag[2 * index + 1] += c;
            normal->off[2 * index] -= c;
            normal->grad[2 * index] -= c * r;
            normal->grad[2 * index + 1] += c * r;
        }
    }
    if (o.curvatureWeight <= 0 || n < 2)
        return energy;
    // E_kappa: second difference over ds_j^2 with ds_j = ds_i / n (appendix).
    const double dsj = std::max(bone.ds, 1e-3) / n;
    const double ck = std::sqrt(o.curvatureWeight / (n + 1)) / (dsj * dsj);
    for (int j = 1; j < n; ++j) {
        const Vec2 r = ck * (x[j + 1] - 2 * x[j] + x[j - 1]);
        energy += r.squaredNorm();
        if (normal) {
            const Vec2 j0 = ck * ((1 - t[j + 1]) * d[j + 1] - 2 * (1 - t[j]) * d[j] + (1 - t[j - 1]) * d[j - 1]);
            const Vec2 j1 = ck * (t[j + 1] * d[j + 1] - 2 * t[j] * d[j] + t[j - 1] * d[j - 1]);
            normal->diag[2 * index] += j0.squaredNorm();
            normal->diag[2 * index + 1] += j1.squaredNorm();
            normal->off[2 * index] += j0.dot(j1);
            normal->grad[2 * index] += j0.dot(r);
            normal->grad[2 * index + 1] += j1.dot(r);
        }
    }
    return energy;
}

// E_C: consecutive bones meet, and the stroke's ends are the line's ends.
double connectivityTerms(const CorrespondenceOptions &o, int bones, std::span<const double> warp,
                         Tridiagonal *normal)
{
    if ((o.connectivityWeight <= 0 && o.endWeight <= 0) || bones == 0)
        return 0;
    const double c2 = o.connectivityWeight;
    const double ce = o.endWeight < 0 ? c2 : o.endWeight;
    double energy = 0;
    auto link = [&](int a, int b, double target) { // residual w_b - w_a - target, a = -1: fixed 0
        const double wa = a >= 0 ? warp[a] : 0.0;
        const double r = warp[b] - wa - target;
        const double c = a >= 0 ? c2 : ce;
        energy += c * r * r;
        if (!normal)
            return;
        normal->diag[b] += c;
        normal->grad[b] += c * r;
        if (a >= 0) {
            normal->diag[a] += c;
            normal->grad[a] -= c * r;
            normal->off[a] -= c; // a = b - 1 by construction
        }
    };
    link(-1, 0, 0.0);
    for (int i = 1; i < bones; ++i)
        link(2 * i - 1, 2 * i, 0.0);
    // w_m^1 = 1, written as a residual on the last unknown alone.
    const int last = 2 * bones - 1;
    const double r = warp[last] - 1.0;
    energy += ce * r * r;
    if (normal) {
        normal->diag[last] += ce;
        normal->grad[last] += ce * r;
    }
    return energy;
}

double evaluate(const CorrespondenceOptions &o, const ArcLengthCurve &curve, std::span<const WarpBone> bones,
                std::span<const double> warp, Tridiagonal *normal)
{
    const int m = std::min(static_cast<int>(bones.size()), kMaxBones);
    if (normal)
        normal->clear(2 * m);
    // E_L's spans: each bone's share of the line's projected length (relativeLength), or its
    // length over the stroke's.
    double lineLength = 1.0;
    if (o.relativeLength) {
        lineLength = 0;
        for (int i = 0; i < m; ++i)
            for (size_t j = 0; j + 1 < bones[i].samples.size(); ++j)
                lineLength += (bones[i].samples[j + 1] - bones[i].samples[j]).norm();
        lineLength = std::max(lineLength, 1e-12);
    }
    double energy = 0;
    for (int i = 0; i < m; ++i)
        energy += boneTerms(o, curve, bones[i], warp[2 * i], warp[2 * i + 1], i, lineLength, normal);
    return energy + connectivityTerms(o, m, warp, normal);
}

// Thomas algorithm on (N + mu diag N) step = -grad.
void solveTridiagonal(const Tridiagonal &t, int size, double mu, std::span<double> step)
{
    std::array<double, kMaxUnknowns> c{}, d{};
    for (int i = 0; i < size; ++i) {
        const double a = t.diag[i] * (1 + mu) + 1e-12;
        const double lower = i > 0 ? t.off[i - 1] : 0.0;
        const double denom = a - (i > 0 ? lower * c[i - 1] : 0.0);
        c[i] = i + 1 < size ? t.off[i] / denom : 0.0;
        d[i] = (-t.grad[i] - (i > 0 ? lower * d[i - 1] : 0.0)) / denom;
    }
    for (int i = size - 1; i >= 0; --i)
        step[i] = d[i] - (i + 1 < size ? c[i] * step[i + 1] : 0.0);
}

// Pool-adjacent-violators: the closest non-decreasing sequence (least squares). Bones keep their
// order along the stroke and do not fold back; gaps (jumps, §3) stay allowed.
void makeMonotone(std::span<double> w)
{
    std::array<double, kMaxUnknowns> value{};
    std::array<int, kMaxUnknowns> count{};
    int blocks = 0;
    for (double x : w) {
        value[blocks] = x;
        count[blocks] = 1;
        ++blocks;
        while (blocks > 1 && value[blocks - 2] > value[blocks - 1]) {
            const int n = count[blocks - 2] + count[blocks - 1];
            value[blocks - 2] = (value[blocks - 2] * count[blocks - 2] + value[blocks - 1] * count[blocks - 1]) / n;
            count[blocks - 2] = n;
            --blocks;
        }
    }
    int i = 0;
    for (int b = 0; b < blocks; ++b)
        for (int k = 0; k < count[b]; ++k)
            w[i++] = value[b];
}

} // namespace

double correspondenceEnergy(const CorrespondenceOptions &options, const ArcLengthCurve &curve,
                            std::span<const WarpBone> bones, std::span<const double> warp)
{
    return evaluate(options, curve, bones, warp, nullptr);
}

double solveCorrespondence(const CorrespondenceOptions &options, const ArcLengthCurve &curve,
                           std::span<const WarpBone> bones, std::span<double> warp, int iterations)
{
    const int m = std::min(static_cast<int>(bones.size()), kMaxBones);
    const int size = 2 * m;
    // The trial's normal equations are built while it is evaluated: an accepted trial needs no
    // second evaluation (the curve look-ups dominate the cost).
    std::array<Tridiagonal, 2> normals;
    int current = 0;
    std::array<double, kMaxUnknowns> step{}, trial{};
    double energy = evaluate(options, curve, bones, warp, &normals[current]);
    double mu = 1e-4;
    for (int it = 0; it < iterations; ++it) {
        bool accepted = false;
        for (int attempt = 0; attempt < 6 && !accepted; ++attempt) {
            solveTridiagonal(normals[current], size, mu, step);
            for (int i = 0; i < size; ++i)
                trial[i] = std::clamp(warp[i] + step[i], 0.0, 1.0);
            makeMonotone(std::span<double>(trial.data(), size));
            Tridiagonal *next = it + 1 < iterations ? &normals[1 - current] : nullptr;
            const double e = evaluate(options, curve, bones, std::span<const double>(trial.data(), size), next);
            if (std::isfinite(e) && e <= energy) {
                std::copy_n(trial.begin(), size, warp.begin());
                energy = e;
                mu = std::max(mu * 0.3, 1e-8);
                accepted = true;
                current = 1 - current;
            } else {
                mu *= 10;
            }
        }
        if (!accepted)
            break;
    }
    return energy;
}

} // namespace linea
