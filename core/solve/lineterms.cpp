// PoseSolver's terms of problem (1): sampling the body line (appendix), smoothing it to the
// stroke's scale, the position and tangent residuals with their Jacobians, and the warp update.
#include "solve/posesolver.h"

#include <algorithm>
#include <cmath>

namespace linea {

void PoseSolver::buildKernel(LineSetup &setup) const
{
    const int n = mOptions.samplesPerBone, m = setup.sampleCount;
    std::vector<double> s(m, 0.0);
    double acc = 0;
    for (int i = 0; i < setup.boneCount; ++i) {
        const LineSetup::Bone &bone = setup.bones[i];
        if (!bone.active)
            continue;
        for (int j = 0; j <= n; ++j)
            s[bone.firstSample + j] = acc + bone.ds * j / n;
        acc += bone.ds;
    }
    setup.kernelFirst.assign(m, 0);
    setup.kernelCount.assign(m, 1);
    setup.kernelOffset.assign(m, 0);
    setup.kernel.clear();
    const double sigma = std::max(mOptions.smoothing, 0.0) * std::max(acc, 1e-12);
    for (int a = 0; a < m; ++a) {
        // Tapered to the distance from the nearer end: the line's ends are the stroke's ends.
        const double sa = std::min(sigma, std::min(s[a], acc - s[a]));
        setup.kernelOffset[a] = static_cast<int>(setup.kernel.size());
        if (sa <= 1e-9 * std::max(acc, 1e-12)) {
            setup.kernelFirst[a] = a;
            setup.kernel.push_back(1.0);
            continue;
        }
        int lo = a, hi = a;
        while (lo > 0 && s[a] - s[lo - 1] <= 2.5 * sa)
            --lo;
        while (hi + 1 < m && s[hi + 1] - s[a] <= 2.5 * sa)
            ++hi;
        double total = 0;
        for (int b = lo; b <= hi; ++b)
            total += std::exp(-0.5 * std::pow((s[b] - s[a]) / sa, 2));
        for (int b = lo; b <= hi; ++b)
            setup.kernel.push_back(std::exp(-0.5 * std::pow((s[b] - s[a]) / sa, 2)) / total);
        setup.kernelFirst[a] = lo;
        setup.kernelCount[a] = hi - lo + 1;
    }
}

void PoseSolver::computeNodes(const LineSetup &setup, const LineState &state, bool withJacobian)
{
    const int lca = setup.lcaNode;
    const Vec3 shift = setup.moveRoot ? Vec3(state.u * setup.right + state.v * setup.up) : Vec3::Zero();
    mPos[lca] = setup.start[lca] + shift;
    mPhi[lca] = setup.slot[lca] >= 0 ? state.theta[setup.slot[lca]] : 0.0;
    auto place = [&](int k, int p) {
        mPos[k] = mPos[p] + turnAbout(setup.axis, mPhi[p], setup.start[k] - setup.start[p]);
        mPhi[k] = mPhi[p] + (setup.slot[k] >= 0 ? state.theta[setup.slot[k]] : 0.0);
    };
    for (int k = lca - 1; k >= 0; --k)
        place(k, k + 1);
    for (int k = lca + 1; k < setup.nodeCount; ++k)
        place(k, k - 1);
    // Appendix: x^b(s_ij) interpolates the nodes; P_vp projects it; pixels / stroke length.
    const int n = mOptions.samplesPerBone, params = setup.slotCount + 2;
    const double inv = 1.0 / setup.scale;
    for (int i = 0; i < setup.boneCount; ++i) {
        const LineSetup::Bone &bone = setup.bones[i];
        if (!bone.active)
            continue;
        for (int j = 0; j <= n; ++j) {
            const double t = double(j) / n;
            const Vec3 q = (1 - t) * mPos[bone.a] + t * mPos[bone.b];
            const int m = bone.firstSample + j;
            mRaw[m] = setup.projector.project(q) * inv;
            if (!withJacobian)
                continue;
            // Rotating the joint at node k turns everything below it about a: d q = a x (q - x_k).
            const Eigen::Matrix<double, 2, 3> P = setup.projector.jacobian(q) * inv;
            RowBlock &J = mRawJ[m];
            J.leftCols(params).setZero();
            for (int k = bone.pivot; k >= 0; k = setup.parentNode[k])
                if (setup.slot[k] >= 0)
                    J.col(setup.slot[k]) = P * setup.axis.cross(q - mPos[k]);
            J.col(setup.slotCount) = P * setup.right;
            J.col(setup.slotCount + 1) = P * setup.up;
        }
    }
    // The body line at the stroke's scale: each sample is a weighted mean of its neighbours in s.
    for (int m = 0; m < setup.sampleCount; ++m) {
        const int first = setup.kernelFirst[m], count = setup.kernelCount[m];
        const double *w = setup.kernel.data() + setup.kernelOffset[m];
        if (count == 1) {
            mSample[m] = mRaw[first];
            if (withJacobian)
                mSampleJ[m].leftCols(params) = mRawJ[first].leftCols(params);
            continue;
        }
        mSample[m].setZero();
        if (withJacobian)
            mSampleJ[m].leftCols(params).setZero();
        for (int b = 0; b < count; ++b) {
            mSample[m] += w[b] * mRaw[first + b];
            if (withJacobian)
                mSampleJ[m].leftCols(params) += w[b] * mRawJ[first + b].leftCols(params);
        }
    }
}

void PoseSolver::updateWarp(const LineSetup &setup, LineState &state, int iterations)
{
    const int n = mOptions.samplesPerBone;
    if (mOptions.arcLengthCorrespondence) {
        double total = 0;
        for (int m = 1; m < setup.sampleCount; ++m)
            total += (mSample[m] - mSample[m - 1]).norm();
        if (!(total > 0))
            return;
        for (int i = 0; i < setup.boneCount; ++i) {
            const LineSetup::Bone &bone = setup.bones[i];
            if (!bone.active)
                continue;
            double before = 0;
            for (int m = 1; m <= bone.firstSample; ++m)
                before += (mSample[m] - mSample[m - 1]).norm();
            double span = 0;
            for (int j = 1; j <= n; ++j)
                span += (mSample[bone.firstSample + j] - mSample[bone.firstSample + j - 1]).norm();
            state.warp[2 * bone.warp] = before / total;
            state.warp[2 * bone.warp + 1] = (before + span) / total;
        }
        return;
    }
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
    if (mOptions.stiffness > 0)
        count += 2 * setup.slotCount;
    return count;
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
    RowBlock J;
    auto add = [&](const Vec2 &r) {
        energy += r.squaredNorm();
        if (residuals) {
            *residuals++ = r.x();
            *residuals++ = r.y();
        }
        if (withJacobian) {
            mJtJ.topLeftCorner(params, params).noalias() += J.leftCols(params).transpose() * J.leftCols(params);
            mGrad.head(params).noalias() += J.leftCols(params).transpose() * r;
        }
    };
    for (int i = 0; i < setup.boneCount; ++i) {
        const LineSetup::Bone &bone = setup.bones[i];
        if (!bone.active)
            continue;
        const double w0 = state.warp[2 * bone.warp], w1 = state.warp[2 * bone.warp + 1];
        const Vec2 *q = mSample.data() + bone.firstSample;
        const RowBlock *qJ = mSampleJ.data() + bone.firstSample;
        // E_i^x (appendix): each sample against x_loa at its warped coordinate.
        const double cx = std::sqrt(bone.wx);
        for (int j = 0; j <= n; ++j) {
            const double w = w0 + double(j) / n * (w1 - w0);
            if (withJacobian)
                J.leftCols(params) = cx * qJ[j].leftCols(params);
            add(cx * (q[j] - curve.position(w) * inv));
        }
        // E_i^T: unit tangents of the n sub-intervals against the LOA's at the same warped span.
        const double wt = mAllTangents ? bone.wtAll : bone.wt;
        if (wt <= 0)
            continue;
        const double ct = std::sqrt(wt);
        const double sign = w1 >= w0 ? 1.0 : -1.0;
        for (int j = 0; j < n; ++j) {
            const Vec2 T = q[j + 1] - q[j];
            const double len = T.norm();
            if (len < 1e-9) {
                if (withJacobian)
                    J.leftCols(params).setZero();
                add(Vec2::Zero());
                continue;
            }
            const Vec2 that = T / len;
            const Vec2 target = sign * curve.derivative(w0 + (j + 0.5) / n * (w1 - w0)).normalized();
            if (withJacobian) {
                const Eigen::Matrix2d D = ct * (Eigen::Matrix2d::Identity() - that * that.transpose()) / len;
                J.leftCols(params) = D * (qJ[j + 1].leftCols(params) - qJ[j].leftCols(params));
            }
            add(ct * (that - target));
        }
    }
    if (mOptions.stiffness > 0) {
        // A prior on change: every turn of a joint costs a little, so what the stroke leaves free
        // (the turn of a short offset such as the pelvis, which only folds the line) stays put.
        const double c = std::sqrt(mOptions.stiffness * setup.totalWeight);
        for (int k = 0; k < setup.slotCount; ++k) {
            if (withJacobian) {
                J.leftCols(params).setZero();
                J(0, k) = c;
            }
            add(Vec2(c * state.theta[k], 0.0));
        }
    }
    const double norm = 1.0 / setup.totalWeight;
    if (withJacobian) {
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

double PoseSolver::proportionalEnergy(const LineSetup &setup, const LineState &state)
{
    LineState proportional = state;
    double s = 0;
    for (int i = 0; i < setup.boneCount; ++i) {
        const LineSetup::Bone &bone = setup.bones[i];
        if (!bone.active)
            continue;
        proportional.warp[2 * bone.warp] = s;
        s += bone.ds;
        proportional.warp[2 * bone.warp + 1] = std::min(s, 1.0);
    }
    computeNodes(setup, proportional);
    return accumulate(setup, proportional, false);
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
