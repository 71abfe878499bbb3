#pragma once
// view/: orbit camera math for the canvas: plain C++ producing a linea::Camera, testable without
// a window.

#include "math/camera.h"
#include "math/worldmapping.h"

#include <Eigen/Geometry>

namespace linea {

enum class ViewPreset { Front, Side, Back, Top, ThreeQuarter };

/**
 * A camera orbiting a target. yaw 0 looks at the character's front (eye on +Z), yaw 90 from its
 * left (+X); pitch > 0 looks down from above. Distances are in the character's units.
 */
struct OrbitCamera {
    Vec3 target{0, 0.9, 0};
    double yawDeg = 0;
    double pitchDeg = 0;
    double distance = 4;
    double fovDeg = 40;

    static constexpr double kMaxPitchDeg = 89.5; ///< keeps the look-at frame well defined
    static constexpr double kDegreesPerPixel = 0.4;

    Vec3 eye() const;
    Camera camera() const;

    /** Turns the view by a mouse drag in pixels: right drag turns the scene right. */
    void orbit(double dxPixels, double dyPixels);
    /** Moves the target in the view plane so the point at the target's depth follows the cursor. */
    void pan(const Vec2 &deltaPixels, const Viewport &viewport);
    /** Zooms by 1.15^steps (steps > 0 moves in) keeping the point under the cursor fixed. */
    void zoomTowards(const Vec2 &pixel, double steps, const Viewport &viewport);
    /** Keeps the angles and puts the whole box in view with a small margin. */
    void frame(const Eigen::AlignedBox3d &bounds, const Viewport &viewport);
    /** Sets yaw and pitch of a preset; target and distance stay. */
    void setPreset(ViewPreset preset);
};

/**
 * The orbit camera that looks as `camera` does (its target, distance and direction; the pitch
 * clamped to kMaxPitchDeg, the roll dropped: an orbit camera's up is +Y).
 */
OrbitCamera orbitFromCamera(const Camera &camera);

/**
 * The view of the same scene after world space changed units by `mapping` (the same skeleton
 * in other units): target mapped, distance scaled, angles kept, so it shows the same pixels.
 */
OrbitCamera mappedOrbit(const OrbitCamera &orbit, const WorldMapping &mapping);

/** True when two cameras are the same to rounding (their views then show the same pixels). */
bool sameCamera(const Camera &a, const Camera &b);

/** Blends two orbit cameras (smoothstep in t, shortest way round in yaw, distance in log). */
OrbitCamera interpolate(const OrbitCamera &from, const OrbitCamera &to, double t);

/** A short eased move between two views, driven by elapsed milliseconds. */
class ViewTransition
{
public:
    void start(const OrbitCamera &from, const OrbitCamera &to, double durationMs = 280);
    void stop() { mActive = false; }
    bool isActive() const { return mActive; }
    /** The camera at that time since start; finishes (isActive() false) at the end. */
    OrbitCamera at(double elapsedMs);
    const OrbitCamera &destination() const { return mTo; }

private:
    OrbitCamera mFrom, mTo;
    double mDurationMs = 280;
    bool mActive = false;
};

} // namespace linea
