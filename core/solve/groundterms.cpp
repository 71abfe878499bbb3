// PoseSolver's floor and pin terms of problem (1) (issue 13): the paper's first future work (§7),
// "a foot or hand placement IK target ... an additional constraint in problem (1)". Every joint
// that moves with the line is watched: one going under the floor (y < 0; a foot's joints: under
// their rest height, the heel being under the ankle) pays a steep one-sided penalty, and a held joint (a pin on the line, or riding with it) pays for leaving its place in
// the viewing plane, the only directions the line's unknowns can move it.
#include "solve/posesolver.h"

#include <algorithm>
#include <cmath>

namespace linea {

void PoseSolver::preparePoints(const LineProblem &problem, LineSetup &setup)
{
    setup.points.clear();
    const Skeleton &sk = *problem.skeleton;
    if (!problem.floor && problem.held.empty() && problem.tethers.empty())
        return;
    setup.pointScale = 1.0 / std::max(problem.height, 1e-9);
    mNodeOf.assign(sk.size(), -1);
    for (int k = 0; k < setup.nodeCount; ++k)
        if (!setup.tip[k])
            mNodeOf[setup.joint[k]] = k;
    auto pointOf = [&](int j) {
        LineSetup::Point p;
        p.joint = j;
        for (int a = j; a >= 0; a = sk.parents[a])
            if (mNodeOf[a] >= 0) {
                p.anchor = mNodeOf[a];
                break;
            }
        const Vec3 at = problem.startWorld[j].translation;
        p.offset = p.anchor >= 0 ? Vec3(at - setup.start[p.anchor]) : at;
        return p;
    };
    // A joint that neither the line's angles nor the root can move is left out: nothing the
    // solve does changes it (the hips when a secondary arm line is drawn).
    auto moves = [&](const LineSetup::Point &p) {
        if (setup.moveRoot)
            return true;
        for (int k = p.anchor; k >= 0; k = setup.parentNode[k])
            if (setup.slot[k] >= 0 && setup.slotFree[setup.slot[k]])
                return true;
        return false;
    };
    if (problem.floor)
        for (int j = 0; j < sk.size(); ++j) {
            if (!problem.floorSkip.empty() && problem.floorSkip[j])
                continue;
            LineSetup::Point p = pointOf(j);
            p.floor = problem.floorHeights.empty() ? 0.0 : problem.floorHeights[j];
            if (moves(p))
                setup.points.push_back(p);
        }
    for (const auto &[joint, target] : problem.held) {
        if (joint < 0 || joint >= sk.size())
            continue;
        LineSetup::Point p = pointOf(joint);
        p.kind = LineSetup::Point::Pin;
        p.target = target;
        if (moves(p))
            setup.points.push_back(p);
    }
    for (size_t i = 0; i < problem.tethers.size() && i < 8 * sizeof(unsigned); ++i) {
        const LineProblem::Tether &t = problem.tethers[i];
        if (t.joint < 0 || t.joint >= sk.size())
            continue;
        LineSetup::Point p = pointOf(t.joint);
        p.kind = LineSetup::Point::Tether;
        p.target = t.target;
        p.reach = t.reach;
        p.tether = t.mayLetGo ? int(i) : -1;
        p.startHeight = problem.startWorld[t.joint].translation.y();
        if (moves(p))
            setup.points.push_back(p);
    }
}

namespace {

bool released(const LineSetup::Point &point, const LineState &state)
{
    return point.kind == LineSetup::Point::Tether && point.tether >= 0 && (state.releasedTethers >> point.tether & 1u);
}

} // namespace

void PoseSolver::releaseLifted(const LineSetup &setup, LineState &state)
{
    // Only lifts: a stroke beside the character that pulls the hips sideways past the leg's
    // reach still keeps the feet where they stand (the body leans), as a contact should.
    if (state.keepTethers)
        return;
    const double beyond = mOptions.releaseBeyond / setup.pointScale;
    computeNodes(setup, state);
    for (const LineSetup::Point &point : setup.points) {
        if (point.kind != LineSetup::Point::Tether || point.tether < 0)
            continue;
        const Vec3 p = pointPosition(setup, state, point);
        if ((p - point.target).norm() - point.reach > beyond && p.y() - point.startHeight > beyond)
            state.releasedTethers |= 1u << point.tether;
    }
}

bool PoseSolver::oneSidedViolated(const LineSetup &setup, const LineState &state)
{
    computeNodes(setup, state);
    for (const LineSetup::Point &point : setup.points) {
        if (point.kind == LineSetup::Point::Pin || released(point, state))
            continue;
        const Vec3 p = pointPosition(setup, state, point);
        if (point.kind == LineSetup::Point::Floor ? p.y() < point.floor : (p - point.target).norm() > point.reach)
            return true;
    }
    return false;
}

Vec3 PoseSolver::pointPosition(const LineSetup &setup, const LineState &state, const LineSetup::Point &point) const
{
    if (point.anchor >= 0)
        return mPos[point.anchor] + turnAbout(setup.axis, mPhi[point.anchor], point.offset);
    const Vec3 shift = setup.moveRoot ? Vec3(state.u * setup.right + state.v * setup.up) : Vec3::Zero();
    return point.offset + shift;
}

double PoseSolver::accumulatePoints(const LineSetup &setup, const LineState &state, bool withJacobian,
                                    double *&residuals)
{
    if (setup.points.empty())
        return 0;
    double energy = 0;
    std::array<int, kMaxLineParams> cols;
    std::array<Vec3, kMaxLineParams> dp; // d position / d unknown, for the columns in cols
    const double floorC = std::sqrt(mOptions.floorWeight * setup.totalWeight) * setup.pointScale;
    const double pinC = std::sqrt(mOptions.pinWeight * setup.totalWeight) * setup.pointScale;
    for (const LineSetup::Point &point : setup.points) {
        if ((!state.oneSided && point.kind != LineSetup::Point::Pin) || released(point, state)) {
            if (residuals) {
                *residuals++ = 0;
                *residuals++ = 0;
            }
            continue;
        }
        const Vec3 p = pointPosition(setup, state, point);
        // The residual's two rows: floor (depth under it, 0) or pin (offset along right and up).
        Vec2 r = Vec2::Zero();
        Eigen::Matrix<double, 2, 3> R = Eigen::Matrix<double, 2, 3>::Zero();
        if (point.kind == LineSetup::Point::Pin) {
            const Vec3 d = p - point.target;
            r = pinC * Vec2(d.dot(setup.right), d.dot(setup.up));
            R.row(0) = pinC * setup.right.transpose();
            R.row(1) = pinC * setup.up.transpose();
        } else if (point.kind == LineSetup::Point::Tether) {
            const Vec3 d = p - point.target;
            const double out = d.norm() - point.reach;
            if (out > 0) {
                r.x() = pinC * out;
                R.row(0) = pinC * (d / d.norm()).transpose();
            }
        } else {
            const double under = std::max(0.0, point.floor - p.y());
            r.x() = floorC * under;
            if (under > 0)
                R(0, 1) = -floorC;
        }
        energy += r.squaredNorm();
        if (residuals) {
            *residuals++ = r.x();
            *residuals++ = r.y();
        }
        if (!withJacobian || r.squaredNorm() == 0)
            continue;
        int n = 0;
        for (int k = point.anchor; k >= 0; k = setup.parentNode[k])
            if (setup.slot[k] >= 0) {
                cols[n] = setup.slot[k];
                dp[n++] = setup.axis.cross(p - mPos[k]);
            }
        cols[n] = setup.slotCount;
        dp[n++] = setup.right;
        cols[n] = setup.slotCount + 1;
        dp[n++] = setup.up;
        for (int a = 0; a < n; ++a) {
            const Vec2 ja = R * dp[a];
            mGrad[cols[a]] += ja.dot(r);
            for (int b = a; b < n; ++b)
                mJtJ(std::min(cols[a], cols[b]), std::max(cols[a], cols[b])) += ja.dot(R * dp[b]);
        }
    }
    return energy;
}

} // namespace linea
