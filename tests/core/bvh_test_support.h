#pragma once
// Helpers shared by the BVH tests (bvh_tests.cpp, blender_bvh_tests.cpp): random poses, matching
// our joints to the joints a BVH reader gives back, and world-position comparisons.

#include "io/bvhreader.h"
#include "io/bvhwriter.h"
#include "skeleton/skeleton.h"

#include <random>
#include <string>
#include <vector>

namespace linea::test {

inline Pose randomPose(const Skeleton &s, std::mt19937 &rng, double maxAngle = 2.5, double rootRange = 1.0)
{
    std::uniform_real_distribution<double> u(-1, 1);
    Pose p = Pose::rest(s);
    p.root += Vec3(u(rng), u(rng), u(rng)) * rootRange;
    for (Quat &q : p.rotations)
        q = Quat(Eigen::AngleAxisd(maxAngle * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
    return p;
}

/** For each of our joints, the index of the joint a BVH reader made for it (End Sites included). */
inline std::vector<int> bvhJointMap(const Skeleton &ours, const Skeleton &read)
{
    const auto names = bvhJointNames(ours);
    const auto endSites = bvhEndSites(ours);
    std::vector<int> map(ours.size(), -1);
    for (int j = 0; j < ours.size(); ++j)
        map[j] = endSites[j] ? read.find(kBvhEndSitePrefix + names[ours.parents[j]]) : read.find(names[j]);
    return map;
}

/** Largest distance between our FK and the read clip's FK over all joints and frames. */
inline double maxWorldError(const Skeleton &ours, const std::vector<Pose> &poses, const BvhClip &clip)
{
    const auto map = bvhJointMap(ours, clip.skeleton);
    double worst = 0;
    for (int j : map)
        if (j < 0)
            return 1e300;
    for (size_t f = 0; f < poses.size(); ++f) {
        const auto a = worldPositions(ours, poses[f]);
        const auto b = worldPositions(clip.skeleton, clip.frames[f]);
        for (int j = 0; j < ours.size(); ++j)
            worst = std::max(worst, (a[j] - b[map[j]]).norm());
    }
    return worst;
}

/** Extent of the rest pose along Y, a rig's height for tolerances. */
inline double restHeight(const Skeleton &s)
{
    const auto p = worldPositions(s, Pose::rest(s));
    double lo = 1e300, hi = -1e300;
    for (const Vec3 &v : p) {
        lo = std::min(lo, v.y());
        hi = std::max(hi, v.y());
    }
    return hi - lo;
}

} // namespace linea::test
