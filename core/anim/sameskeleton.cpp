#include "anim/sameskeleton.h"

#include "io/bvhwriter.h"

#include <cmath>
#include <map>
#include <string>
#include <string_view>

namespace linea {

namespace {

/** Per joint of `to`, the joint of `from` it names (see matchSameSkeleton), or -1. */
std::vector<int> jointsByName(const Skeleton &from, const Skeleton &to)
{
    const std::vector<std::string> written = bvhJointNames(from);
    const std::vector<std::vector<int>> children = from.children();
    std::map<std::string, int, std::less<>> byName, byWritten;
    for (int j = 0; j < from.size(); ++j) {
        byName.emplace(from.names[j], j);
        byWritten.emplace(written[j], j);
    }
    const auto lookup = [&](std::string_view name) {
        if (auto it = byName.find(name); it != byName.end()) // an exact name wins
            return it->second;
        auto it = byWritten.find(name);
        return it == byWritten.end() ? -1 : it->second;
    };
    constexpr std::string_view kEndSite = "EndSite_"; // Assimp's name for a BVH End Site
    const auto onlyLeaf = [](const std::vector<std::vector<int>> &kids, int parent) {
        return parent >= 0 && kids[parent].size() == 1 && kids[kids[parent][0]].empty() ? kids[parent][0] : -1;
    };
    const std::vector<std::vector<int>> toChildren = to.children();
    const std::vector<std::string> toWritten = bvhJointNames(to);
    std::vector<int> fromJoint(to.names.size(), -1);
    for (int j = 0; j < to.size(); ++j) {
        const std::string_view name = to.names[j];
        int f = lookup(name);
        if (f < 0) // back from the BVH: "mixamorig:Hips" is the file's "mixamorig_Hips"
            f = lookup(toWritten[j]);
        if (f < 0 && name.starts_with(kEndSite))
            f = onlyLeaf(children, lookup(name.substr(kEndSite.size())));
        // The other way (back from the BVH to the rig it was written of): the only leaf of a
        // joint is the old rig's End Site of that joint.
        if (const int p = to.parents[j]; f < 0 && p >= 0 && onlyLeaf(toChildren, p) == j && fromJoint[p] >= 0)
            if (const int end = onlyLeaf(children, fromJoint[p]);
                end >= 0 && from.names[end] == std::string(kEndSite) + from.names[fromJoint[p]])
                f = end;
        fromJoint[j] = f;
    }
    return fromJoint;
}

/** Every joint matched once, roots onto roots and each joint's parent onto its parent. */
bool sameHierarchy(const Skeleton &from, const Skeleton &to, const std::vector<int> &fromJoint)
{
    if (from.size() != to.size() || to.size() == 0 || fromJoint[0] != 0)
        return false;
    std::vector<bool> used(from.names.size(), false);
    for (int j = 0; j < to.size(); ++j) {
        const int f = fromJoint[j];
        if (f < 0 || used[f])
            return false;
        used[f] = true;
        const int parent = to.parents[j]; // parents come first: fromJoint[parent] is known
        if (from.parents[f] != (parent < 0 ? -1 : fromJoint[parent]))
            return false;
    }
    return true;
}

/** 1 or a power of ten when the measured ratio is one to rounding (cm and m files read as floats). */
double snappedScale(double scale)
{
    const double power = std::pow(10.0, std::round(std::log10(scale)));
    return std::abs(scale / power - 1) <= 1e-6 ? power : scale;
}

/**
 * The scale of from's rest joint positions onto to's, measured from each rig's root, when one
 * scale gives them all. Where each root stands at rest (its floor offset) is not compared.
 */
std::optional<WorldMapping> restMapping(const Skeleton &from, const Skeleton &to,
                                        const std::vector<int> &fromJoint)
{
    const std::vector<RigidTransform> a = restWorldTransforms(from), b = restWorldTransforms(to);
    const Vec3 a0 = a[0].translation, b0 = b[0].translation;
    double ab = 0, aa = 0, size = 0;
    for (int j = 0; j < to.size(); ++j) {
        const Vec3 da = a[fromJoint[j]].translation - a0, db = b[j].translation - b0;
        ab += da.dot(db);
        aa += da.squaredNorm();
        size = std::max(size, db.norm());
    }
    if (!(aa > 0 && ab > 0 && std::isfinite(ab / aa)))
        return std::nullopt; // a single point, or a rig turned inside out
    const double scale = snappedScale(ab / aa);
    for (int j = 0; j < to.size(); ++j) {
        const Vec3 da = a[fromJoint[j]].translation - a0, db = b[j].translation - b0;
        if ((db - scale * da).norm() > kSameSkeletonTolerance * size)
            return std::nullopt;
    }
    return WorldMapping{scale};
}

} // namespace

std::optional<SkeletonMatch> matchSameSkeleton(const Skeleton &from, const Skeleton &to)
{
    SkeletonMatch match;
    match.fromJoint = jointsByName(from, to);
    if (!sameHierarchy(from, to, match.fromJoint))
        return std::nullopt;
    const std::optional<WorldMapping> mapping = restMapping(from, to, match.fromJoint);
    if (!mapping)
        return std::nullopt;
    match.mapping = *mapping;
    return match;
}

} // namespace linea
