#include "character/bonemesh.h"

#include "character/meshbuilder.h"

#include <algorithm>
#include <cmath>

namespace linea {

SkinnedMesh boneDisplayMesh(const Skeleton &skeleton, double characterHeight)
{
    constexpr double kPi = 3.14159265358979323846;
    const auto world = worldPositions(skeleton, Pose::rest(skeleton));
    const Vec3f boneColor(0.72f, 0.70f, 0.66f);
    MeshBuilder builder;
    for (int j = 0; j < skeleton.size(); ++j) {
        const int p = skeleton.parents[j];
        if (p < 0)
            continue;
        const Vec3 a = world[p], b = world[j];
        const double length = (b - a).norm();
        if (length < 1e-6 * std::max(characterHeight, 1e-9))
            continue; // zero-length bones (CMU hip joints) have nothing to show
        const Vec3 axis = (b - a) / length;
        const Vec3 side = axis.unitOrthogonal(), front = axis.cross(side);
        const double radius = std::clamp(0.12 * length, 0.004 * characterHeight, 0.025 * characterHeight);
        const auto surface = [=](double v, double u) {
            // Widest a fifth of the way down, like the bones of a rig editor.
            const double r = radius * std::pow(std::sin(kPi * v), 0.8) * (v < 0.2 ? 1.0 : 1.0 - 0.5 * (v - 0.2));
            const double t = 2 * kPi * u;
            return Vec3(a + axis * (v * length) + (side * std::cos(t) + front * std::sin(t)) * r);
        };
        builder.addSurface(surface, 6, 8, boneColor, [p](const Vec3 &) { return Influences{{p, 1.0}}; });
    }
    return builder.take("Bones");
}

} // namespace linea
