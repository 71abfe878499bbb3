#include "view/overlaygeometry.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

constexpr double kFeather = 1.0; // pixels of coverage ramp outside the nominal width

std::vector<Vec2> withoutDuplicates(std::span<const Vec2> points, std::span<const double> widths,
                                    std::vector<double> &keptWidths)
{
    std::vector<Vec2> kept;
    for (size_t i = 0; i < points.size(); ++i) {
        if (!kept.empty() && (points[i] - kept.back()).norm() < 1e-6)
            continue;
        kept.push_back(points[i]);
        keptWidths.push_back(widths.size() == points.size() ? widths[i] : widths.empty() ? 1.0 : widths[0]);
    }
    return kept;
}

/** The mitred offset direction at point i, scaled so the strip keeps its width at a bend. */
Vec2 miter(const std::vector<Vec2> &p, size_t i)
{
    const Vec2 in = i > 0 ? (p[i] - p[i - 1]).normalized() : (p[1] - p[0]).normalized();
    const Vec2 out = i + 1 < p.size() ? (p[i + 1] - p[i]).normalized() : in;
    Vec2 t = in + out;
    if (t.norm() < 1e-6)
        t = out;
    t.normalize();
    const Vec2 n(-t.y(), t.x());
    const double cosHalf = std::max(n.dot(Vec2(-out.y(), out.x())), 0.5); // limit the mitre to 2x
    return n / cosHalf;
}

void push(std::vector<OverlayVertex> &out, const Vec2 &p, const Rgba &c, double edge, double half)
{
    out.push_back({float(p.x()), float(p.y()), c.r, c.g, c.b, c.a, float(edge), float(half)});
}

} // namespace

void appendPolyline(std::vector<OverlayVertex> &out, std::span<const Vec2> points, std::span<const double> widths,
                    const Rgba &color)
{
    std::vector<double> w;
    std::vector<Vec2> p = withoutDuplicates(points, widths, w);
    if (p.size() < 2)
        return;
    // Push the ends out by the feather (and half the width) so the caps are covered too.
    const size_t last = p.size() - 1;
    p[0] -= (p[1] - p[0]).normalized() * (w[0] / 2);
    p[last] += (p[last] - p[last - 1]).normalized() * (w[last] / 2);
    for (size_t i = 0; i < last; ++i) {
        const double ha = w[i] / 2, hb = w[i + 1] / 2;
        const Vec2 na = miter(p, i) * (ha + kFeather), nb = miter(p, i + 1) * (hb + kFeather);
        const double ea = ha + kFeather, eb = hb + kFeather;
        push(out, p[i] + na, color, ea, ha);
        push(out, p[i] - na, color, -ea, ha);
        push(out, p[i + 1] + nb, color, eb, hb);
        push(out, p[i + 1] + nb, color, eb, hb);
        push(out, p[i] - na, color, -ea, ha);
        push(out, p[i + 1] - nb, color, -eb, hb);
    }
}

void appendPolyline(std::vector<OverlayVertex> &out, std::span<const Vec2> points, double width, const Rgba &color)
{
    const double w[1] = {width};
    appendPolyline(out, points, std::span<const double>(w, 1), color);
}

void appendDisc(std::vector<OverlayVertex> &out, const Vec2 &centre, double radius, const Rgba &color)
{
    // A fan of triangles whose edge distance runs from 0 at the centre to r + feather at the rim.
    constexpr int kSides = 16;
    const double outer = radius + kFeather;
    for (int k = 0; k < kSides; ++k) {
        const double a0 = 2 * M_PI * k / kSides, a1 = 2 * M_PI * (k + 1) / kSides;
        push(out, centre, color, 0.0, radius);
        push(out, centre + outer * Vec2(std::cos(a0), std::sin(a0)), color, outer, radius);
        push(out, centre + outer * Vec2(std::cos(a1), std::sin(a1)), color, outer, radius);
    }
}

} // namespace linea
