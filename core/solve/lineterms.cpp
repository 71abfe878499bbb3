// PoseSolver's terms of problem (1): sampling the body line (appendix), the position and tangent
// residuals with their Jacobians, and the update of the correspondence between steps.
#include "solve/posesolver.h"

#include <algorithm>
#include <cmath>

namespace linea {

void PoseSolver::placeNodes(const LineSetup &setup, const LineState &state, std::array<Vec3, kMaxLineJoints> &pos,
                            std::array<double, kMaxLineJoints> &phi)
{
    const int lca = setup.lcaNode;
    const Vec3 shift = setup.moveRoot ? Vec3(state.u * setup.right + state.v * setup.up) : Vec3::Zero();
    pos[lca] = setup.start[lca] + shift;
    phi[lca] = setup.slot[lca] >= 0 ? state.theta[setup.slot[lca]] : 0.0;
    auto place = [&](int k, int p) {
        pos[k] = pos[p] + turnAbout(setup.axis, phi[p], setup.start[k] - setup.start[p]);
        phi[k] = phi[p] + (setup.slot[k] >= 0 ? state.theta[setup.slot[k]] : 0.0);
    };
    for (int k = lca - 1; k >= 0; --k)
        place(k, k + 1);
    for (int k = lca + 1; k < setup.nodeCount; ++k)
        place(k, k - 1);
}

void PoseSolver::computeNodes(const LineSetup &setup, const LineState &state)
{
    placeNodes(setup, state, mPos, mPhi);
    // Appendix: x^b(s_ij) interpolates the nodes; P_vp projects it; pixels / stroke length.
    const int n = mOptions.samplesPerBone;
    const double inv = 1.0 / setup.scale;
    for (int i = 0; i < setup.boneCount; ++i) {
        const LineSetup::Bone &bone = setup.bones[i];
        if (!bone.active)
            continue;
        for (int j = 0; j <= n; ++j) {
            const double t = double(j) / n;
            const Vec2 q = setup.projector.project((1 - t) * mPos[bone.a] + t * mPos[bone.b]);
            mSample[bone.firstSample + j] = (setup.lineCentre + setup.lineScale * (q - setup.lineCentre)) * inv;
        }
    }
}

void PoseSolver::updateWarp(const LineSetup &setup, LineState &state, int iterations)
{
    const int n = mOptions.samplesPerBone;
    for (int i = 0; i < setup.boneCount; ++i) {
        const LineSetup::Bone &bone = setup.bones[i];
        if (bone.active)
            mWarpBones[bone.warp] = WarpBone{std::span<const Vec2>(mSample.data() + bone.firstSample, size_t(n + 1)), bone.ds};
    }
    solveCorrespondence(mOptions.correspondence, *setup.curve,
                        std::span<const WarpBone>(mWarpBones.data(), size_t(setup.activeBones)),
                        std::span<double>(state.warp.data(), size_t(2 * setup.activeBones)), iterations);
}

int PoseSolver::residualCount(const LineSetup &setup) const
{
    const int n = mOptions.samplesPerBone;
    int count = 0;
    for (int i = 0; i < setup.boneCount; ++i) {
        const LineSetup::Bone &bone = setup.bones[i];
        if (bone.active)
            count += 2 * (n + 1) + (bone.wt > 0 ? 2 * n : 0);
    }
    return count + 2 * int(setup.points.size());
}

double PoseSolver::accumulate(const LineSetup &setup, const LineState &state, bool withJacobian, double *residuals)
{
    const int n = mOptions.samplesPerBone;
    const int params = setup.slotCount + 2;
    const double inv = 1.0 / setup.scale;
    const ArcLengthCurve &curve = *setup.curve;
    if (withJacobian) {
        mJtJ.setZero(params, params);
        mGrad.setZero(params);
    }
    double energy = 0;
    // A bone's samples move only with the slots at and above its pivot and the root: its
    // residuals' Jacobians have those few columns (cols), accumulated into the upper triangle.
    std::array<int, kMaxLineParams> cols;
    int ncols = 0;
    std::array<RowBlock, kMaxSamplesPerBone + 1> rows; // d sample_j / d params, local columns
    RowBlock J;
    auto add = [&](const Vec2 &r) {
        energy += r.squaredNorm();
        if (residuals) {
            *residuals++ = r.x();
            *residuals++ = r.y();
        }
        if (!withJacobian)
            return;
        for (int a = 0; a < ncols; ++a) {
            mGrad[cols[a]] += J.col(a).dot(r);
            for (int b = a; b < ncols; ++b) // columns are not sorted: write the upper triangle
                mJtJ(std::min(cols[a], cols[b]), std::max(cols[a], cols[b])) += J.col(a).dot(J.col(b));
        }
    };
    for (int i = 0; i < setup.boneCount; ++i) {
        const LineSetup::Bone &bone = setup.bones[i];
        if (!bone.active)
            continue;
        const double w0 = state.warp[2 * bone.warp], w1 = state.warp[2 * bone.warp + 1];
        const Vec2 *q = mSample.data() + bone.firstSample;
        if (withJacobian) {
            ncols = 0;
            for (int k = bone.pivot; k >= 0; k = setup.parentNode[k])
                if (setup.slot[k] >= 0)
                    cols[ncols++] = setup.slot[k];
            cols[ncols++] = setup.slotCount;
            cols[ncols++] = setup.slotCount + 1;
            for (int j = 0; j <= n; ++j) {
                // Turning the joint at node k turns everything below it about a: dq = a x (q - x_k).
                const double t = double(j) / n;
                const Vec3 p = (1 - t) * mPos[bone.a] + t * mPos[bone.b];
                const Eigen::Matrix<double, 2, 3> P = setup.projector.jacobian(p) * (inv * setup.lineScale);
                int c = 0;
                for (int k = bone.pivot; k >= 0; k = setup.parentNode[k])
                    if (setup.slot[k] >= 0)
                        rows[j].col(c++) = P * setup.axis.cross(p - mPos[k]);
                rows[j].col(c++) = P * setup.right;
                rows[j].col(c++) = P * setup.up;
            }
        }
        // E_i^x (appendix): each sample against x_loa at its warped coordinate.
        const double cx0 = std::sqrt(bone.wx);
        for (int j = 0; j <= n; ++j) {
            const double cx = cx0 * bone.positionRoot(j, n);
            const double w = w0 + double(j) / n * (w1 - w0);
            if (withJacobian)
                J.leftCols(ncols) = cx * rows[j].leftCols(ncols);
            add(cx * (q[j] - curve.position(w) * inv));
        }
        // E_i^T: unit tangents of the n sub-intervals against the LOA's at the same warped span.
        const double wt = mAllTangents ? bone.wtAll : bone.wt;
        if (wt <= 0)
            continue;
        const double ct0 = std::sqrt(wt);
        const double sign = w1 >= w0 ? 1.0 : -1.0;
        for (int j = 0; j < n; ++j) {
            const double ct = ct0 * bone.tangentRoot(j, n);
            if (ct == 0) { // a limb's corner: no tangent there (its residual stays in place, zero)
                if (residuals) {
                    *residuals++ = 0;
                    *residuals++ = 0;
                }
                continue;
            }
            const Vec2 T = q[j + 1] - q[j];
            const double len = T.norm();
            if (len < 1e-9) {
                if (withJacobian)
                    J.leftCols(ncols).setZero();
                add(Vec2::Zero());
                continue;
            }
            const Vec2 that = T / len;
            const Vec2 target = sign * curve.derivative(w0 + (j + 0.5) / n * (w1 - w0)).normalized();
            if (withJacobian) {
                const Eigen::Matrix2d D = ct * (Eigen::Matrix2d::Identity() - that * that.transpose()) / len;
                J.leftCols(ncols) = D * (rows[j + 1].leftCols(ncols) - rows[j].leftCols(ncols));
            }
            add(ct * (that - target));
        }
    }
    energy += accumulatePoints(setup, state, withJacobian, residuals);
    const double norm = 1.0 / setup.totalWeight;
    if (withJacobian) {
        mJtJ.topLeftCorner(params, params) = mJtJ.topLeftCorner(params, params).selfadjointView<Eigen::Upper>();
        mJtJ.topLeftCorner(params, params) *= norm;
        mGrad.head(params) *= norm;
    }
    return energy * norm;
}

double PoseSolver::accumulateNumeric(const LineSetup &setup, const LineState &state)
{
    const int params = setup.slotCount + 2;
    const size_t count = mResidual.size();
    computeNodes(setup, state);
    const double energy = accumulate(setup, state, false, mResidual.data());
    mJtJ.setZero(params, params);
    mGrad.setZero(params);
    constexpr double h = 1e-6;
    LineState probe = state;
    auto at = [&](int p) -> double & {
        return p < setup.slotCount ? probe.theta[p] : p == setup.slotCount ? probe.u : probe.v;
    };
    for (int p = 0; p < params; ++p) {
        const double keep = at(p);
        at(p) = keep + h;
        computeNodes(setup, probe);
        accumulate(setup, probe, false, mResidualPlus.data());
        at(p) = keep - h;
        computeNodes(setup, probe);
        accumulate(setup, probe, false, mResidualMinus.data());
        at(p) = keep;
        for (size_t r = 0; r < count; ++r)
            mJacobian(Eigen::Index(r), p) = (mResidualPlus[r] - mResidualMinus[r]) / (2 * h);
    }
    computeNodes(setup, state);
    const double norm = 1.0 / setup.totalWeight;
    const auto J = mJacobian.topLeftCorner(Eigen::Index(count), params);
    const Eigen::Map<const Eigen::VectorXd> r(mResidual.data(), Eigen::Index(count));
    mJtJ.topLeftCorner(params, params) = norm * (J.transpose() * J);
    mGrad.head(params) = norm * (J.transpose() * r);
    return energy;
}

double PoseSolver::energy(const LineSetup &setup, const LineState &state)
{
    computeNodes(setup, state);
    return accumulate(setup, state, false);
}

double PoseSolver::allTangentEnergy(const LineSetup &setup, const LineState &state)
{
    mAllTangents = true;
    computeNodes(setup, state);
    const double e = accumulate(setup, state, false);
    mAllTangents = false;
    return e;
}

double PoseSolver::warpRegularisation(const LineSetup &setup, const LineState &state)
{
    if (!mOptions.useCorrespondence)
        return 0;
    computeNodes(setup, state);
    const int n = mOptions.samplesPerBone;
    for (int i = 0; i < setup.boneCount; ++i) {
        const LineSetup::Bone &bone = setup.bones[i];
        if (bone.active)
            mWarpBones[bone.warp] = WarpBone{std::span<const Vec2>(mSample.data() + bone.firstSample, size_t(n + 1)), bone.ds};
    }
    CorrespondenceOptions regularOnly = mOptions.correspondence;
    regularOnly.positionWeight = 0;
    return correspondenceEnergy(regularOnly, *setup.curve,
                                std::span<const WarpBone>(mWarpBones.data(), size_t(setup.activeBones)),
                                std::span<const double>(state.warp.data(), size_t(2 * setup.activeBones)));
}

} // namespace linea
