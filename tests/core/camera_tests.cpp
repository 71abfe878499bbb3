#include "math/camera.h"

#include <catch2/catch.hpp>

using namespace linea;

TEST_CASE("the camera projects as conventions.md defines it")
{
    Camera cam; // eye (0,1,4), target (0,1,0), fov 40
    Viewport vp{1280, 720};
    SECTION("the target lands on the viewport centre")
    {
        const Vec2 p = projectToPixels(cam, vp, cam.target);
        CHECK(p.x() == Approx(640));
        CHECK(p.y() == Approx(360));
    }
    SECTION("a point above the target goes up the screen (smaller y) by the formula")
    {
        const Vec3 world(0.5, 1.5, 0);
        const double t = std::tan(20.0 * M_PI / 180.0);
        const double ndcX = 0.5 / (4.0 * t * (1280.0 / 720.0));
        const double ndcY = 0.5 / (4.0 * t);
        const Vec2 p = projectToPixels(cam, vp, world);
        CHECK(p.x() == Approx((ndcX + 1) / 2 * 1280));
        CHECK(p.y() == Approx((1 - ndcY) / 2 * 720));
    }
    SECTION("the projector's jacobian matches finite differences")
    {
        Projector pr(cam, vp);
        const Vec3 p(0.3, 0.7, -0.4);
        const auto j = pr.jacobian(p);
        for (int k = 0; k < 3; ++k) {
            Vec3 d = Vec3::Zero();
            d[k] = 1e-6;
            const Vec2 fd = (pr.project(p + d) - pr.project(p - d)) / 2e-6;
            CHECK(j(0, k) == Approx(fd.x()).epsilon(1e-5));
            CHECK(j(1, k) == Approx(fd.y()).epsilon(1e-5));
        }
    }
    SECTION("a pixel's ray passes through the point that projects there")
    {
        const Vec3 world(0.2, 0.4, 0.6);
        const Vec2 px = projectToPixels(cam, vp, world);
        const Ray ray = pixelRay(cam, vp, px);
        const Vec3 toPoint = (world - ray.origin).normalized();
        CHECK(toPoint.dot(ray.direction) == Approx(1.0));
    }
}

TEST_CASE("the viewing-plane axis is the view direction flattened on the floor")
{
    Camera cam;
    cam.eye = {0, 3, 4};
    cam.target = {0, 1, 0};
    const Vec3 a = viewingPlaneAxis(cam);
    CHECK(a.y() == Approx(0.0).margin(1e-12));
    CHECK(a.z() == Approx(-1.0));
    cam.eye = {0, 5, 0.01};
    const Vec3 top = viewingPlaneAxis(cam);
    CHECK(top.y() == Approx(-1.0).margin(1e-3)); // near vertical: the view direction itself
}

TEST_CASE("the GL matrices agree with projectToPixels")
{
    Camera cam;
    cam.eye = {1.5, 2, 3};
    Viewport vp{1600, 1000};
    const Vec3 p(0.1, 0.9, -0.2);
    const Vec4 clip = projectionMatrix(cam, vp, 0.05, 100) * viewMatrix(cam) * Vec4(p.x(), p.y(), p.z(), 1);
    const double ndcX = clip.x() / clip.w(), ndcY = clip.y() / clip.w();
    const Vec2 px = projectToPixels(cam, vp, p);
    CHECK((ndcX + 1) / 2 * vp.width == Approx(px.x()));
    CHECK((1 - ndcY) / 2 * vp.height == Approx(px.y()));
}
