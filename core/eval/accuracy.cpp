#include "eval/accuracy.h"

#include "eval/secondary.h"
#include "eval/upsidedown.h"

#include "solve/limblines.h"
#include "stroke/hermitefit.h"
#include "stroke/strokeprep.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace linea {

namespace {

/** Joints the case measures: the whole line, or for a secondary case the line's free joints. */
std::vector<int> measuredJoints(const Character &ch, const BendCase &c)
{
    const std::vector<int> &path = caseLine(ch, c).joints;
    if (c.primaryLine.empty())
        return path;
    const auto start = worldPositions(ch.skeleton, c.start), target = worldPositions(ch.skeleton, c.target);
    std::vector<int> moved;
    for (int j : path)
        if ((start[j] - target[j]).norm() > 1e-9 * std::max(ch.height, 1e-12))
            moved.push_back(j);
    return moved.empty() ? path : moved;
}

/** Projected length of the bones between consecutive measured joints of the line. */
double measuredLength(const std::vector<Vec2> &px, const std::vector<int> &joints, const Skeleton &sk)
{
    double length = 0;
    for (size_t i = 0; i + 1 < joints.size(); ++i)
        if (sk.parents[joints[i]] == joints[i + 1] || sk.parents[joints[i + 1]] == joints[i])
            length += (px[i + 1] - px[i]).norm();
    return length;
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

double strokeAdherence(const Character &ch, const std::vector<int> &joints, const Pose &pose, const Stroke &stroke)
{
    const auto px = projectJoints(ch.skeleton, pose, joints, stroke.camera, stroke.viewport);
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
    const std::vector<int> joints = measuredJoints(ch, c);
    const auto target = projectJoints(sk, c.target, joints, cam, vp);
    const auto got = projectJoints(sk, solved, joints, cam, vp);
    const auto start = projectJoints(sk, c.start, joints, cam, vp);
    const double length = std::max(measuredLength(target, joints, sk), 1e-9);
    for (size_t i = 0; i < joints.size(); ++i) {
        f.jointError += (got[i] - target[i]).norm();
        f.restJointError += (start[i] - target[i]).norm();
    }
    const auto line = projectJoints(sk, c.target, caseLine(ch, c).joints, cam, vp);
    f.lineJointError = f.jointError / (double(joints.size()) * std::max(polylineLength(line), 1e-9));
    f.restLineJointError = f.restJointError / (double(joints.size()) * std::max(polylineLength(line), 1e-9));
    f.jointError /= double(joints.size()) * length;
    f.restJointError /= double(joints.size()) * length;

    const std::vector<int> &path = caseLine(ch, c).joints;
    if (auto prepared = prepareStroke(c.stroke.points)) {
        const ArcLengthCurve curve(fitLoaCurve(prepared->samples));
        f.tangentExcess = meanTangentAngle(projectJoints(sk, solved, path, cam, vp), curve) -
                          meanTangentAngle(projectJoints(sk, c.target, path, cam, vp), curve);
    }
    f.adherence = strokeAdherence(ch, path, solved, c.stroke);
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
