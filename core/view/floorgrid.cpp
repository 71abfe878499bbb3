#include "view/floorgrid.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

// The shader's coverage, clamp(half - |d| + 0.5), is zero from half + 0.5 pixels out: a quad
// that wide holds every pixel a line touches (overlaygeometry.cpp's extra half pixel, here over
// thousands of grid segments, was ~0.8 ms of blending a frame on llvmpipe).
constexpr double kFeather = 0.5;

double smoothstep(double e0, double e1, double x)
{
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

/** One grid family: lines x = k * spacing (or z = ..., when alongX is false). */
struct LineFamily {
    double spacing;
    double strength; ///< peak opacity
    double width;    ///< pixels
    bool alongX;     ///< true: lines of constant z (running along x)
    int skipEvery;   ///< leave out k % skipEvery == 0 (where the major lines are); 0: none
};

class GridBuilder
{
public:
    GridBuilder(const Camera &camera, const Viewport &viewport, const FloorGridStyle &style)
        : mCamera(camera), mStyle(style), mProjector(camera, viewport), mNear(std::max(1e-3, 0.02 * style.unit))
    {
    }

    void addFamily(const LineFamily &family)
    {
        const double radius = mStyle.fadeEnd * mStyle.unit;
        const Vec2 c = mStyle.centre;
        const double across = family.alongX ? c.y() : c.x();
        const double along = family.alongX ? c.x() : c.y();
        const int first = static_cast<int>(std::ceil((across - radius) / family.spacing));
        const int last = static_cast<int>(std::floor((across + radius) / family.spacing));
        for (int k = first; k <= last; ++k) {
            if (family.skipEvery > 0 && k % family.skipEvery == 0)
                continue;
            const double offset = k * family.spacing;
            const double half = std::sqrt(std::max(radius * radius - (offset - across) * (offset - across), 0.0));
            addLine(family, offset, along - half, along + half);
        }
    }

    std::vector<OverlayVertex> take() { return std::move(mOut); }

private:
    const Camera &mCamera;
    const FloorGridStyle &mStyle;
    Projector mProjector; // the frame computed once, not per point
    double mNear;
    std::vector<OverlayVertex> mOut;

    Vec3 floorPoint(const LineFamily &f, double offset, double t) const
    {
        return f.alongX ? Vec3(t, 0, offset) : Vec3(offset, 0, t);
    }

    double depth(const Vec3 &p) const { return (p - mCamera.eye).dot(mProjector.frame.forward); }

    /** Opacity at p: the distance fade times the fade of lines packed closer than ~5 pixels. */
    float alphaAt(const LineFamily &f, const Vec3 &p) const
    {
        const Vec2 q(p.x(), p.z());
        const double r = (q - mStyle.centre).norm() / mStyle.unit;
        const double distanceFade = 1.0 - smoothstep(mStyle.fadeStart, mStyle.fadeEnd, r);
        const Vec3 step = f.alongX ? Vec3(0, 0, f.spacing) : Vec3(f.spacing, 0, 0);
        const double gapPixels = (mProjector.project(p + step * 0.5) - mProjector.project(p - step * 0.5)).norm();
        const double densityFade = smoothstep(2.0, 5.0, gapPixels);
        return static_cast<float>(f.strength * distanceFade * densityFade);
    }

    void addLine(const LineFamily &f, double offset, double t0, double t1)
    {
        // Pieces of about one unit: the fades change slowly and are interpolated along each piece.
        const int pieces = std::max(1, static_cast<int>(std::ceil((t1 - t0) / mStyle.unit)));
        for (int i = 0; i < pieces; ++i) {
            Vec3 a = floorPoint(f, offset, t0 + (t1 - t0) * i / pieces);
            Vec3 b = floorPoint(f, offset, t0 + (t1 - t0) * (i + 1) / pieces);
            if (!clipToNear(a, b))
                continue;
            const float alphaA = alphaAt(f, a), alphaB = alphaAt(f, b);
            if (alphaA < 1e-3f && alphaB < 1e-3f)
                continue;
            appendFadedSegment(mOut, mProjector.project(a), mProjector.project(b), alphaA, alphaB, f.width,
                               mStyle.color);
        }
    }

    /** Cuts the segment at the near plane; false when it lies wholly behind it. */
    bool clipToNear(Vec3 &a, Vec3 &b) const
    {
        const double da = depth(a) - mNear, db = depth(b) - mNear;
        if (da < 0 && db < 0)
            return false;
        if (da < 0)
            a = a + (b - a) * (da / (da - db));
        else if (db < 0)
            b = b + (a - b) * (db / (db - da));
        return true;
    }
};

} // namespace

void appendFadedSegment(std::vector<OverlayVertex> &out, const Vec2 &a, const Vec2 &b, float alphaA, float alphaB,
                        double width, const Rgba &color)
{
    const Vec2 d = b - a;
    if (d.norm() < 1e-6)
        return;
    const double half = width / 2, extent = half + kFeather;
    const Vec2 n = Vec2(-d.y(), d.x()).normalized() * extent;
    const auto push = [&](const Vec2 &p, float alpha, double edge) {
        out.push_back({float(p.x()), float(p.y()), color.r, color.g, color.b, color.a * alpha, float(edge),
                       float(half)});
    };
    push(a + n, alphaA, extent);
    push(a - n, alphaA, -extent);
    push(b + n, alphaB, extent);
    push(b + n, alphaB, extent);
    push(a - n, alphaA, -extent);
    push(b - n, alphaB, -extent);
}

std::vector<OverlayVertex> floorGridVertices(const Camera &camera, const Viewport &viewport,
                                             const FloorGridStyle &style)
{
    if (camera.eye.y() <= 0 || !(style.unit > 0))
        return {};
    GridBuilder builder(camera, viewport, style);
    const double minor = style.unit / 4;
    // Minor lines skip the major positions, so the two never double up.
    for (bool alongX : {true, false}) {
        builder.addFamily({minor, 0.2, 1.0, alongX, 4});
        builder.addFamily({style.unit, 0.5, 1.25, alongX, 0});
    }
    return builder.take();
}

} // namespace linea
