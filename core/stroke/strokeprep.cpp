#include "stroke/strokeprep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace linea {

namespace {

std::string formatPx(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

// Keeps a point only when it is farther than jitterPx from the last kept one: duplicates and
// the sub-pixel tremble of a tablet add nothing but noise to the tangents.
std::vector<Vec2> dropJitter(std::span<const Vec2> points, double jitterPx)
{
    std::vector<Vec2> kept;
    kept.reserve(std::min<size_t>(points.size(), 1 << 16));
    kept.push_back(points.front());
    const double minSq = jitterPx * jitterPx;
    for (size_t i = 1; i < points.size(); ++i)
        if ((points[i] - kept.back()).squaredNorm() > minSq)
            kept.push_back(points[i]);
    // The last input point is the stroke's extremity: keep it even when it is jitter-close.
    if (kept.size() > 1 && kept.back() != points.back())
        kept.back() = points.back();
    else if (kept.size() == 1 && points.back() != kept.front())
        kept.push_back(points.back());
    return kept;
}

std::vector<Vec2> decimate(std::vector<Vec2> points, int maxPoints)
{
    if (static_cast<int>(points.size()) <= maxPoints)
        return points;
    std::vector<Vec2> out(maxPoints);
    const double step = double(points.size() - 1) / double(maxPoints - 1);
    for (int i = 0; i < maxPoints; ++i)
        out[i] = points[std::min(points.size() - 1, size_t(std::llround(i * step)))];
    return out;
}

} // namespace

double polylineLength(std::span<const Vec2> points)
{
    double length = 0;
    for (size_t i = 1; i < points.size(); ++i)
        length += (points[i] - points[i - 1]).norm();
    return length;
}

size_t cutCorners(std::span<const Vec2> in, std::span<Vec2> out)
{
    if (in.size() < 3) {
        std::copy(in.begin(), in.end(), out.begin());
        return in.size();
    }
    size_t next = 0;
    out[next++] = in.front();
    for (size_t i = 0; i + 1 < in.size(); ++i) {
        out[next++] = 0.75 * in[i] + 0.25 * in[i + 1];
        out[next++] = 0.25 * in[i] + 0.75 * in[i + 1];
    }
    out[next++] = in.back();
    return next;
}

double distanceToPolyline(const Vec2 &p, std::span<const Vec2> polyline)
{
    if (polyline.empty())
        return std::numeric_limits<double>::infinity();
    double best = (p - polyline[0]).squaredNorm();
    for (size_t i = 1; i < polyline.size(); ++i) {
        const Vec2 a = polyline[i - 1], d = polyline[i] - a;
        const double len2 = d.squaredNorm();
        const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, (p - (a + t * d)).squaredNorm());
    }
    return std::sqrt(best);
}

std::vector<Vec2> resamplePolyline(std::span<const Vec2> points, int n)
{
    std::vector<Vec2> out;
    if (points.empty() || n < 1)
        return out;
    out.resize(n, points.front());
    const double length = polylineLength(points);
    if (points.size() < 2 || n < 2 || !(length > 0))
        return out;
    // Walk the polyline once, emitting a sample every length/(n-1) pixels of arc.
    size_t seg = 1;
    double segStart = 0, segLen = (points[1] - points[0]).norm();
    for (int k = 0; k < n; ++k) {
        const double s = length * k / (n - 1);
        while (seg + 1 < points.size() && segStart + segLen < s) {
            segStart += segLen;
            ++seg;
            segLen = (points[seg] - points[seg - 1]).norm();
        }
        const double t = segLen > 0 ? std::clamp((s - segStart) / segLen, 0.0, 1.0) : 1.0;
        out[k] = points[seg - 1] + t * (points[seg] - points[seg - 1]);
    }
    out.front() = points.front();
    out.back() = points.back();
    return out;
}

Expected<PreparedStroke> prepareStroke(std::span<const Vec2> points, const StrokePrepOptions &options)
{
    if (points.empty())
        return makeError("stroke has no points; draw a line");
    if (points.size() > kMaxStrokePoints)
        return makeError("stroke has " + std::to_string(points.size()) + " points; Linea takes strokes of up to " +
                         std::to_string(kMaxStrokePoints));
    for (size_t i = 0; i < points.size(); ++i)
        if (!points[i].allFinite())
            return makeError("stroke point " + std::to_string(i + 1) + " is not a finite number");
    if (points.size() == 1)
        return makeError("stroke has 1 point; draw a longer line");

    std::vector<Vec2> kept = decimate(dropJitter(points, options.jitterPx), std::max(options.maxInputPoints, 2));
    if (kept.size() < 2)
        return makeError("stroke has 1 distinct point; draw a longer line");
    const double length = polylineLength(kept);
    if (!(length >= options.minLengthPx))
        return makeError("stroke is " + formatPx(length) + " px long; draw a line of at least " +
                         formatPx(options.minLengthPx) + " px");

    PreparedStroke out;
    out.length = length;
    out.keptPoints = static_cast<int>(kept.size());
    out.samples = resamplePolyline(kept, std::max(options.sampleCount, 3));
    return out;
}

} // namespace linea
