#pragma once
// Private to character/: builds closed, smooth-shaded, skinned surfaces for the mannequin mesh.

#include "skeleton/mesh.h"

#include <functional>
#include <utility>
#include <vector>

namespace linea {

/** Up to four (joint, weight) pairs; MeshBuilder drops zero weights and renormalises. */
using Influences = std::vector<std::pair<int, double>>;
using WeightFunction = std::function<Influences(const Vec3 &)>;
/** A closed surface: v in [0, 1] runs pole to pole, u in [0, 1) runs around. */
using SurfaceFunction = std::function<Vec3(double v, double u)>;

/** Accumulates surfaces into one SkinnedMesh with area-weighted smooth normals per surface. */
class MeshBuilder
{
public:
    /** Tessellates `surface` as rings x segments quads closed by two pole fans. */
    void addSurface(const SurfaceFunction &surface, int rings, int segments, const Vec3f &color,
                    const WeightFunction &weights);
    SkinnedMesh take(std::string name);

private:
    void addVertex(const Vec3 &p, const Vec3f &color, const WeightFunction &weights);
    void orientAndShade(size_t firstVertex, size_t firstIndex);

    SkinnedMesh mMesh;
};

/** A point on a unit superellipsoid |x|^p + |y|^p + |z|^p = 1, pole along +y at v = 0. */
Vec3 superellipsoidPoint(double v, double u, double exponent);

double smoothstep(double edge0, double edge1, double x);

} // namespace linea
