#pragma once
// eval/: measuring the solver as a user meets it: strokes traced through known poses (generated
// bends and real mocap frames), the views they are drawn from, and the accuracy figures that
// `linea-cli bench` prints and the accuracy tests assert (docs/solver.md, "Measuring").

#include "character/character.h"
#include "math/camera.h"
#include "skeleton/skeleton.h"

#include <random>
#include <vector>

namespace linea {

/** The views a stroke is drawn from, relative to the character's own front. */
enum class ViewKind { Front, Back, Left, Right, ThreeQuarterFront, ThreeQuarterBack };
constexpr int kViewKindCount = 6;
const char *viewKindId(ViewKind view);

/**
 * The direction a humanoid faces at rest (horizontal, unit): (left - right) x up, with left and
 * right the mean of each side's hand and foot. +Z for the mannequin; +Z as well when there is no
 * humanoid map.
 */
Vec3 restFacing(const Character &character);

/**
 * A camera looking at `centre` from `view` (three-quarter views take `side` = +1 for the
 * character's left, -1 for its right), raised by `elevationDeg`, `distance` away, fov 40.
 */
Camera viewCamera(const Vec3 &centre, const Vec3 &facing, ViewKind view, int side, double elevationDeg,
                  double distance);

/** Centre of the rest pose's joints' bounding box. */
Vec3 restCentre(const Character &character);

/** How a stroke is traced through a projected polyline. */
struct TraceStyle {
    int smoothing = 2;      ///< Chaikin passes, ends kept: an artist's line rounds the joints
    double spacingPx = 3.0; ///< distance between the points of the traced stroke
    double noisePx = 0.7;   ///< Gaussian noise on every point
    double scale = 1.0;     ///< about the polyline's centroid: longer or shorter than the body
    bool reversed = false;  ///< drawn from the polyline's last point to its first
};

/** A stroke a user could draw through `polyline` (pixels), as TraceStyle says. */
std::vector<Vec2> traceThrough(std::vector<Vec2> polyline, const TraceStyle &style, std::mt19937 &rng);

/** Pixels of the given joints in a pose. */
std::vector<Vec2> projectJoints(const Skeleton &skeleton, const Pose &pose, const std::vector<int> &joints,
                                const Camera &camera, const Viewport &viewport);

/** Pixels of a body line's points in a pose: its tips and joints (linePoints). */
std::vector<Vec2> projectLine(const Skeleton &skeleton, const Pose &pose, const BodyLine &line,
                              const Camera &camera, const Viewport &viewport);

/**
 * A pose made of rotations about one world axis applied to `start` (the view-plane rotations
 * of §5, built independently of the solver): joint j turns by angles[j] about `axis`, in world
 * space, on top of its start orientation; the root moves by rootShift.
 */
Pose rotateAboutAxis(const Skeleton &skeleton, const Pose &start, const Vec3 &axis,
                     const std::vector<double> &angles, const Vec3 &rootShift = Vec3::Zero());

} // namespace linea
