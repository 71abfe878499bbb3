// The orbit camera's math, without a window.
#include <catch2/catch.hpp>

#include "view/orbitcamera.h"

using namespace linea;

namespace {

OrbitCamera at(ViewPreset preset)
{
    OrbitCamera c;
    c.target = Vec3(0.2, 0.9, -0.1);
    c.distance = 3.0;
    c.setPreset(preset);
    return c;
}

void requireNear(const Vec3 &a, const Vec3 &b, double tolerance)
{
    INFO("got " << a.transpose() << ", expected " << b.transpose());
    REQUIRE((a - b).norm() < tolerance);
}

} // namespace

TEST_CASE("view presets put the eye in front, at the side, behind and above the character")
{
    const Vec3 t(0.2, 0.9, -0.1);
    requireNear(at(ViewPreset::Front).eye(), t + Vec3(0, 0, 3), 1e-9);
    requireNear(at(ViewPreset::Side).eye(), t + Vec3(3, 0, 0), 1e-9);
    requireNear(at(ViewPreset::Back).eye(), t + Vec3(0, 0, -3), 1e-9);
    requireNear(at(ViewPreset::Top).eye(), t + Vec3(0, 3, 0), 0.03);
    const Vec3 quarter = at(ViewPreset::ThreeQuarter).eye() - t;
    REQUIRE(quarter.x() > 0.5);
    REQUIRE(quarter.y() > 0.3);
    REQUIRE(quarter.z() > quarter.x());
    REQUIRE(quarter.norm() == Approx(3.0));
}

TEST_CASE("the front view sees the character's left on the right of the screen")
{
    const Camera cam = at(ViewPreset::Front).camera();
    const Viewport vp{800, 600};
    REQUIRE(cam.fovDeg == 40.0);
    const Vec3 centre(0.2, 0.9, -0.1);
    const Vec2 left = projectToPixels(cam, vp, centre + Vec3(0.3, 0, 0));
    REQUIRE(left.x() > 400 + 10);
    REQUIRE(projectToPixels(cam, vp, centre).isApprox(Vec2(400, 300), 1e-9));
}

TEST_CASE("frame puts every corner of the character's bounds inside the viewport, filling it")
{
    const Eigen::AlignedBox3d box(Vec3(-0.4, 0.0, -0.2), Vec3(0.4, 1.75, 0.25));
    for (const Viewport vp : {Viewport{800, 600}, Viewport{400, 900}}) {
        for (const ViewPreset preset : {ViewPreset::Front, ViewPreset::Top, ViewPreset::ThreeQuarter}) {
            OrbitCamera c = at(preset);
            c.distance = 40;
            c.frame(box, vp);
            const Camera cam = c.camera();
            double top = vp.height, bottom = 0, left = vp.width, right = 0;
            for (int i = 0; i < 8; ++i) {
                const Vec2 px = projectToPixels(cam, vp, box.corner(Eigen::AlignedBox3d::CornerType(i)));
                REQUIRE(px.x() >= 0);
                REQUIRE(px.x() <= vp.width);
                REQUIRE(px.y() >= 0);
                REQUIRE(px.y() <= vp.height);
                top = std::min(top, px.y()), bottom = std::max(bottom, px.y());
                left = std::min(left, px.x()), right = std::max(right, px.x());
            }
            INFO("preset " << int(preset) << " viewport " << vp.width << "x" << vp.height);
            REQUIRE(std::max((bottom - top) / vp.height, (right - left) / vp.width) > 0.5);
        }
    }
}

TEST_CASE("zooming with the wheel keeps the point under the cursor where it was")
{
    const Viewport vp{800, 600};
    OrbitCamera c = at(ViewPreset::ThreeQuarter);
    const Vec2 cursor(610, 140);
    const Camera before = c.camera();
    const Ray ray = pixelRay(before, vp, cursor);
    const Vec3 f = viewFrame(before).forward;
    const Vec3 underCursor = ray.origin + ray.direction * (c.distance / ray.direction.dot(f));
    for (const double steps : {1.0, 3.0, -2.0}) {
        OrbitCamera z = c;
        z.zoomTowards(cursor, steps, vp);
        REQUIRE(projectToPixels(z.camera(), vp, underCursor).isApprox(cursor, 1e-9));
        REQUIRE(z.distance == Approx(c.distance * std::pow(1.15, -steps)));
        REQUIRE(viewFrame(z.camera()).forward.isApprox(f, 1e-12));
    }
}

TEST_CASE("panning moves the target's image with the mouse")
{
    const Viewport vp{800, 600};
    OrbitCamera c = at(ViewPreset::ThreeQuarter);
    const Vec3 oldTarget = c.target;
    c.pan(Vec2(40, -25), vp);
    const Vec2 px = projectToPixels(c.camera(), vp, oldTarget);
    REQUIRE(px.x() == Approx(440).margin(1e-6));
    REQUIRE(px.y() == Approx(275).margin(1e-6));
    REQUIRE(c.distance == 3.0);
}

TEST_CASE("orbiting turns the scene with the drag and stops short of the poles")
{
    OrbitCamera c = at(ViewPreset::Front);
    c.orbit(50, 0);
    REQUIRE(c.yawDeg == Approx(-50 * OrbitCamera::kDegreesPerPixel));
    REQUIRE(c.eye().x() < c.target.x()); // camera went left: the scene turns right
    c.orbit(0, 10000);
    REQUIRE(c.pitchDeg == OrbitCamera::kMaxPitchDeg);
    c.orbit(0, -20000);
    REQUIRE(c.pitchDeg == -OrbitCamera::kMaxPitchDeg);
    REQUIRE((c.eye() - c.target).norm() == Approx(3.0));
}

TEST_CASE("a view transition eases the short way round and lands exactly on the destination")
{
    OrbitCamera from = at(ViewPreset::Front), to = at(ViewPreset::Front);
    from.yawDeg = 170;
    to.yawDeg = -170;
    to.distance = 6;
    ViewTransition t;
    t.start(from, to, 300);
    const OrbitCamera mid = t.at(150);
    REQUIRE(t.isActive());
    REQUIRE(std::abs(std::remainder(mid.yawDeg - 180.0, 360.0)) < 1e-9);
    REQUIRE(mid.distance == Approx(std::sqrt(3.0 * 6.0)));
    REQUIRE(t.at(10).yawDeg > 170); // eased: barely moved at the start
    REQUIRE(t.at(10).yawDeg < 171);
    const OrbitCamera end = t.at(300);
    REQUIRE_FALSE(t.isActive());
    REQUIRE(end.yawDeg == -170);
    REQUIRE(end.distance == 6);
}
