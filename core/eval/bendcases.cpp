#include "eval/bendcases.h"

#include "anim/contacts.h"
#include "solve/limblines.h"
#include "stroke/strokeprep.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace linea {

namespace {

constexpr double kDeg = M_PI / 180.0;

/** A line's nodes as joints: its joints, with -1 for each tip (BodyLine::tips) around them. */
std::vector<int> nodeJoints(const BodyLine &line)
{
    std::vector<int> nodes;
    if (line.tips[0].present())
        nodes.push_back(-1);
    nodes.insert(nodes.end(), line.joints.begin(), line.joints.end());
    if (line.tips[1].present())
        nodes.push_back(-1);
    return nodes;
}

std::vector<Vec3> nodePositions(const Skeleton &sk, const BodyLine &line, const Pose &pose)
{
    return linePoints(line, worldTransforms(sk, pose));
}

int lcaNode(const Skeleton &sk, const std::vector<int> &path)
{
    for (int k = 0; k < int(path.size()); ++k) {
        if (path[k] < 0)
            continue; // a tip hangs from its neighbour
        const int p = sk.parents[path[k]];
        const bool up = k + 1 < int(path.size()) && path[k + 1] >= 0 && p == path[k + 1];
        const bool down = k > 0 && path[k - 1] >= 0 && p == path[k - 1];
        if (!up && !down)
            return k;
    }
    return 0;
}

/** Path nodes of the line's two extremity joints (its ends on a rig without a humanoid map). */
std::pair<int, int> extremityNodes(const Character &ch, const std::vector<int> &path)
{
    int first = 0, last = int(path.size()) - 1;
    if (!ch.humanoid)
        return {first, last};
    std::vector<int> found;
    for (int k = 0; k < int(path.size()); ++k)
        for (int j : ch.humanoid->extremities)
            if (path[k] == j)
                found.push_back(k);
    if (found.size() >= 2)
        return {found.front(), found.back()};
    return {first, last};
}

/** Joints that may turn when `locked` joints must stay: none of their descendants is locked. */
std::vector<unsigned char> freeJoints(const Skeleton &sk, const std::vector<unsigned char> &locked)
{
    std::vector<unsigned char> belowLocked(sk.size(), 0);
    for (int j = sk.size() - 1; j >= 0; --j) {
        if (locked[j])
            belowLocked[j] = 1;
        if (belowLocked[j] && sk.parents[j] >= 0)
            belowLocked[sk.parents[j]] = 1;
    }
    std::vector<unsigned char> free(sk.size());
    for (int j = 0; j < sk.size(); ++j)
        free[j] = belowLocked[j] ? 0 : 1;
    return free;
}

/** Length of the bone between nodes a and b of a line's points. */
double boneLength(const std::vector<Vec3> &points, int a, int b) { return (points[a] - points[b]).norm(); }

/**
 * Turning angles for a C or S bend of `total` radians along the path: the curvature is spread
 * evenly over the line's arc length (each node turns in proportion to half the in-plane length
 * of its two bones, so short offsets such as the pelvis turn little), times a random weight per
 * node; an S flips sign at the middle of the nodes' span.
 */
std::vector<double> spreadBend(const std::vector<int> &nodes, const std::vector<double> &arc, double total,
                               bool sShape, std::mt19937 &rng)
{
    std::vector<double> turning(arc.size(), 0.0);
    if (nodes.empty())
        return turning;
    std::uniform_real_distribution<double> weight(0.6, 1.4);
    std::vector<double> w(nodes.size());
    double sum = 0;
    for (size_t i = 0; i < nodes.size(); ++i)
        sum += (w[i] = weight(rng) * arc[nodes[i]]);
    if (!(sum > 0))
        return turning;
    const double sign = (rng() % 2) ? 1.0 : -1.0;
    double before = 0, all = 0;
    for (int k : nodes)
        all += arc[k];
    for (size_t i = 0; i < nodes.size(); ++i) {
        const bool second = before + 0.5 * arc[nodes[i]] > 0.5 * all;
        before += arc[nodes[i]];
        turning[nodes[i]] = (sShape && second ? -sign : sign) * total * w[i] / sum;
    }
    return turning;
}

/** Per line node, half the in-plane length of its two bones (about `axis`). */
std::vector<double> nodeArc(const std::vector<Vec3> &points, const Vec3 &axis)
{
    std::vector<double> arc(points.size(), 0.0);
    for (size_t k = 0; k + 1 < points.size(); ++k) {
        const Vec3 d = points[k + 1] - points[k];
        const double len = (d - d.dot(axis) * axis).norm();
        arc[k] += 0.5 * len;
        arc[k + 1] += 0.5 * len;
    }
    return arc;
}

struct CaseView {
    ViewKind view;
    Camera camera;
};

/** In-plane share of a line's length seen from a camera (1: across the view, 0: end-on). */
double inPlaneShare(const std::vector<Vec3> &points, const Camera &camera)
{
    const Vec3 a = viewingPlaneAxis(camera);
    double all = 0, in = 0;
    for (size_t k = 0; k + 1 < points.size(); ++k) {
        const Vec3 d = points[k + 1] - points[k];
        all += d.norm();
        in += (d - d.dot(a) * a).norm();
    }
    return all > 0 ? in / all : 0.0;
}

CaseView randomView(const Character &ch, const BendCaseOptions &o, std::mt19937 &rng);

/** A random view that sees a line (its points) mostly in its plane: a line seen end-on is not drawn from there. */
CaseView drawableView(const Character &ch, const BendCaseOptions &o, std::mt19937 &rng,
                      const std::vector<Vec3> &points)
{
    CaseView v = randomView(ch, o, rng);
    for (int tries = 0; tries < 20 && inPlaneShare(points, v.camera) < o.minInPlaneShare; ++tries)
        v = randomView(ch, o, rng);
    return v;
}

CaseView randomView(const Character &ch, const BendCaseOptions &o, std::mt19937 &rng)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const ViewKind view = static_cast<ViewKind>(rng() % kViewKindCount);
    const int side = (rng() % 2) ? 1 : -1;
    const double elevation = o.maxElevationDeg * unit(rng);
    const double size = std::max(ch.height, 1e-6);
    return {view, viewCamera(restCentre(ch), restFacing(ch), view, side, elevation, o.distanceHeights * size)};
}

/** Fills stroke, distinguishable, scale and reversal of a case whose target, line and camera are set. */
void traceCase(const Character &ch, BendCase &c, const Camera &camera, double scale, bool reversed,
               const BendCaseOptions &o, std::mt19937 &rng)
{
    const BodyLine &line = caseLine(ch, c);
    const auto target = projectLine(ch.skeleton, c.target, line, camera, o.viewport);
    TraceStyle style = o.trace;
    style.scale = scale;
    style.reversed = reversed;
    c.scale = scale;
    c.reversed = reversed;
    c.stroke.camera = camera;
    c.stroke.viewport = o.viewport;
    c.stroke.bodyLine = "auto";
    c.stroke.points = traceThrough(target, style, rng);
    const double length = polylineLength(target);
    c.distinguishable = !(c.limb && reversed);
    // Two limbs that lie on each other as posed now (the legs from the side) are one on screen:
    // whichever was bent, Auto cannot tell which one the stroke meant.
    for (int other = 0; c.limb && other < int(ch.limbLines.size()); ++other) {
        if (other == c.line)
            continue;
        const auto mine = projectLine(ch.skeleton, c.start, line, camera, o.viewport);
        const auto px = projectLine(ch.skeleton, c.start, ch.limbLines[other], camera, o.viewport);
        if (polylineDistance(px, mine) < 0.05 * polylineLength(mine))
            c.distinguishable = false;
    }
    for (int other = 0; !c.limb && other < int(ch.bodyLines.size()); ++other) {
        if (other == c.line)
            continue;
        const auto px = projectLine(ch.skeleton, c.target, ch.bodyLines[other], camera, o.viewport);
        if (polylineDistance(px, target) < 0.02 * length)
            c.distinguishable = false;
    }
}

double randomScale(const BendCaseOptions &o, std::mt19937 &rng)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    if (unit(rng) >= o.scaledFraction)
        return 1.0;
    return (rng() % 2) ? o.scaleUp : o.scaleDown;
}

} // namespace

std::vector<double> bendAngles(const Skeleton &skeleton, const std::vector<int> &path,
                               const std::vector<double> &turning, double lcaTilt)
{
    std::vector<double> angles(skeleton.size(), 0.0);
    const int lca = lcaNode(skeleton, path);
    for (int k = 0; k < int(path.size()) && k < int(turning.size()); ++k) {
        if (k == lca || path[k] < 0)
            continue;
        // Before the common ancestor the joint at node k turns the part of the line before k, so
        // the turning seen walking the path is the opposite of its rotation; after it, the same.
        angles[path[k]] = k < lca ? -turning[k] : turning[k];
    }
    angles[path[lca]] = lcaTilt;
    return angles;
}

double polylineDistance(const std::vector<Vec2> &a, const std::vector<Vec2> &b, int samples)
{
    if (a.size() < 2 || b.size() < 2)
        return 1e300;
    const auto ra = resamplePolyline(a, samples), rb = resamplePolyline(b, samples);
    double sum = 0;
    for (const Vec2 &p : ra)
        sum += distanceToPolyline(p, b);
    for (const Vec2 &p : rb)
        sum += distanceToPolyline(p, a);
    return sum / (2.0 * samples);
}

namespace {

// A bend that takes a joint under the floor is a pose nobody keys (the solver's floor forbids
// it): the whole target goes up until its lowest joint is on the floor. A foot's joints stand on
// the floor at their rest heights (anim/contacts.h): an ankle at y = 0 has its heel through it.
double lowestOverFloor(const Character &ch, const Pose &pose)
{
    const std::vector<double> floor = footStandingHeights(ch);
    const auto world = worldPositions(ch.skeleton, pose);
    double lowest = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < world.size(); ++j)
        lowest = std::min(lowest, world[j].y() - floor[j]);
    return lowest;
}

void liftOntoFloor(const Character &ch, Pose &target)
{
    target.root.y() -= std::min(0.0, lowestOverFloor(ch, target));
}

bool belowFloor(const Character &ch, const Pose &pose, double tolerance)
{
    return lowestOverFloor(ch, pose) < -tolerance;
}

} // namespace

std::vector<BendCase> makeBendCases(const Character &ch, int count, unsigned seed, const BendCaseOptions &o)
{
    std::vector<BendCase> cases;
    if (ch.bodyLines.empty())
        return cases;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
    const Skeleton &sk = ch.skeleton;
    const Pose rest = Pose::rest(sk);
    for (int i = 0; i < count; ++i) {
        BendCase c;
        c.line = i % int(ch.bodyLines.size());
        const std::vector<int> path = nodeJoints(ch.bodyLines[c.line]);
        const std::vector<Vec3> restPts = nodePositions(sk, ch.bodyLines[c.line], rest);
        const CaseView v = drawableView(ch, o, rng, restPts);
        c.view = v.view;
        const int lca = lcaNode(sk, path);
        const auto [first, last] = extremityNodes(ch, path);
        std::vector<int> nodes;
        for (int k = first; k <= last; ++k)
            if (k != lca && k > 0 && k + 1 < int(path.size()) && path[k] >= 0 &&
                boneLength(restPts, k - 1, k) > 1e-9 && boneLength(restPts, k, k + 1) > 1e-9)
                nodes.push_back(k);
        c.sShape = rng() % 2;
        c.bendDeg = o.minBendDeg + (o.maxBendDeg - o.minBendDeg) * unit(rng);
        const Vec3 axis = viewingPlaneAxis(v.camera);
        const auto turning = spreadBend(nodes, nodeArc(restPts, axis), c.bendDeg * kDeg, c.sShape, rng);
        const double tilt = o.tiltDeg * kDeg * sym(rng);
        const ViewFrame frame = viewFrame(v.camera);
        const Vec3 shift = o.rootShift * ch.height * (sym(rng) * frame.right + sym(rng) * frame.up);
        c.start = rest;
        c.target = rotateAboutAxis(sk, rest, viewingPlaneAxis(v.camera), bendAngles(sk, path, turning, tilt), shift);
        if (o.aboveFloor)
            liftOntoFloor(ch, c.target);
        const double scale = randomScale(o, rng);
        const bool reversed = unit(rng) < o.reversedFraction;
        traceCase(ch, c, v.camera, scale, reversed, o, rng);
        cases.push_back(std::move(c));
    }
    return cases;
}

std::vector<BendCase> makeSecondaryCases(const Character &ch, int count, unsigned seed, const BendCaseOptions &o)
{
    std::vector<BendCase> cases;
    if (!ch.humanoid)
        return cases;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
    const Skeleton &sk = ch.skeleton;
    const Pose rest = Pose::rest(sk);
    int attempts = 0;
    while (int(cases.size()) < count && attempts++ < 20 * count) {
        const char *primaryId = (rng() % 2) ? "head-left_foot" : "head-right_foot";
        const BodyLine *primary = ch.findBodyLine(primaryId);
        if (!primary)
            return cases;
        // The start: rest, or rest bent along the primary line from a random view.
        Pose start = rest;
        if (rng() % 2) {
            const CaseView pv = randomView(ch, o, rng);
            std::vector<int> nodes;
            const std::vector<int> primaryNodes = nodeJoints(*primary);
            const auto [first, last] = extremityNodes(ch, primaryNodes);
            const int lca = lcaNode(sk, primaryNodes);
            for (int k = std::max(first, 1); k <= last && k + 1 < int(primaryNodes.size()); ++k)
                if (k != lca && primaryNodes[k] >= 0)
                    nodes.push_back(k);
            const auto turning =
                spreadBend(nodes, nodeArc(nodePositions(sk, *primary, rest), viewingPlaneAxis(pv.camera)),
                           (20 + 40 * unit(rng)) * kDeg, rng() % 2, rng);
            start = rotateAboutAxis(sk, rest, viewingPlaneAxis(pv.camera),
                                    bendAngles(sk, primaryNodes, turning, 0.0));
            if (o.aboveFloor)
                liftOntoFloor(ch, start);
        }
        std::vector<unsigned char> locked(sk.size(), 0);
        for (int j : primary->joints)
            locked[j] = 1;
        for (int j : lineRiders(sk, *primary))
            locked[j] = 1; // as the solver locks them (StrokeSolver::buildCandidates)
        const auto free = freeJoints(sk, locked);
        BendCase c;
        c.line = int(rng() % ch.bodyLines.size());
        if (ch.bodyLines[c.line].id == primaryId)
            continue;
        const std::vector<int> path = nodeJoints(ch.bodyLines[c.line]);
        const std::vector<Vec3> startPts = nodePositions(sk, ch.bodyLines[c.line], start);
        const std::vector<Vec3> restPts = nodePositions(sk, ch.bodyLines[c.line], rest);
        const auto [first, last] = extremityNodes(ch, path);
        std::vector<int> nodes;
        for (int k = std::max(first, 1); k <= last && k + 1 < int(path.size()); ++k)
            if (path[k] >= 0 && free[path[k]] && boneLength(restPts, k - 1, k) > 1e-9 &&
                boneLength(restPts, k, k + 1) > 1e-9)
                nodes.push_back(k);
        if (nodes.size() < 2)
            continue;
        const CaseView v = randomView(ch, o, rng);
        if (inPlaneShare(startPts, v.camera) < o.minInPlaneShare)
            continue;
        c.view = v.view;
        c.sShape = rng() % 2;
        c.bendDeg = o.minBendDeg + (o.maxBendDeg - o.minBendDeg) * unit(rng);
        const auto turning = spreadBend(nodes, nodeArc(startPts, viewingPlaneAxis(v.camera)),
                                        c.bendDeg * kDeg, c.sShape, rng);
        c.start = start;
        c.target = rotateAboutAxis(sk, start, viewingPlaneAxis(v.camera), bendAngles(sk, path, turning, 0.0));
        // A secondary stroke never moves the root, so a bend under the floor cannot be lifted
        // onto it as a line of action's is: nobody keys it, and the floor forbids it.
        if (o.aboveFloor && belowFloor(ch, c.target, 1e-4 * ch.height))
            continue;
        c.primaryLine = primaryId;
        c.stroke.kind = StrokeKind::Secondary;
        traceCase(ch, c, v.camera, 1.0, unit(rng) < o.reversedFraction, o, rng);
        cases.push_back(std::move(c));
    }
    return cases;
}

const BodyLine &caseLine(const Character &character, const BendCase &c)
{
    return c.limb ? character.limbLines[c.line] : character.bodyLines[c.line];
}

std::vector<BendCase> makeLimbCases(const Character &ch, int count, unsigned seed, const BendCaseOptions &o)
{
    std::vector<BendCase> cases;
    if (ch.limbLines.empty())
        return cases;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Skeleton &sk = ch.skeleton;
    const Pose rest = Pose::rest(sk);
    for (int i = 0; i < count; ++i) {
        BendCase c;
        c.limb = true;
        c.line = i % int(ch.limbLines.size());
        const std::vector<int> path = nodeJoints(ch.limbLines[c.line]);
        const std::vector<Vec3> restPts = nodePositions(sk, ch.limbLines[c.line], rest);
        const CaseView v = drawableView(ch, o, rng, restPts);
        c.view = v.view;
        // Every joint of the limb that may turn (the first one too, unless it carries joints off
        // the limb) takes part of the bend; the first joint's turn swings the whole limb.
        std::vector<unsigned char> locked;
        limbLocks(sk, ch.limbLines[c.line].joints, locked);
        const auto free = freeJoints(sk, locked);
        std::vector<int> nodes;
        for (int k = 0; k + 1 < int(path.size()); ++k)
            if (path[k] >= 0 && free[path[k]] && boneLength(restPts, k, k + 1) > 1e-9)
                nodes.push_back(k);
        c.sShape = rng() % 2;
        c.bendDeg = o.minBendDeg + (o.maxBendDeg - o.minBendDeg) * unit(rng);
        const Vec3 axis = viewingPlaneAxis(v.camera);
        const auto turning = spreadBend(nodes, nodeArc(restPts, axis), c.bendDeg * kDeg, c.sShape, rng);
        std::vector<double> angles(sk.size(), 0.0);
        for (int k : nodes)
            angles[path[k]] = turning[k];
        c.start = rest;
        c.target = rotateAboutAxis(sk, rest, axis, angles);
        const double scale = randomScale(o, rng);
        const bool reversed = unit(rng) < o.reversedFraction;
        traceCase(ch, c, v.camera, scale, reversed, o, rng);
        cases.push_back(std::move(c));
    }
    return cases;
}

} // namespace linea
