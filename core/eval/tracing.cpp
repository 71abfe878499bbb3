#include "eval/tracing.h"
#include "stroke/strokeprep.h"

#include <algorithm>
#include <cmath>

namespace linea {

const char *viewKindId(ViewKind view)
{
    switch (view) {
    case ViewKind::Front: return "front";
    case ViewKind::Back: return "back";
    case ViewKind::Left: return "left";
    case ViewKind::Right: return "right";
    case ViewKind::ThreeQuarterFront: return "three_quarter_front";
    case ViewKind::ThreeQuarterBack: return "three_quarter_back";
    }
    return "front";
}

Vec3 restFacing(const Character &character)
{
    if (!character.humanoid)
        return Vec3::UnitZ();
    const auto world = worldPositions(character.skeleton, Pose::rest(character.skeleton));
    const HumanoidMap &map = *character.humanoid;
    const Vec3 left = 0.5 * (world[map.joint(Extremity::LeftHand)] + world[map.joint(Extremity::LeftFoot)]);
    const Vec3 right = 0.5 * (world[map.joint(Extremity::RightHand)] + world[map.joint(Extremity::RightFoot)]);
    Vec3 f = (left - right).cross(Vec3::UnitY());
    f.y() = 0;
    return f.norm() > 1e-9 ? Vec3(f.normalized()) : Vec3(Vec3::UnitZ());
}

Vec3 restCentre(const Character &character)
{
    Eigen::AlignedBox3d box;
    for (const Vec3 &p : worldPositions(character.skeleton, Pose::rest(character.skeleton)))
        box.extend(p);
    return box.isEmpty() ? Vec3::Zero() : Vec3(box.center());
}

Camera viewCamera(const Vec3 &centre, const Vec3 &facing, ViewKind view, int side, double elevationDeg,
                  double distance)
{
    const Vec3 left = Vec3::UnitY().cross(facing).normalized();
    const double s = side >= 0 ? 1.0 : -1.0;
    Vec3 d = facing;
    switch (view) {
    case ViewKind::Front: d = facing; break;
    case ViewKind::Back: d = -facing; break;
    case ViewKind::Left: d = left; break;
    case ViewKind::Right: d = -left; break;
    case ViewKind::ThreeQuarterFront: d = (facing + s * left).normalized(); break;
    case ViewKind::ThreeQuarterBack: d = (-facing + s * left).normalized(); break;
    }
    const double e = elevationDeg * M_PI / 180.0;
    const Vec3 dir = std::cos(e) * d + std::sin(e) * Vec3::UnitY();
    Camera c;
    c.eye = centre + distance * dir;
    c.target = centre;
    c.up = Vec3::UnitY();
    c.fovDeg = 40;
    return c;
}

std::vector<Vec2> traceThrough(std::vector<Vec2> poly, const TraceStyle &style, std::mt19937 &rng)
{
    for (int pass = 0; pass < style.smoothing && poly.size() > 2; ++pass) {
        std::vector<Vec2> next(2 * poly.size());
        next.resize(cutCorners(poly, next));
        poly = std::move(next);
    }
    Vec2 centroid = Vec2::Zero();
    for (const Vec2 &p : poly)
        centroid += p;
    centroid /= double(std::max<size_t>(poly.size(), 1));
    std::normal_distribution<double> noise(0.0, 1.0);
    auto place = [&](const Vec2 &p) {
        return Vec2(centroid + style.scale * (p - centroid) + style.noisePx * Vec2(noise(rng), noise(rng)));
    };
    std::vector<Vec2> out;
    for (size_t i = 0; i + 1 < poly.size(); ++i) {
        const int steps = std::max(1, int((poly[i + 1] - poly[i]).norm() / std::max(style.spacingPx, 0.1)));
        for (int s = 0; s < steps; ++s)
            out.push_back(place(poly[i] + (poly[i + 1] - poly[i]) * (double(s) / steps)));
    }
    if (!poly.empty())
        out.push_back(place(poly.back()));
    if (style.reversed)
        std::reverse(out.begin(), out.end());
    return out;
}

std::vector<Vec2> projectJoints(const Skeleton &skeleton, const Pose &pose, const std::vector<int> &joints,
                                const Camera &camera, const Viewport &viewport)
{
    const auto world = worldPositions(skeleton, pose);
    const Projector projector(camera, viewport);
    std::vector<Vec2> out;
    out.reserve(joints.size());
    for (int j : joints)
        out.push_back(projector.project(world[j]));
    return out;
}

std::vector<Vec2> projectLine(const Skeleton &skeleton, const Pose &pose, const BodyLine &line,
                              const Camera &camera, const Viewport &viewport)
{
    const Projector projector(camera, viewport);
    std::vector<Vec2> out;
    for (const Vec3 &p : linePoints(line, worldTransforms(skeleton, pose)))
        out.push_back(projector.project(p));
    return out;
}

Pose rotateAboutAxis(const Skeleton &skeleton, const Pose &start, const Vec3 &axis,
                     const std::vector<double> &angles, const Vec3 &rootShift)
{
    const auto world = worldTransforms(skeleton, start);
    const int n = skeleton.size();
    std::vector<double> phi(n, 0.0);
    std::vector<Quat> turned(n);
    Pose out = start;
    for (int j = 0; j < n; ++j) {
        const int p = skeleton.parents[j];
        phi[j] = (j < int(angles.size()) ? angles[j] : 0.0) + (p >= 0 ? phi[p] : 0.0);
        turned[j] = Quat(Eigen::AngleAxisd(phi[j], axis)) * world[j].rotation;
        const Quat parent = p >= 0 ? turned[p] : Quat::Identity();
        out.rotations[j] = (skeleton.restRotations[j].conjugate() * (parent.conjugate() * turned[j])).normalized();
    }
    out.root = start.root + rootShift;
    return out;
}

} // namespace linea
