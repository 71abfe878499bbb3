// The floor grid built on the CPU (canvas/floorgrid.h): what the canvas draws under the character.
#include <catch2/catch.hpp>

#include "view/floorgrid.h"

#include <cmath>

using namespace linea;

namespace {
Camera cameraAt(const Vec3 &eye)
{
    Camera c;
    c.eye = eye;
    c.target = Vec3(0, 0.9, 0);
    return c;
}

float maxAlpha(const std::vector<OverlayVertex> &v)
{
    float a = 0;
    for (const OverlayVertex &p : v)
        a = std::max(a, p.a);
    return a;
}
} // namespace

TEST_CASE("the floor grid seen from above is finite, faint and fades away from the target")
{
    const Viewport vp{1600, 1000};
    FloorGridStyle style;
    style.centre = Vec2(0, 0);
    const std::vector<OverlayVertex> grid = floorGridVertices(cameraAt(Vec3(1.5, 1.6, 4.0)), vp, style);
    REQUIRE(grid.size() > 600);
    REQUIRE(grid.size() % 6 == 0); // two triangles a segment
    double nearAlpha = 0, farAlpha = 0;
    int nearCount = 0, farCount = 0;
    const Projector projector(cameraAt(Vec3(1.5, 1.6, 4.0)), vp);
    const Vec2 centre = projector.project(Vec3(0, 0, 0));
    for (const OverlayVertex &p : grid) {
        REQUIRE(std::isfinite(p.x));
        REQUIRE(std::isfinite(p.y));
        REQUIRE(p.a >= 0.0f);
        REQUIRE(p.a <= 0.5f);
        const double d = (Vec2(p.x, p.y) - centre).norm();
        if (d < 150)
            nearAlpha += p.a, ++nearCount;
        if (d > 700)
            farAlpha += p.a, ++farCount;
    }
    REQUIRE(nearCount > 0);
    REQUIRE(farCount > 0);
    CHECK(nearAlpha / nearCount > 2.0 * farAlpha / farCount);
    CHECK(maxAlpha(grid) == Approx(0.5f).margin(0.05f)); // the major lines near the target
}

TEST_CASE("the floor grid vanishes from below and is clipped at the near plane")
{
    const Viewport vp{800, 600};
    FloorGridStyle style;
    CHECK(floorGridVertices(cameraAt(Vec3(0, -0.5, 4)), vp, style).empty());
    // Eye just above the floor inside the grid: lines run under the camera and must be cut at
    // the near plane, not projected from behind it (which would fling them across the screen).
    const std::vector<OverlayVertex> grazing = floorGridVertices(cameraAt(Vec3(0, 0.05, 1)), vp, style);
    REQUIRE_FALSE(grazing.empty());
    for (const OverlayVertex &p : grazing) {
        REQUIRE(std::isfinite(p.x));
        REQUIRE(std::abs(p.y) < 1e6);
    }
}

TEST_CASE("a faded segment is one quad whose opacity runs from end to end")
{
    std::vector<OverlayVertex> out;
    appendFadedSegment(out, Vec2(0, 0), Vec2(10, 0), 0.2f, 0.8f, 2.0, Rgba{1, 1, 1, 1});
    REQUIRE(out.size() == 6);
    for (const OverlayVertex &v : out) {
        CHECK(v.a == Approx(v.x < 5 ? 0.2f : 0.8f));
        // Half width 1 + half a pixel: where the shader's coverage, clamp(1 - |edge| + 0.5),
        // reaches zero, so the quad holds every pixel the line touches and no more.
        CHECK(std::abs(v.y) == Approx(1.5));
        CHECK(std::abs(v.edge) == Approx(1.5));
        CHECK(v.halfWidth == Approx(1.0));
    }
    appendFadedSegment(out, Vec2(3, 3), Vec2(3, 3), 1, 1, 1, Rgba{});
    CHECK(out.size() == 6); // degenerate: nothing
}
