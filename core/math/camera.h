#pragma once

#include "math/types.h"

namespace linea {

/** A perspective look-at camera, exactly as docs/conventions.md defines it. */
struct Camera {
    Vec3 eye{0, 1, 4};
    Vec3 target{0, 1, 0};
    Vec3 up{0, 1, 0};
    double fovDeg = 40.0; ///< vertical field of view
};

/** A viewport in pixels; pixel origin top-left, y down. */
struct Viewport {
    double width = 1280;
    double height = 720;
    double aspect() const { return width / height; }
};

/** The camera's orthonormal frame: forward f, right r = f x up, true up u = r x f. */
struct ViewFrame {
    Vec3 forward, right, up;
};

ViewFrame viewFrame(const Camera &camera);

/** Camera-space coordinates of a world point: x = d.r, y = d.u, z = d.f (z > 0 in front). */
Vec3 toCameraSpace(const Camera &camera, const ViewFrame &frame, const Vec3 &p);

/** Projects a world point to pixels (conventions.md). Points at or behind the eye get z clamped. */
Vec2 projectToPixels(const Camera &camera, const Viewport &viewport, const Vec3 &p);

/** Precomputed projection for hot loops (the solver projects thousands of points a solve). */
struct Projector {
    Projector(const Camera &camera, const Viewport &viewport);
    Vec2 project(const Vec3 &p) const;
    /** d(pixel)/d(world point), 2x3, at p. */
    Eigen::Matrix<double, 2, 3> jacobian(const Vec3 &p) const;

    Vec3 eye;
    ViewFrame frame;
    double sx = 1, sy = 1; ///< pixels per unit of x/z and y/z
    double cx = 0, cy = 0; ///< viewport centre in pixels
    static constexpr double kMinDepth = 1e-6;
};

/** Ray through a pixel, for picking and for placing things under the cursor. */
struct Ray {
    Vec3 origin, direction;
};
Ray pixelRay(const Camera &camera, const Viewport &viewport, const Vec2 &pixel);

/**
 * The viewing-plane rotation axis of paper §5: the viewing direction projected on the floor,
 * or the viewing direction itself when the camera looks within kNearVerticalDeg of vertical.
 */
Vec3 viewingPlaneAxis(const Camera &camera);
constexpr double kNearVerticalDeg = 5.0;

/** OpenGL view and projection matrices matching projectToPixels. */
Mat4 viewMatrix(const Camera &camera);
Mat4 projectionMatrix(const Camera &camera, const Viewport &viewport, double zNear, double zFar);

} // namespace linea
