// The CPU-built geometry the canvas draws: contact shadow, bounds, stroke quads.
#include <catch2/catch.hpp>

#include "scenegeometry.h"
#include "testcharacter.h"

using namespace linea;

namespace {
int darknessAt(const ShadowImage &image, double x, double z)
{
    const int i = int((x - image.area.x()) / image.area.z() * 0.5 * image.size + 0.5 * image.size);
    const int j = int((z - image.area.y()) / image.area.w() * 0.5 * image.size + 0.5 * image.size);
    return image.darkness[size_t(j) * image.size + i];
}
} // namespace

TEST_CASE("the contact shadow is dark under a bone on the floor and fades with height and distance")
{
    const Vec4 area(0, 0, 1, 1);
    const ShadowBone onFloor{Vec4(-0.3, 0.05, 0, 0.05), Vec4(-0.3, 0.05, 0.2, 0.05)};
    const ShadowBone raised{Vec4(0.3, 0.6, 0, 0.05), Vec4(0.3, 0.6, 0.2, 0.05)};
    const ShadowImage image = contactShadowImage({onFloor, raised}, area, 1.0, 128);
    REQUIRE(image.darkness.size() == 128u * 128u);
    const int underFoot = darknessAt(image, -0.3, 0.1);
    const int underRaised = darknessAt(image, 0.3, 0.1);
    REQUIRE(underFoot > 150);
    REQUIRE(underRaised < underFoot / 2);
    REQUIRE(darknessAt(image, -0.3, 0.1) > darknessAt(image, -0.3 - 0.25, 0.1) + 60); // soft edge
    REQUIRE(image.darkness[0] == 0);             // corner: outside the ellipse
    REQUIRE(darknessAt(image, 0.0, -0.97) < 10); // fades out at the rim
}

TEST_CASE("the shadow casters are the bones nearest the floor, lowest first")
{
    const Character figure = test::makeBoxFigure();
    const auto bones = contactShadowBones(figure, Pose::rest(figure.skeleton), 4);
    REQUIRE(bones.size() == 4);
    for (const ShadowBone &b : bones)
        REQUIRE(std::min(b.a.y(), b.b.y()) < 0.1); // ankles to toes, and the shins ending there
}

TEST_CASE("character bounds cover the skinned mesh and follow the root")
{
    const Character figure = test::makeBoxFigure();
    Pose pose = Pose::rest(figure.skeleton);
    const Eigen::AlignedBox3d rest = characterBounds(figure, pose);
    REQUIRE(rest.min().y() == Approx(-0.03).margin(0.03));
    REQUIRE(rest.max().y() == Approx(1.75).margin(0.11));
    pose.root += Vec3(1, 0, 0);
    const Eigen::AlignedBox3d moved = characterBounds(figure, pose);
    REQUIRE(moved.min().x() == Approx(rest.min().x() + 1));
    REQUIRE(sceneUnit(&figure) == 1.0);
}

TEST_CASE("a stroke polyline becomes two triangles a segment, as wide as asked")
{
    const auto xy = polylineTriangles({Vec2(0, 0), Vec2(10, 0), Vec2(10, 0), Vec2(10, 10)}, 4.0);
    REQUIRE(xy.size() == 2u * 6 * 2); // the repeated point adds nothing
    double minY = 1e9, maxY = -1e9;
    for (size_t i = 0; i < 12; i += 2)
        minY = std::min(minY, double(xy[i + 1])), maxY = std::max(maxY, double(xy[i + 1]));
    REQUIRE(maxY - minY == Approx(4.0));
}
