#include "io/euler.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace linea;

namespace {
constexpr double kRad = M_PI / 180;

Mat3 rx(double a)
{
    return Eigen::AngleAxisd(a * kRad, Vec3::UnitX()).toRotationMatrix();
}
Mat3 ry(double a)
{
    return Eigen::AngleAxisd(a * kRad, Vec3::UnitY()).toRotationMatrix();
}
Mat3 rz(double a)
{
    return Eigen::AngleAxisd(a * kRad, Vec3::UnitZ()).toRotationMatrix();
}
} // namespace

TEST_CASE("XYZ Euler angles compose as Rz * Ry * Rx, Maya's default order")
{
    const Vec3 xyz(17, -40, 63);
    const Mat3 expected = rz(63) * ry(-40) * rx(17);
    CHECK((quatFromEulerXYZDegrees(xyz).toRotationMatrix() - expected).norm() < 1e-12);
    CHECK((eulerXYZDegrees(quatFromEulerXYZDegrees(xyz), xyz) - xyz).norm() < 1e-9);
}

TEST_CASE("XYZ extraction reproduces any rotation, including gimbal lock")
{
    std::mt19937 rng(3);
    std::normal_distribution<double> n;
    for (int i = 0; i < 500; ++i) {
        const Quat q = Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
        const Vec3 prev(n(rng) * 300, n(rng) * 300, n(rng) * 300);
        CHECK(quatFromEulerXYZDegrees(eulerXYZDegrees(q, prev)).angularDistance(q) < 1e-9);
    }
    for (double y : {90.0, -90.0})
        for (double x : {0.0, 25.0, -110.0}) {
            const Quat q = quatFromEulerXYZDegrees(Vec3(x, y, -50));
            const Vec3 near = eulerXYZDegrees(q, Vec3(x, y, 10));
            CHECK(quatFromEulerXYZDegrees(near).angularDistance(q) < 1e-9);
            CHECK(std::abs(near.x() - x) < 1e-9); // keeps the previous x at the lock
        }
}

TEST_CASE("Euler angles stay continuous through 180 degrees and several turns")
{
    // Spin about Y by 3 full turns with some tilt: consecutive frames must never jump.
    Vec3 prev = Vec3::Zero();
    double maxStep = 0;
    for (int f = 0; f <= 1080; ++f) {
        const Quat q = Quat(Eigen::AngleAxisd(f * kRad, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(0.2, Vec3::UnitX()));
        const Vec3 e = eulerXYZDegrees(q, prev);
        if (f > 0)
            maxStep = std::max(maxStep, (e - prev).cwiseAbs().maxCoeff());
        CHECK(quatFromEulerXYZDegrees(e).angularDistance(q) < 1e-9);
        prev = e;
    }
    CHECK(maxStep < 3);
    CHECK(std::abs(prev.z()) > 900); // unwrapped past ±180° rather than wrapped back
    // Extraction without the previous angles does jump, so the check above can fail.
    const Vec3 before = eulerXYZDegrees(Quat(Eigen::AngleAxisd(179.5 * kRad, Vec3::UnitZ())));
    const Vec3 after = eulerXYZDegrees(Quat(Eigen::AngleAxisd(180.5 * kRad, Vec3::UnitZ())));
    CHECK((before - after).cwiseAbs().maxCoeff() > 1);
}
