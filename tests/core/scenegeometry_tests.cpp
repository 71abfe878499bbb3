// The CPU-built geometry the canvas draws: contact shadow, bounds, stroke quads.
#include <catch2/catch.hpp>

#include "view/scenegeometry.h"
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

TEST_CASE("the scene unit follows a rig's largest side, so a rig lying on the floor keeps its grid")
{
    Character lying;
    int parent = lying.skeleton.addJoint("root", -1, Vec3(0, 0.02, 0));
    for (int j = 1; j < 8; ++j)
        parent = lying.skeleton.addJoint("bone" + std::to_string(j), parent, Vec3(25, 0, 0)); // 1.75 m in cm
    REQUIRE(finishCharacter(lying).ok());
    lying.height = 0.04;
    CHECK(sceneUnit(&lying) == 100.0);
    lying.height = 0;
    CHECK(sceneUnit(&lying) == 100.0);
    CHECK(sceneUnit(nullptr) == 1.0);
    const Character empty;
    CHECK(sceneUnit(&empty) == 1.0);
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

namespace {
// The shadow as first written: every bone over every texel. The fast version skips texels out of
// each bone's reach and bones too high to matter; it must give the same image.
ShadowImage bruteForceShadow(const std::vector<ShadowBone> &bones, const Vec4 &area, double unit, int size)
{
    ShadowImage image{area, size, std::vector<unsigned char>(size_t(size) * size, 0)};
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const Vec2 s(2.0 * (i + 0.5) / size - 1.0, 2.0 * (j + 0.5) / size - 1.0);
            const double e = s.squaredNorm();
            if (e >= 1.0)
                continue;
            const Vec2 q(area.x() + area.z() * s.x(), area.y() + area.w() * s.y());
            double light = 1.0;
            for (const ShadowBone &bone : bones) {
                const Vec2 a(bone.a.x(), bone.a.z()), ab = Vec2(bone.b.x(), bone.b.z()) - a;
                const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
                const double thickness = bone.a.w() + t * (bone.b.w() - bone.a.w());
                const double h = std::max(bone.a.y() + t * (bone.b.y() - bone.a.y()) - thickness, 0.0);
                const double r = thickness + 0.55 * h;
                const double d2 = (q - (a + t * ab)).squaredNorm();
                light *= 1.0 - 0.85 * std::exp(-h / (0.22 * unit)) * std::exp(-d2 / (r * r));
            }
            const double body = 0.28 * std::exp(-3.0 * e);
            image.darkness[size_t(j) * size + i] =
                static_cast<unsigned char>(std::lround(255 * (1.0 - light * (1.0 - body)) * (1.0 - e)));
        }
    return image;
}
} // namespace

TEST_CASE("the contact shadow of a posed character matches the every-bone-every-texel reference")
{
    const Character figure = test::makeBoxFigure();
    Pose pose = Pose::rest(figure.skeleton);
    for (size_t j = 0; j < pose.rotations.size(); ++j) // a crouched, twisted pose: bones at all heights
        pose.rotations[j] = Quat(Eigen::AngleAxisd(0.3 + 0.1 * double(j), Vec3(0.3, 1.0, 0.5).normalized()));
    const std::vector<ShadowBone> bones = contactShadowBones(figure, pose, 32);
    const Eigen::AlignedBox3d box = characterBounds(figure, pose);
    const Vec4 area(box.center().x(), box.center().z(), box.sizes().x() / 2 + 0.45, box.sizes().z() / 2 + 0.45);
    const ShadowImage fast = contactShadowImage(bones, area, 1.0, 128);
    const ShadowImage reference = bruteForceShadow(bones, area, 1.0, 128);
    int worst = 0, dark = 0;
    for (size_t k = 0; k < fast.darkness.size(); ++k) {
        worst = std::max(worst, std::abs(int(fast.darkness[k]) - int(reference.darkness[k])));
        dark += reference.darkness[k] > 100;
    }
    CHECK(dark > 50); // the pose does cast a shadow
    CHECK(worst <= 1);
}
