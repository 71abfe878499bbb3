#include "io/euler.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace linea;

namespace {
Mat3 rx(double a)
{
    return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
}
Mat3 ry(double a)
{
    return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix();
}
Mat3 rz(double a)
{
    return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
}
} // namespace

TEST_CASE("ZXY Euler angles compose as Rz * Rx * Ry")
{
    const Vec3 zxy(0.3, -0.7, 1.1);
    const Mat3 expected = rz(0.3) * rx(-0.7) * ry(1.1);
    CHECK((quatFromEulerZXY(zxy).toRotationMatrix() - expected).norm() < 1e-12);
    CHECK((eulerZXYFromQuat(quatFromEulerZXY(zxy)) - zxy).norm() < 1e-12);
}

TEST_CASE("ZXY extraction reproduces any rotation, including gimbal lock")
{
    std::mt19937 rng(3);
    std::normal_distribution<double> n;
    for (int i = 0; i < 500; ++i) {
        const Quat q = Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
        CHECK(quatFromEulerZXY(eulerZXYFromQuat(q)).angularDistance(q) < 1e-9);
        const Vec3 prev(n(rng) * 5, n(rng) * 5, n(rng) * 5);
        CHECK(quatFromEulerZXY(eulerZXYNearest(q, prev)).angularDistance(q) < 1e-9);
    }
    for (double x : {M_PI / 2, -M_PI / 2}) {
        const Quat q = quatFromEulerZXY(Vec3(0.4, x, -0.9));
        CHECK(quatFromEulerZXY(eulerZXYFromQuat(q)).angularDistance(q) < 1e-9);
        const Vec3 near = eulerZXYNearest(q, Vec3(0.4, x, -0.9));
        CHECK(quatFromEulerZXY(near).angularDistance(q) < 1e-9);
        CHECK(std::abs(near[2] + 0.9) < 1e-9); // keeps the previous y at the lock
    }
}

TEST_CASE("Euler angles stay continuous through 180 degrees and several turns")
{
    // Spin about Y by 3 full turns with some tilt: consecutive frames must never jump.
    Vec3 prev = Vec3::Zero();
    double maxStep = 0;
    for (int f = 0; f <= 1080; ++f) {
        const double a = f * M_PI / 180;
        const Quat q =
            Quat(Eigen::AngleAxisd(a, Vec3::UnitY())) * Quat(Eigen::AngleAxisd(0.2, Vec3::UnitX()));
        const Vec3 e = eulerZXYNearest(q, prev);
        if (f > 0)
            maxStep = std::max(maxStep, (e - prev).cwiseAbs().maxCoeff());
        CHECK(quatFromEulerZXY(e).angularDistance(q) < 1e-9);
        prev = e;
    }
    CHECK(maxStep < 0.05);
    CHECK(std::abs(prev[2]) > 5 * M_PI); // unwrapped past ±180° rather than wrapped back
    // The plain extraction does jump, so the check above can fail.
    const Vec3 before = eulerZXYFromQuat(Quat(Eigen::AngleAxisd(179.5 * M_PI / 180, Vec3::UnitY())));
    const Vec3 after = eulerZXYFromQuat(Quat(Eigen::AngleAxisd(180.5 * M_PI / 180, Vec3::UnitY())));
    CHECK((before - after).cwiseAbs().maxCoeff() > 1);
}
