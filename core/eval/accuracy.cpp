#include "eval/accuracy.h"

#include "eval/secondary.h"
#include "eval/upsidedown.h"

#include "solve/limblines.h"
#include "stroke/hermitefit.h"
#include "stroke/strokeprep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace linea {

namespace {

/**
 * Points of the line the case measures (indices into linePoints): the whole line, or for a
 * secondary case the points the bend moved.
 */
std::vector<size_t> measuredPoints(const Character &ch, const BendCase &c)
{
    const BodyLine &line = caseLine(ch, c);
    const auto start = linePoints(line, worldTransforms(ch.skeleton, c.start));
    const auto target = linePoints(line, worldTransforms(ch.skeleton, c.target));
    std::vector<size_t> all(start.size()), moved;
    for (size_t i = 0; i < start.size(); ++i) {
        all[i] = i;
        if (!c.primaryLine.empty() && (start[i] - target[i]).norm() > 1e-9 * std::max(ch.height, 1e-12))
            moved.push_back(i);
    }
    return moved.empty() ? all : moved;
}

/** Projected length of the bones between consecutive measured points of the line. */
double measuredLength(const std::vector<Vec2> &px, const std::vector<size_t> &points)
{
    double length = 0;
    for (size_t i = 0; i + 1 < points.size(); ++i)
        if (points[i + 1] == points[i] + 1)
            length += (px[points[i + 1]] - px[points[i]]).norm();
    return length;
}

/**
 * Mean on-screen distance of the joints riding with the line's ends (lineRiders) from where they
 * would be riding rigidly with their end joint as solved; nullopt when the line has none.
 */
std::optional<double> riderDistance(const Character &ch, const BendCase &c, const Pose &solved)
{
    const BodyLine &line = caseLine(ch, c);
    const std::vector<int> riders = lineRiders(ch.skeleton, line);
    if (riders.empty())
        return std::nullopt;
    const auto start = worldTransforms(ch.skeleton, c.start), got = worldTransforms(ch.skeleton, solved);
    const Projector projector(c.stroke.camera, c.stroke.viewport);
    // Each rider's end: the nearest ancestor that is one of the line's tip joints.
    double sum = 0;
    for (int r : riders) {
        int end = ch.skeleton.parents[r];
        while (end >= 0 && end != line.tips[0].joint && end != line.tips[1].joint)
            end = ch.skeleton.parents[end];
        if (end < 0)
            continue;
        const Vec3 local = start[end].rotation.conjugate() * (start[r].translation - start[end].translation);
        const Vec3 rigid = got[end].translation + got[end].rotation * local;
        sum += (projector.project(got[r].translation) - projector.project(rigid)).norm();
    }
    return sum / double(riders.size());
}

/** Bone-length-weighted mean angle (degrees) between projected bones and the curve's tangent. */
double meanTangentAngle(const std::vector<Vec2> &px, const ArcLengthCurve &curve)
{
    constexpr int kSamples = 256;
    double sum = 0, weight = 0;
    for (size_t i = 0; i + 1 < px.size(); ++i) {
        const Vec2 d = px[i + 1] - px[i];
        const double len = d.norm();
        if (len < 1e-9)
            continue;
        const Vec2 mid = 0.5 * (px[i] + px[i + 1]);
        double best = 1e300, bestW = 0;
        for (int k = 0; k <= kSamples; ++k) {
            const double w = double(k) / kSamples;
            const double dist = (curve.position(w) - mid).squaredNorm();
            if (dist < best) {
                best = dist;
                bestW = w;
            }
        }
        const Vec2 t = curve.derivative(bestW).normalized();
        const double c = std::clamp(std::abs(t.dot(d / len)), 0.0, 1.0);
        sum += len * std::acos(c);
        weight += len;
    }
    return weight > 0 ? sum / weight * 180.0 / M_PI : 0.0;
}

} // namespace

double percentile(std::vector<double> values, double p)
{
    if (values.empty())
        return 0;
    std::sort(values.begin(), values.end());
    const double pos = std::clamp(p, 0.0, 1.0) * double(values.size() - 1);
    const size_t lo = size_t(std::floor(pos)), hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (pos - double(lo)) * (values[hi] - values[lo]);
}

double strokeAdherence(const Character &ch, const BodyLine &line, const Pose &pose, const Stroke &stroke)
{
    const auto px = projectLine(ch.skeleton, pose, line, stroke.camera, stroke.viewport);
    const auto even = resamplePolyline(px, 64);
    const double length = polylineLength(resamplePolyline(stroke.points, 65));
    if (even.empty() || !(length > 0))
        return 0;
    double sum = 0;
    for (const Vec2 &p : even)
        sum += distanceToPolyline(p, stroke.points);
    return sum / double(even.size()) / length;
}

CaseFigures measureCase(const Character &ch, const BendCase &c, const Pose &solved, const std::string &solvedLine)
{
    CaseFigures f;
    const Skeleton &sk = ch.skeleton;
    const Camera &cam = c.stroke.camera;
    const Viewport &vp = c.stroke.viewport;
    const BodyLine &bodyLine = caseLine(ch, c);
    const std::vector<size_t> points = measuredPoints(ch, c);
    const auto target = projectLine(sk, c.target, bodyLine, cam, vp);
    const auto got = projectLine(sk, solved, bodyLine, cam, vp);
    const auto start = projectLine(sk, c.start, bodyLine, cam, vp);
    const double length = std::max(measuredLength(target, points), 1e-9);
    for (size_t i : points) {
        f.jointError += (got[i] - target[i]).norm();
        f.restJointError += (start[i] - target[i]).norm();
    }
    const double lineLength = std::max(polylineLength(target), 1e-9);
    f.lineJointError = f.jointError / (double(points.size()) * lineLength);
    f.restLineJointError = f.restJointError / (double(points.size()) * lineLength);
    f.jointError /= double(points.size()) * length;
    f.restJointError /= double(points.size()) * length;
    if (const auto detail = riderDistance(ch, c, solved)) {
        f.detailError = *detail / lineLength;
        f.hasDetail = true;
    }

    if (auto prepared = prepareStroke(c.stroke.points)) {
        const ArcLengthCurve curve(fitLoaCurve(prepared->samples));
        f.tangentExcess = meanTangentAngle(got, curve) - meanTangentAngle(target, curve);
    }
    f.adherence = strokeAdherence(ch, bodyLine, solved, c.stroke);
    f.lineRight = solvedLine == caseLine(ch, c).id;

    // Joints that must stay: for a limb line every joint but the ones below its first joint.
    if (c.limb) {
        std::vector<unsigned char> locked;
        limbLocks(sk, caseLine(ch, c).joints, locked);
        const auto before = worldPositions(sk, c.start), after = worldPositions(sk, solved);
        for (int j = 0; j < sk.size(); ++j)
            if (locked[j])
                f.outsideMove = std::max(f.outsideMove, (before[j] - after[j]).norm() / std::max(ch.height, 1e-12));
    }
    // Secondary strokes: nothing outside the chain they move moves, no shoulder shrugs into the head.
    if (!c.primaryLine.empty() && !solvedLine.empty()) {
        f.outsideMove = outsideChainMove(ch, solvedLine, c.primaryLine, c.start, solved);
        f.shoulderIntoHead = shoulderIntoHead(ch, c.start, c.target, solved);
    }
    return f;
}

AccuracySummary summarise(const std::vector<BendCase> &cases, const std::vector<CaseFigures> &figures)
{
    AccuracySummary s;
    std::vector<double> err, errScaled, errLine, tangent, adherence, ms;
    double detailSum = 0;
    int detailCount = 0;
    int right = 0;
    for (size_t i = 0; i < cases.size() && i < figures.size(); ++i) {
        const CaseFigures &f = figures[i];
        ++s.cases;
        if (cases[i].scale == 1.0) {
            err.push_back(f.jointError);
            errLine.push_back(f.lineJointError);
            tangent.push_back(f.tangentExcess);
        } else {
            errScaled.push_back(f.jointError);
        }
        adherence.push_back(f.adherence);
        ms.push_back(f.ms);
        if (f.hasDetail) {
            detailSum += f.detailError;
            ++detailCount;
        }
        if (cases[i].distinguishable) {
            ++s.distinguishable;
            right += f.lineRight ? 1 : 0;
        }
        if (f.restJointError > 0.01 && !(f.jointError < f.restJointError))
            ++s.worseThanRest;
        if (f.restLineJointError > 0.01 && !(f.jointError < f.restJointError))
            ++s.worseThanRestLine;
        s.outsideMoveMax = std::max(s.outsideMoveMax, f.outsideMove);
        s.shoulderIntoHead += f.shoulderIntoHead ? 1 : 0;
        s.turnedOverUnasked += f.turnedOverUnasked ? 1 : 0;
    }
    s.unscaled = int(err.size());
    s.scaled = int(errScaled.size());
    s.errMedian = percentile(err, 0.5);
    s.errP90 = percentile(err, 0.9);
    s.errLineMedian = percentile(errLine, 0.5);
    s.errLineP90 = percentile(errLine, 0.9);
    s.errScaledMedian = percentile(errScaled, 0.5);
    s.errScaledP90 = percentile(errScaled, 0.9);
    s.tangentExcess = percentile(tangent, 0.5);
    s.adherenceMedian = percentile(adherence, 0.5);
    s.adherenceP90 = percentile(adherence, 0.9);
    s.autoRight = s.distinguishable > 0 ? double(right) / s.distinguishable : 0.0;
    s.msMedian = percentile(ms, 0.5);
    s.detailError = detailCount > 0 ? detailSum / detailCount : 0.0;
    return s;
}

std::vector<CaseFigures> solveCases(StrokeSolver &solver, const Character &ch, const std::vector<BendCase> &cases,
                                    bool autoLine)
{
    std::vector<CaseFigures> out;
    out.reserve(cases.size());
    Pose solved;
    for (const BendCase &c : cases) {
        Stroke stroke = c.stroke;
        stroke.bodyLine = autoLine ? "auto" : caseLine(ch, c).id;
        const auto t0 = std::chrono::steady_clock::now();
        auto s = solver.solve(ch, stroke, c.start, c.primaryLine, solved);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        CaseFigures f = s ? measureCase(ch, c, solved, s->result.bodyLine) : measureCase(ch, c, c.start, "");
        if (s)
            f.turnedOverUnasked = turnedOverUnasked(ch, stroke, c.start, solved, s->result);
        f.ms = ms;
        out.push_back(f);
    }
    return out;
}

} // namespace linea
