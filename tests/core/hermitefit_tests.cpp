#include "stroke/hermitefit.h"
#include "stroke/strokeprep.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace linea;

namespace {
std::vector<Vec2> sampled(std::vector<Vec2> pts)
{
    return prepareStroke(pts).value().samples;
}
} // namespace

TEST_CASE("a circular arc fits a C-shaped curve with its end points at the stroke's ends", "[solver]")
{
    std::vector<Vec2> arc;
    for (int i = 0; i <= 100; ++i) {
        const double a = M_PI * (0.2 + 0.6 * i / 100.0);
        arc.push_back({500 + 300 * std::cos(a), 500 - 300 * std::sin(a)});
    }
    const auto s = sampled(arc);
    const LoaCurve c = fitLoaCurve(s);
    CHECK(c.segmentCount == 2);
    CHECK((c.position(0) - s.front()).norm() < 1e-9);
    CHECK((c.position(1) - s.back()).norm() < 1e-9);
    CHECK(c.residualPx < 0.5);
    CHECK(c.shape == LoaShape::C);
    CHECK(c.inflexions == 0);
    // The tangents are reported in polar form, pointing along the drawing direction.
    const PolarTangent t0 = c.segments[0].tangent0();
    CHECK(t0.length > 0);
    CHECK(std::cos(t0.angle) * (s[1] - s[0]).x() + std::sin(t0.angle) * (s[1] - s[0]).y() > 0);
}

TEST_CASE("a sine period fits an S-shaped curve with one inflexion", "[solver]")
{
    std::vector<Vec2> wave;
    for (int i = 0; i <= 200; ++i) {
        const double t = i / 200.0;
        wave.push_back({300 + 80 * std::sin(2 * M_PI * t), 100 + 500 * t});
    }
    const LoaCurve c = fitLoaCurve(sampled(wave));
    CHECK(c.shape == LoaShape::S);
    CHECK(c.inflexions == 1);
    CHECK(c.residualPx < 6);
}

TEST_CASE("a single segment fit is the least-squares minimum over its tangents", "[solver]")
{
    std::vector<Vec2> arc;
    for (int i = 0; i <= 50; ++i) {
        const double a = M_PI * i / 50.0;
        arc.push_back({200 - 100 * std::cos(a), 300 - 100 * std::sin(a)});
    }
    const auto s = sampled(arc);
    HermiteFitOptions one;
    one.segments = 1;
    one.maxSegments = 1;
    const LoaCurve c = fitLoaCurve(s, one);
    REQUIRE(c.segmentCount == 1);
    auto cost = [&](const HermiteSegment &seg) {
        double sum = 0;
        for (size_t k = 0; k < s.size(); ++k)
            sum += (seg.position(double(k) / (s.size() - 1)) - s[k]).squaredNorm();
        return sum;
    };
    const double best = cost(c.segments[0]);
    for (int d = 0; d < 4; ++d) { // perturbing any polar coordinate makes it worse
        HermiteSegment seg = c.segments[0];
        PolarTangent t = d < 2 ? seg.tangent0() : seg.tangent1();
        (d % 2 ? t.length : t.angle) += d % 2 ? 5.0 : 0.02;
        (d < 2 ? seg.m0 : seg.m1) = t.vector();
        CHECK(cost(seg) > best);
    }
}

TEST_CASE("the arc-length curve spaces w uniformly along the fitted curve", "[solver]")
{
    std::vector<Vec2> line{{0, 0}, {100, 0}, {400, 0}};
    const ArcLengthCurve c(fitLoaCurve(sampled(line)));
    CHECK(c.length() == Approx(400).epsilon(1e-3));
    CHECK(c.position(0.5).x() == Approx(200).margin(0.5));
    CHECK(c.derivative(0.3).x() == Approx(400).epsilon(1e-3));
    CHECK(c.position(1.1).x() == Approx(440).margin(0.5)); // linear extension past the end
}
