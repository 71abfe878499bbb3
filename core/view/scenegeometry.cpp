#include "view/scenegeometry.h"

#include "skeleton/skinning.h"

#include <algorithm>
#include <cmath>

namespace linea {

Eigen::AlignedBox3d characterBounds(const Character &character, const Pose &pose)
{
    Eigen::AlignedBox3d box;
    if (character.meshes.empty()) {
        for (const Vec3 &p : worldPositions(character.skeleton, pose))
            box.extend(p);
        return box;
    }
    const auto skinning = skinningTransforms(character.skeleton, pose);
    for (const SkinnedMesh &mesh : character.meshes)
        for (const Vec3f &p : skinPositions(mesh, skinning))
            box.extend(p.cast<double>());
    return box;
}

// The rest pose's largest side, not the height alone: a rig lying on the floor (the 16-joint rod
// of Assimp's animation_with_skeleton.fbx) is tall by its thickness only, and its grid shrank to
// a few pixels under it. Both come from finishCharacter: this runs several times a frame.
double sceneUnit(const Character *character)
{
    if (!character)
        return 1.0;
    const double size = std::max(character->height, character->restExtent);
    if (!(size > 0) || !std::isfinite(size))
        return 1.0;
    return std::pow(10.0, std::round(std::log10(size / 1.75)));
}

std::vector<ShadowBone> contactShadowBones(const Character &character, const Pose &pose, int maxCount)
{
    const std::vector<Vec3> joints = worldPositions(character.skeleton, pose);
    const double thickness = 0.05 * sceneUnit(&character);
    std::vector<ShadowBone> bones;
    for (int j = 0; j < character.skeleton.size(); ++j) {
        const int parent = character.skeleton.parents[j];
        if (parent < 0)
            continue;
        const Vec3 &a = joints[parent], &b = joints[j];
        bones.push_back({Vec4(a.x(), a.y(), a.z(), thickness), Vec4(b.x(), b.y(), b.z(), thickness)});
    }
    const auto lowest = [](const ShadowBone &s) { return std::min(s.a.y(), s.b.y()); };
    std::sort(bones.begin(), bones.end(),
              [&](const ShadowBone &l, const ShadowBone &r) { return lowest(l) < lowest(r); });
    if (static_cast<int>(bones.size()) > maxCount)
        bones.resize(maxCount);
    return bones;
}

namespace {
double boneShadow(const Vec2 &q, const ShadowBone &bone, double unit)
{
    const Vec2 a(bone.a.x(), bone.a.z()), ab = Vec2(bone.b.x(), bone.b.z()) - a;
    const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
    const double thickness = bone.a.w() + t * (bone.b.w() - bone.a.w());
    const double h = std::max(bone.a.y() + t * (bone.b.y() - bone.a.y()) - thickness, 0.0);
    const double r = thickness + 0.55 * h;
    const double d2 = (q - (a + t * ab)).squaredNorm();
    return std::exp(-h / (0.22 * unit)) * std::exp(-d2 / (r * r));
}
} // namespace

namespace {
/**
 * Multiplies into `light` one bone's shadow, over the texels it can darken: past 3.2 blur radii
 * its gaussian is below 4e-5, and a bone more than ~1.5 units up casts nothing visible. Scrubbing
 * recomputes the image every frame; skipping those texels took it from ~10 ms to ~1.
 */
void applyBoneShadow(std::vector<double> &light, const ShadowImage &image, const ShadowBone &bone, double unit)
{
    const double thick = std::max(bone.a.w(), bone.b.w());
    const double lowest = std::max(std::min(bone.a.y() - bone.a.w(), bone.b.y() - bone.b.w()), 0.0);
    if (0.85 * std::exp(-lowest / (0.22 * unit)) < 1e-3)
        return;
    const double highest = std::max(bone.a.y(), bone.b.y());
    const double reach = 3.2 * (thick + 0.55 * highest);
    const Vec4 &area = image.area;
    const int size = image.size;
    // Texel i covers s = 2 (i + 0.5) / size - 1, i.e. x = area.x + area.z s.
    const auto texel = [&](double world, double centre, double half) {
        return ((world - centre) / half + 1.0) * size / 2.0 - 0.5;
    };
    const int i0 = std::max(0, int(std::floor(texel(std::min(bone.a.x(), bone.b.x()) - reach, area.x(), area.z()))));
    const int i1 = std::min(size - 1, int(std::ceil(texel(std::max(bone.a.x(), bone.b.x()) + reach, area.x(), area.z()))));
    const int j0 = std::max(0, int(std::floor(texel(std::min(bone.a.z(), bone.b.z()) - reach, area.y(), area.w()))));
    const int j1 = std::min(size - 1, int(std::ceil(texel(std::max(bone.a.z(), bone.b.z()) + reach, area.y(), area.w()))));
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const Vec2 s(2.0 * (i + 0.5) / size - 1.0, 2.0 * (j + 0.5) / size - 1.0);
            if (s.squaredNorm() >= 1.0)
                continue;
            const Vec2 q(area.x() + area.z() * s.x(), area.y() + area.w() * s.y());
            light[size_t(j) * size + i] *= 1.0 - 0.85 * boneShadow(q, bone, unit);
        }
}
} // namespace

ShadowImage contactShadowImage(const std::vector<ShadowBone> &bones, const Vec4 &area, double unit, int size)
{
    ShadowImage image{area, size, std::vector<unsigned char>(size_t(size) * size, 0)};
    std::vector<double> light(size_t(size) * size, 1.0);
    for (const ShadowBone &bone : bones)
        applyBoneShadow(light, image, bone, unit);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const Vec2 s(2.0 * (i + 0.5) / size - 1.0, 2.0 * (j + 0.5) / size - 1.0);
            const double e = s.squaredNorm();
            if (e >= 1.0)
                continue;
            const double body = 0.28 * std::exp(-3.0 * e);
            const double shade = (1.0 - light[size_t(j) * size + i] * (1.0 - body)) * (1.0 - e); // fades out at the rim
            image.darkness[size_t(j) * size + i] = static_cast<unsigned char>(std::lround(255 * shade));
        }
    return image;
}

std::vector<float> polylineTriangles(const std::vector<Vec2> &points, double width)
{
    std::vector<float> out;
    const double h = width / 2;
    for (size_t i = 1; i < points.size(); ++i) {
        const Vec2 d = points[i] - points[i - 1];
        if (d.norm() < 1e-9)
            continue;
        const Vec2 t = d.normalized() * h; // extend each segment by h to cover the joints
        const Vec2 n(-t.y(), t.x());
        const Vec2 a = points[i - 1] - t, b = points[i] + t;
        const Vec2 quad[6] = {a + n, a - n, b + n, b + n, a - n, b - n};
        for (const Vec2 &p : quad) {
            out.push_back(static_cast<float>(p.x()));
            out.push_back(static_cast<float>(p.y()));
        }
    }
    return out;
}

} // namespace linea
