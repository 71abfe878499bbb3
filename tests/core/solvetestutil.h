#pragma once
#include "solve/bodylinechoice.h"
// Shared by the solver tests: cameras, generated poses (view-plane rotations) and strokes drawn
// through a projected body line, with smoothing, pixel noise, scaling and reversal.

#include "character/character.h"
#include "math/camera.h"
#include "skeleton/skeleton.h"
#include "stroke/stroke.h"
#include "stroke/strokeprep.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace linea::test {

inline Camera lookAt(const Vec3 &eye, const Vec3 &target, double fov = 40)
{
    Camera c;
    c.eye = eye;
    c.target = target;
    c.up = Vec3::UnitY();
    c.fovDeg = fov;
    return c;
}
/**
 * Problem (1) alone, without issue 13's floor and contacts and issue 27's joint limits: for
 * targets made by rotations from rest with the root shifted, which float or sink, which planted
 * feet would hold back, and which bend knees and elbows backwards as often as forwards.
 */
inline SolveOptions lineOnly()
{
    SolveOptions o;
    o.floor = false;
    o.jointLimits = false;
    return o;
}

inline Camera frontCamera() { return lookAt({0, 0.9, 4.2}, {0, 0.9, 0}); }
inline Camera sideCamera() { return lookAt({4.2, 0.9, 0}, {0, 0.9, 0}); }
inline Viewport testViewport() { return Viewport{1280, 720}; }

/**
 * A pose made of view-plane rotations (§5) applied to rest, independently of the solver: the
 * joint j turns by angles[name] about the world axis a, so its rest-relative rotation is the
 * same angle about (world rest rotation of j)^-1 a.
 */
inline Pose viewPlanePose(const Skeleton &sk, const Vec3 &axis, const std::map<std::string, double> &angles,
                          const Vec3 &rootShift = Vec3::Zero())
{
    Pose pose = Pose::rest(sk);
    const auto rest = restWorldTransforms(sk);
    for (const auto &[name, angle] : angles) {
        const int j = sk.find(name);
        if (j >= 0)
            pose.rotations[j] = Quat(Eigen::AngleAxisd(angle, rest[j].rotation.conjugate() * axis));
    }
    pose.root += rootShift;
    return pose;
}

inline std::vector<Vec2> projectJoints(const Skeleton &sk, const Pose &pose, const std::vector<int> &joints,
                                       const Camera &cam, const Viewport &vp)
{
    const auto world = worldPositions(sk, pose);
    std::vector<Vec2> out;
    for (int j : joints)
        out.push_back(projectToPixels(cam, vp, world[j]));
    return out;
}

/** Pixels of a body line's points (tips and joints, linePoints) in a pose: what a stroke along it is drawn through. */
inline std::vector<Vec2> linePixels(const Skeleton &sk, const Pose &pose, const BodyLine &line, const Camera &cam,
                                    const Viewport &vp)
{
    std::vector<Vec2> out;
    for (const Vec3 &p : linePoints(line, worldTransforms(sk, pose)))
        out.push_back(projectToPixels(cam, vp, p));
    return out;
}

struct StrokeStyle {
    int smoothing = 2;     ///< Chaikin passes (ends kept)
    double noisePx = 0;    ///< Gaussian pixel noise
    double scale = 1;      ///< about the polyline's centroid
    bool reversed = false;
    unsigned seed = 1;
};

/** A stroke a user could draw through the given polyline: smoothed, dense, noisy, scaled. */
inline std::vector<Vec2> drawThrough(std::vector<Vec2> poly, const StrokeStyle &style)
{
    for (int pass = 0; pass < style.smoothing; ++pass) {
        std::vector<Vec2> next{poly.front()};
        for (size_t i = 0; i + 1 < poly.size(); ++i) {
            next.push_back(0.75 * poly[i] + 0.25 * poly[i + 1]);
            next.push_back(0.25 * poly[i] + 0.75 * poly[i + 1]);
        }
        next.push_back(poly.back());
        poly = next;
    }
    Vec2 centroid = Vec2::Zero();
    for (const Vec2 &p : poly)
        centroid += p;
    centroid /= double(poly.size());
    std::mt19937 rng(style.seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<Vec2> out;
    for (size_t i = 0; i + 1 < poly.size(); ++i) {
        const int steps = std::max(1, int((poly[i + 1] - poly[i]).norm() / 3.0));
        for (int s = 0; s < steps; ++s) {
            const Vec2 p = poly[i] + (poly[i + 1] - poly[i]) * (double(s) / steps);
            out.push_back(centroid + style.scale * (p - centroid) + style.noisePx * Vec2(noise(rng), noise(rng)));
        }
    }
    out.push_back(centroid + style.scale * (poly.back() - centroid));
    if (style.reversed)
        std::reverse(out.begin(), out.end());
    return out;
}

inline Stroke makeStroke(const std::vector<Vec2> &points, const Camera &cam, const Viewport &vp,
                         const std::string &bodyLine = "auto", StrokeKind kind = StrokeKind::LineOfAction)
{
    Stroke s;
    s.kind = kind;
    s.bodyLine = bodyLine;
    s.camera = cam;
    s.viewport = vp;
    s.points = points;
    return s;
}

/** Mean 2D distance between two sets of projected joints, pixels. */
inline double meanPixelError(const std::vector<Vec2> &a, const std::vector<Vec2> &b)
{
    double sum = 0;
    for (size_t i = 0; i < a.size(); ++i)
        sum += (a[i] - b[i]).norm();
    return sum / double(a.size());
}

/** Mean distance from projected joints to a stroke polyline, pixels. */
inline double meanDistanceToStroke(const std::vector<Vec2> &joints, const std::vector<Vec2> &stroke)
{
    double sum = 0;
    for (const Vec2 &p : joints)
        sum += distanceToPolyline(p, stroke);
    return sum / double(joints.size());
}

inline bool allUnit(const Pose &pose)
{
    for (const Quat &q : pose.rotations)
        if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-9)
            return false;
    return pose.root.allFinite();
}

} // namespace linea::test
