#include "stroke/hermitefit.h"
#include "stroke/strokeprep.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace linea;

TEST_CASE("a stroke with one point is refused with a message the user can act on", "[solver]")
{
    const std::vector<Vec2> one{{10, 10}};
    const auto r = prepareStroke(one);
    REQUIRE_FALSE(r.ok());
    CHECK(r.message() == "stroke has 1 point; draw a longer line");
}

TEST_CASE("duplicate points, tiny strokes and non-finite coordinates are refused", "[solver]")
{
    CHECK_FALSE(prepareStroke(std::vector<Vec2>{{5, 5}, {5, 5}, {5, 5}}).ok());
    CHECK_FALSE(prepareStroke(std::vector<Vec2>{{5, 5}, {6, 6}}).ok()); // 1.4 px
    const auto nan = prepareStroke(std::vector<Vec2>{{0, 0}, {std::numeric_limits<double>::quiet_NaN(), 3}, {100, 0}});
    REQUIRE_FALSE(nan.ok());
    CHECK(nan.message().find("not a finite number") != std::string::npos);
    CHECK_FALSE(prepareStroke(std::vector<Vec2>{}).ok());
}

TEST_CASE("preparation resamples by arc length and keeps the extremities", "[solver]")
{
    std::vector<Vec2> pts;
    for (int i = 0; i <= 10; ++i) // uneven spacing, with jitter duplicates
        pts.push_back({i * i * 3.0, 0});
    pts.insert(pts.begin() + 3, pts[3]);
    const auto r = prepareStroke(pts);
    REQUIRE(r.ok());
    CHECK(r->samples.size() == 65);
    CHECK(r->samples.front().x() == Approx(0));
    CHECK(r->samples.back().x() == Approx(300));
    CHECK(r->length == Approx(300));
    for (size_t i = 1; i < r->samples.size(); ++i)
        CHECK((r->samples[i] - r->samples[i - 1]).norm() == Approx(300.0 / 64).epsilon(1e-6));
}

TEST_CASE("a 100000-point looping stroke is downsampled and stays finite", "[solver]")
{
    std::vector<Vec2> pts;
    for (int i = 0; i < 100000; ++i) {
        const double t = i / 100000.0 * 6 * M_PI;
        pts.push_back({400 + 200 * std::cos(t) + 0.3 * std::sin(i * 7.0), 300 + 200 * std::sin(t)});
    }
    const auto r = prepareStroke(pts);
    REQUIRE(r.ok());
    CHECK(r->keptPoints <= 4096);
    const LoaCurve c = fitLoaCurve(r->samples);
    CHECK(std::isfinite(c.residualPx));
    for (double t = 0; t <= 1.0; t += 0.05)
        CHECK(c.position(t).allFinite());
}
