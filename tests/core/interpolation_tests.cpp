#include "anim/interpolation.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace linea;

namespace {
Quat randomQuat(std::mt19937 &rng)
{
    std::normal_distribution<double> n;
    return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}
double angleBetween(const Quat &a, const Quat &b)
{
    return a.angularDistance(b);
}
} // namespace

TEST_CASE("rotationExp inverts rotationLog and takes the shorter arc")
{
    std::mt19937 rng(7);
    for (int i = 0; i < 200; ++i) {
        const Quat q = randomQuat(rng);
        const Vec3 v = rotationLog(q);
        CHECK(v.norm() <= M_PI + 1e-12);
        CHECK(angleBetween(rotationExp(v), q) < 1e-12);
        CHECK((rotationLog(Quat(-q.w(), -q.x(), -q.y(), -q.z())) - v).norm() < 1e-12);
    }
    CHECK(rotationLog(Quat::Identity()).norm() == 0.0);
    const Quat tiny = rotationExp(Vec3(1e-14, 0, 0));
    CHECK(std::abs(tiny.norm() - 1) < 1e-15);
}

TEST_CASE("inverseRightJacobian maps body angular velocity to the rate of the rotation vector")
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 100; ++i) {
        Vec3 v(u(rng), u(rng), u(rng));
        v *= (i % 10 == 0 ? 1e-6 : (0.2 + 2.8 * std::abs(u(rng)))) / v.norm();
        const Vec3 dv = Vec3(u(rng), u(rng), u(rng)) * 1e-6;
        // Body angular velocity: Exp(v)^-1 Exp(v + dv) = Exp(w).
        const Vec3 w = rotationLog(rotationExp(v).conjugate() * rotationExp(v + dv));
        CHECK((inverseRightJacobian(v) * w - dv).norm() < 1e-3 * dv.norm());
    }
}

TEST_CASE("a Hermite segment starts at 0, ends at delta, with the asked velocities")
{
    const Vec3 delta(1, -2, 0.5), v0(0.1, 0.2, 0.3), v1(-0.3, 0, 1);
    const double h = 4;
    const CubicSegment s = hermiteSegment(delta, v0, v1, h);
    CHECK(s.evaluate(0).norm() == 0.0);
    CHECK((s.evaluate(1) - delta).norm() < 1e-12);
    CHECK((s.derivative(0) / h - v0).norm() < 1e-12);
    CHECK((s.derivative(1) / h - v1).norm() < 1e-12);
    const CubicSegment l = linearSegment(delta);
    CHECK((l.evaluate(0.25) - 0.25 * delta).norm() < 1e-12);
}

TEST_CASE("alignedTo puts a quaternion in its reference's hemisphere")
{
    const Quat a(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
    const Quat minusA(-a.w(), -a.x(), -a.y(), -a.z());
    CHECK(alignedTo(minusA, a).coeffs() == a.coeffs());
    CHECK(alignedTo(a, a).coeffs() == a.coeffs());
}
