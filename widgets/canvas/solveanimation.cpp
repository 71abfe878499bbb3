#include "canvas/solveanimation.h"

#include "skeleton/skinning.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {
constexpr int kMaxFrames = 90; // more iterations than this are thinned out by the playback
}

void SolveAnimation::begin(const Skeleton &skeleton, const Pose &start)
{
    mSkeleton = &skeleton;
    mFrames.clear();
    mRestWorld.resize(skeleton.size());
    mWorld.resize(skeleton.size());
    mRestWorld = restWorldTransforms(skeleton);
    computeWorldTransforms(skeleton, start, mWorld);
    push(mWorld);
}

void SolveAnimation::push(std::span<const RigidTransform> world)
{
    if (mFrames.size() >= kMaxFrames || world.size() != mRestWorld.size())
        return;
    std::vector<RigidTransform> skinning(world.size());
    computeSkinningTransforms(mRestWorld, world, skinning);
    mFrames.push_back(std::move(skinning));
}

IterationCallback SolveAnimation::recorder()
{
    return [this](const IterationInfo &info) {
        push(info.world);
        return true;
    };
}

void SolveAnimation::finish(const Pose &final)
{
    if (!mSkeleton)
        return;
    computeWorldTransforms(*mSkeleton, final, mWorld);
    if (mFrames.size() >= kMaxFrames)
        mFrames.pop_back();
    push(mWorld);
}

const std::vector<RigidTransform> &SolveAnimation::skinningAt(double elapsedMs) const
{
    static const std::vector<RigidTransform> none;
    if (mFrames.empty())
        return none;
    // Ease out: most of the motion early, as the solver's large first steps are.
    const double u = std::clamp(elapsedMs / kDurationMs, 0.0, 1.0);
    const double eased = 1.0 - (1.0 - u) * (1.0 - u);
    const auto index = static_cast<size_t>(std::lround(eased * double(mFrames.size() - 1)));
    return mFrames[std::min(index, mFrames.size() - 1)];
}

} // namespace linea
