#pragma once
// Geometry the canvas draws, built on the CPU without GL: bounds, shadow casters, stroke quads.

#include "character/character.h"
#include "skeleton/skeleton.h"

#include <Eigen/Geometry>

#include <vector>

namespace linea {

/** The posed character's bounds: its skinned meshes, or its joints when it has no mesh. */
Eigen::AlignedBox3d characterBounds(const Character &character, const Pose &pose);

/** A length scale for grids and shadows: 1 for a 1.75 m character, 100 for one in centimetres. */
double sceneUnit(const Character *character);

/** A bone casting the contact shadow: end points (xyz) and a thickness each (w). */
struct ShadowBone {
    Vec4 a, b;
};

/** The bones nearest the floor (at most maxCount), lowest first; thickness scales with unit. */
std::vector<ShadowBone> contactShadowBones(const Character &character, const Pose &pose, int maxCount);

/** The contact shadow's darkness (0..1) over the floor, sampled on a grid. */
struct ShadowImage {
    Vec4 area = Vec4::Zero(); ///< centre x, z and half sizes x, z of the floor rectangle covered
    int size = 0; ///< texels a side; texel (i, j) is at x = cx + hx (2 (i + 0.5) / size - 1), z alike
    std::vector<unsigned char> darkness; ///< size * size, row j = z
};

/**
 * Renders the shadow of soft capsules around the bones onto the floor: dark and tight where a
 * bone touches the floor, lighter and blurrier with height, plus a faint ellipse under the body.
 */
ShadowImage contactShadowImage(const std::vector<ShadowBone> &bones, const Vec4 &area, double unit, int size);

/** Two triangles a segment of a pixel polyline, as x, y pairs for a GL_TRIANGLES draw. */
std::vector<float> polylineTriangles(const std::vector<Vec2> &points, double width);

} // namespace linea
