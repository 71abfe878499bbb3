#include "eval/upsidedown.h"

#include "eval/tracing.h"
#include "solve/bodylinechoice.h"
#include "stroke/strokeprep.h"
#include "skeleton/hierarchy.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

/** Outward direction of the stroke at its first (atEnd false) or last end, over 15 % of its length. */
Vec2 outward(const std::vector<Vec2> &points, bool atEnd)
{
    const std::vector<Vec2> even = resamplePolyline(points, 41);
    if (even.size() < 7)
        return Vec2::Zero();
    const size_t n = even.size() - 1;
    return atEnd ? Vec2(even[n] - even[n - 6]) : Vec2(even[0] - even[6]);
}

/** A cubic curve from a to b, its inner control points pushed sideways by bendA and bendB x its length. */
std::vector<Vec2> cubic(const Vec2 &a, const Vec2 &b, double bendA, double bendB)
{
    const Vec2 d = b - a, n(-d.y(), d.x());
    const Vec2 c1 = a + d / 3.0 + bendA * n, c2 = a + 2.0 * d / 3.0 + bendB * n;
    std::vector<Vec2> out;
    for (int i = 0; i <= 24; ++i) {
        const double t = i / 24.0, u = 1 - t;
        out.push_back(u * u * u * a + 3 * u * u * t * c1 + 3 * u * t * t * c2 + t * t * t * b);
    }
    return out;
}

struct ScreenBox {
    Vec2 lo, hi;
    double height() const { return std::max(hi.y() - lo.y(), 1.0); }
    Vec2 centre() const { return 0.5 * (lo + hi); }
};

ScreenBox restBox(const Character &ch, const Camera &camera, const Viewport &viewport)
{
    const Projector projector(camera, viewport);
    ScreenBox box{Vec2::Constant(1e300), Vec2::Constant(-1e300)};
    for (const Vec3 &p : worldPositions(ch.skeleton, Pose::rest(ch.skeleton))) {
        const Vec2 q = projector.project(p);
        box.lo = box.lo.cwiseMin(q);
        box.hi = box.hi.cwiseMax(q);
    }
    return box;
}

/** The two ends of a stroke drawn at `place` (pixels). */
std::pair<Vec2, Vec2> strokeEnds(const Character &ch, RandomStrokePlace place, const Camera &camera,
                                 const Viewport &viewport, std::mt19937 &rng)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
    const ScreenBox box = restBox(ch, camera, viewport);
    const double h = box.height();
    const Vec2 size = box.hi - box.lo;
    auto inBox = [&](double grow) {
        return Vec2(box.lo.x() - grow * size.x() + (1 + 2 * grow) * size.x() * unit(rng),
                    box.lo.y() - grow * size.y() + (1 + 2 * grow) * size.y() * unit(rng));
    };
    switch (place) {
    case RandomStrokePlace::Over: {
        const Vec2 a = inBox(0.1);
        Vec2 b = inBox(0.1);
        for (int tries = 0; tries < 10 && (b - a).norm() < 0.25 * h; ++tries)
            b = inBox(0.1);
        return {a, b};
    }
    case RandomStrokePlace::HeadFoot: {
        const Projector projector(camera, viewport);
        const auto rest = worldPositions(ch.skeleton, Pose::rest(ch.skeleton));
        const HumanoidMap &map = *ch.humanoid;
        const int head = extremityTip(ch.skeleton, map.joint(Extremity::Head));
        const int foot = map.joint(rng() % 2 ? Extremity::LeftFoot : Extremity::RightFoot);
        const Vec2 jitter = 0.08 * h * Vec2(sym(rng), sym(rng)), jitter2 = 0.08 * h * Vec2(sym(rng), sym(rng));
        return {projector.project(rest[head]) + jitter, projector.project(rest[foot]) + jitter2};
    }
    case RandomStrokePlace::Beside: {
        const double side = rng() % 2 ? 1.0 : -1.0;
        const double x = box.centre().x() + side * (0.5 * size.x() + (0.2 + 0.6 * unit(rng)) * h);
        const double y = box.lo.y() + size.y() * unit(rng), half = 0.5 * (0.4 + 0.6 * unit(rng)) * h;
        const double tilt = 0.5 * sym(rng);
        const Vec2 d(half * std::sin(tilt), half * std::cos(tilt));
        return {Vec2(x, y) - d, Vec2(x, y) + d};
    }
    case RandomStrokePlace::Anywhere:
        break;
    }
    const Vec2 a = inBox(0.5);
    const double angle = 2 * M_PI * unit(rng), length = (0.3 + unit(rng)) * h;
    return {a, a + length * Vec2(std::cos(angle), std::sin(angle))};
}

} // namespace

double torsoTurnDeg(const Character &ch, const Pose &a, const Pose &b)
{
    if (!ch.humanoid)
        return 0;
    const int root = ch.humanoid->root, head = ch.humanoid->joint(Extremity::Head);
    if (root < 0 || head < 0)
        return 0;
    const auto pa = worldPositions(ch.skeleton, a), pb = worldPositions(ch.skeleton, b);
    const Vec3 da = pa[head] - pa[root], db = pb[head] - pb[root];
    if (da.norm() < 1e-12 || db.norm() < 1e-12)
        return 0;
    return std::acos(std::clamp(da.normalized().dot(db.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

bool strokeAsksToTurnOver(const Character &ch, const Stroke &stroke, const Pose &start, const StrokeResult &result)
{
    const BodyLine *line = ch.findBodyLine(result.bodyLine);
    if (!ch.humanoid || !line || line->joints.empty())
        return true; // nothing to tell by: never counted as a failure
    const Skeleton &sk = ch.skeleton;
    const HumanoidMap &map = *ch.humanoid;
    const Projector projector(stroke.camera, stroke.viewport);
    const auto world = worldPositions(sk, start);
    Vec2 up = projector.project(world[map.joint(Extremity::Head)]) - projector.project(world[map.root]);
    if (up.norm() < 1.0)
        up = Vec2(0, -1);
    // Both ends, not the one the solve gave the head: which end that is, is the solve's choice,
    // and the end it chose of a stroke drawn straight up points down by construction.
    const double first = outward(stroke.points, false).dot(up), last = outward(stroke.points, true).dot(up);
    auto isEnd = [&](Extremity e) {
        const int j = map.joint(e);
        return isAncestorOrSelf(sk, j, line->joints.front()) || isAncestorOrSelf(sk, j, line->joints.back());
    };
    if (isEnd(Extremity::Head))
        return first < 0 && last < 0; // a hook both ways: the head hangs whichever end it takes
    if (isEnd(Extremity::LeftFoot) || isEnd(Extremity::RightFoot))
        return first > 0 && last > 0; // both ends rise: the feet go up whichever end they take
    return false; // hand to hand: nothing in the stroke says where the torso goes
}

bool turnedOverUnasked(const Character &ch, const Stroke &stroke, const Pose &start, const Pose &solved,
                       const StrokeResult &result)
{
    return torsoTurnDeg(ch, start, solved) > kTurnedOverDeg && !strokeAsksToTurnOver(ch, stroke, start, result);
}

std::vector<Stroke> randomStrokes(const Character &ch, int count, unsigned seed, const Viewport &viewport)
{
    std::vector<Stroke> strokes;
    if (!ch.humanoid)
        return strokes;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
    const double size = std::max(ch.height, 1e-6);
    for (int i = 0; i < count; ++i) {
        Stroke s;
        const ViewKind view = static_cast<ViewKind>(rng() % kViewKindCount);
        const int side = (rng() % 2) ? 1 : -1;
        s.camera = viewCamera(restCentre(ch), restFacing(ch), view, side, 20 * unit(rng), 2.4 * size);
        s.viewport = viewport;
        s.kind = i % 4 == 3 ? StrokeKind::Secondary : StrokeKind::LineOfAction;
        const auto place = static_cast<RandomStrokePlace>(i % kRandomStrokePlaces);
        auto [a, b] = strokeEnds(ch, place, s.camera, viewport, rng);
        TraceStyle style;
        style.reversed = rng() % 2; // top to bottom or bottom to top
        s.points = traceThrough(cubic(a, b, 0.4 * sym(rng), 0.4 * sym(rng)), style, rng);
        strokes.push_back(std::move(s));
    }
    return strokes;
}

TurnOverCount countTurnOvers(StrokeSolver &solver, const Character &ch, const std::vector<Stroke> &strokes,
                             bool pickedLines, unsigned seed)
{
    TurnOverCount count;
    if (ch.bodyLines.empty())
        return count;
    std::mt19937 rng(seed);
    const Pose rest = Pose::rest(ch.skeleton);
    Pose solved;
    for (Stroke stroke : strokes) {
        const bool secondary = stroke.kind == StrokeKind::Secondary;
        const std::string primary = !secondary ? "" : rng() % 2 ? "head-left_foot" : "head-right_foot";
        stroke.bodyLine = pickedLines ? ch.bodyLines[rng() % ch.bodyLines.size()].id : "auto";
        auto r = solver.solve(ch, stroke, rest, primary, solved);
        if (!r) {
            ++count.refused;
            continue;
        }
        ++count.solved;
        if (torsoTurnDeg(ch, rest, solved) > kTurnedOverDeg) {
            ++count.turnedOver;
            if (!strokeAsksToTurnOver(ch, stroke, rest, r->result))
                ++count.unasked;
        }
    }
    return count;
}

} // namespace linea
