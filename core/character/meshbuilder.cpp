#include "character/meshbuilder.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

double signedPow(double x, double e)
{
    return std::copysign(std::pow(std::abs(x), e), x);
}

} // namespace

double smoothstep(double edge0, double edge1, double x)
{
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

Vec3 superellipsoidPoint(double v, double u, double exponent)
{
    const double phi = M_PI * v, theta = 2 * M_PI * u;
    const Vec3 d(std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta));
    // Signed powers of a unit vector satisfy the superellipsoid equation exactly.
    const double e = 2.0 / exponent;
    return {signedPow(d.x(), e), signedPow(d.y(), e), signedPow(d.z(), e)};
}

void MeshBuilder::addVertex(const Vec3 &p, const Vec3f &color, const WeightFunction &weights)
{
    Influences influences = weights(p);
    std::erase_if(influences, [](const auto &w) { return !(w.second > 0); });
    std::sort(influences.begin(), influences.end(),
              [](const auto &a, const auto &b) { return a.second > b.second; });
    influences.resize(std::min<size_t>(influences.size(), 4));
    double total = 0;
    for (const auto &w : influences)
        total += w.second;
    std::array<int, 4> joints{0, 0, 0, 0};
    std::array<float, 4> values{0, 0, 0, 0};
    for (size_t i = 0; i < influences.size(); ++i) {
        joints[i] = influences[i].first;
        values[i] = static_cast<float>(influences[i].second / total);
    }
    if (influences.empty())
        values[0] = 1; // every vertex follows some joint; the builder's callers never get here
    mMesh.positions.push_back(p.cast<float>());
    mMesh.normals.push_back(Vec3f::Zero());
    mMesh.colors.push_back(color);
    mMesh.joints.push_back(joints);
    mMesh.weights.push_back(values);
}

void MeshBuilder::addSurface(const SurfaceFunction &surface, int rings, int segments, const Vec3f &color,
                             const WeightFunction &weights)
{
    const auto base = static_cast<std::uint32_t>(mMesh.positions.size());
    const size_t firstIndex = mMesh.indices.size();
    addVertex(surface(0, 0), color, weights);
    for (int r = 1; r < rings; ++r)
        for (int s = 0; s < segments; ++s)
            addVertex(surface(double(r) / rings, double(s) / segments), color, weights);
    addVertex(surface(1, 0), color, weights);
    const auto ring = [&](int r, int s) { return base + 1 + (r - 1) * segments + (s % segments); };
    const std::uint32_t bottom = base + 1 + (rings - 1) * segments;
    auto &ix = mMesh.indices;
    for (int s = 0; s < segments; ++s) {
        ix.insert(ix.end(), {base, ring(1, s + 1), ring(1, s)});
        for (int r = 1; r + 1 < rings; ++r) {
            ix.insert(ix.end(), {ring(r, s), ring(r, s + 1), ring(r + 1, s + 1)});
            ix.insert(ix.end(), {ring(r, s), ring(r + 1, s + 1), ring(r + 1, s)});
        }
        ix.insert(ix.end(), {bottom, ring(rings - 1, s), ring(rings - 1, s + 1)});
    }
    orientAndShade(base, firstIndex);
}

void MeshBuilder::orientAndShade(size_t firstVertex, size_t firstIndex)
{
    auto &m = mMesh;
    Vec3f centre = Vec3f::Zero();
    for (size_t v = firstVertex; v < m.positions.size(); ++v)
        centre += m.positions[v];
    centre /= static_cast<float>(m.positions.size() - firstVertex);
    // The signed volume tells whether the winding faces outwards; flip the surface if not.
    double volume = 0;
    for (size_t i = firstIndex; i < m.indices.size(); i += 3) {
        const Vec3f a = m.positions[m.indices[i]] - centre, b = m.positions[m.indices[i + 1]] - centre,
                    c = m.positions[m.indices[i + 2]] - centre;
        volume += a.dot(b.cross(c));
    }
    for (size_t i = firstIndex; i < m.indices.size(); i += 3) {
        if (volume < 0)
            std::swap(m.indices[i + 1], m.indices[i + 2]);
        const Vec3f &a = m.positions[m.indices[i]], &b = m.positions[m.indices[i + 1]],
                    &c = m.positions[m.indices[i + 2]];
        const Vec3f areaNormal = (b - a).cross(c - a); // length = twice the area: area weighting
        for (int k = 0; k < 3; ++k)
            m.normals[m.indices[i + k]] += areaNormal;
    }
    for (size_t v = firstVertex; v < m.normals.size(); ++v)
        m.normals[v].normalize();
}

SkinnedMesh MeshBuilder::take(std::string name)
{
    mMesh.name = std::move(name);
    mMesh.closed = true; // addSurface() closes every surface at its poles and orients it outwards
    return std::exchange(mMesh, SkinnedMesh{});
}

} // namespace linea
