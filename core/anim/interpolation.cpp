#include "anim/interpolation.h"

#include <cmath>

namespace linea {

namespace {
bool isCurved(Interpolation mode)
{
    return mode != Interpolation::Linear && mode != Interpolation::Step;
}

bool slowAtStart(Interpolation mode)
{
    return mode == Interpolation::EaseIn || mode == Interpolation::EaseInOut;
}

bool slowAtEnd(Interpolation mode)
{
    return mode == Interpolation::EaseOut || mode == Interpolation::EaseInOut;
}

Mat3 skew(const Vec3 &v)
{
    Mat3 m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}
} // namespace

Vec3 rotationLog(const Quat &q)
{
    const Quat p = q.w() < 0 ? Quat(-q.w(), -q.x(), -q.y(), -q.z()) : q;
    const Vec3 xyz = p.vec();
    const double s = xyz.norm();
    if (s < 1e-12)
        return 2.0 * xyz / std::max(p.w(), 1e-300); // first order: angle ~ 2 s / w
    const double angle = 2.0 * std::atan2(s, p.w());
    return xyz * (angle / s);
}

Quat rotationExp(const Vec3 &v)
{
    const double angle = v.norm();
    if (angle < 1e-12)
        return Quat(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
    const double s = std::sin(0.5 * angle) / angle;
    return Quat(std::cos(0.5 * angle), s * v.x(), s * v.y(), s * v.z());
}

Mat3 inverseRightJacobian(const Vec3 &v)
{
    const double theta = v.norm();
    const Mat3 k = skew(v);
    // (1/θ² − (1 + cos θ) / (2 θ sin θ)) → 1/12 as θ → 0 and → 1/π² as θ → π.
    double c;
    if (theta < 1e-4)
        c = 1.0 / 12.0 + theta * theta / 720.0;
    else if (M_PI - theta < 1e-6)
        c = 1.0 / (theta * theta);
    else
        c = 1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
    return Mat3::Identity() + 0.5 * k + c * k * k;
}

CubicSegment hermiteSegment(const Vec3 &delta, const Vec3 &startVelocity, const Vec3 &endVelocity,
                            double duration)
{
    // Hermite basis in power form: h10 = u³ − 2u² + u, h01 = −2u³ + 3u², h11 = u³ − u².
    const Vec3 m0 = startVelocity * duration;
    const Vec3 m1 = endVelocity * duration;
    return {m0, 3.0 * delta - 2.0 * m0 - m1, m0 + m1 - 2.0 * delta};
}

KeyTangent keyTangent(const std::optional<KeySide> &before, const std::optional<KeySide> &after)
{
    if ((before && slowAtEnd(before->mode)) || (after && slowAtStart(after->mode)))
        return {};
    if (before && after && isCurved(before->mode) && isCurved(after->mode))
        return {(before->delta + after->delta) / (before->frames + after->frames), false};
    if (before && before->mode == Interpolation::Linear)
        return {before->delta / before->frames, false};
    if (after && after->mode == Interpolation::Linear)
        return {after->delta / after->frames, false};
    return {Vec3::Zero(), true};
}

CubicSegment segmentFor(Interpolation mode, const Vec3 &delta, const KeyTangent &start, const KeyTangent &end,
                        double frames)
{
    const Vec3 natural = 2.0 * delta / frames;
    switch (mode) {
    case Interpolation::Step:
        return {};
    case Interpolation::Linear:
        return linearSegment(delta);
    case Interpolation::Smooth:
        return hermiteSegment(delta, start.velocity, end.velocity, frames);
    case Interpolation::EaseIn:
        return hermiteSegment(delta, Vec3::Zero(), end.free ? natural : end.velocity, frames);
    case Interpolation::EaseOut:
        return hermiteSegment(delta, start.free ? natural : start.velocity, Vec3::Zero(), frames);
    case Interpolation::EaseInOut:
        break;
    }
    return hermiteSegment(delta, Vec3::Zero(), Vec3::Zero(), frames);
}

} // namespace linea
