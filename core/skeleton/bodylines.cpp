// Body lines (paper §2): maximal connected linear chains of bones between two ends of the tree.
#include "skeleton/bodylines.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

/** Index of the tree (root joint) each joint belongs to. */
int treeRoot(const Skeleton &skeleton, int joint)
{
    while (skeleton.parents[joint] >= 0)
        joint = skeleton.parents[joint];
    return joint;
}

int depth(const Skeleton &skeleton, int joint)
{
    int d = 0;
    for (int j = joint; skeleton.parents[j] >= 0; j = skeleton.parents[j])
        ++d;
    return d;
}

/**
 * Lines join every pair of ends: n ends make n (n - 1) / 2 lines, each a path through the tree.
 * A rig with 2,000 leaves took 46 s and 2.8 GB, one with 50,000 never finished. Past
 * kMaxLineEnds, the ends farthest from joint 0 at rest are kept (the limbs' and tails' tips;
 * ties in joint order), in joint order.
 */
void keepFarthestEnds(const Skeleton &skeleton, std::vector<int> &ends)
{
    if (ends.size() <= static_cast<size_t>(kMaxLineEnds))
        return;
    const auto world = restWorldTransforms(skeleton);
    auto distance = [&](int j) { return (world[j].translation - world[0].translation).squaredNorm(); };
    std::stable_sort(ends.begin(), ends.end(), [&](int a, int b) { return distance(a) > distance(b); });
    ends.resize(kMaxLineEnds);
    std::sort(ends.begin(), ends.end());
}

} // namespace

int extremityTip(const Skeleton &skeleton, int joint)
{
    if (joint < 0 || joint >= skeleton.size())
        return -1;
    // The farthest rest-pose descendant decides the branch: the middle finger beats the thumb.
    const auto world = restWorldTransforms(skeleton);
    const auto children = skeleton.children();
    int best = joint;
    double bestDistance = -1;
    std::vector<int> stack{joint};
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        if (children[j].empty()) {
            const double d = (world[j].translation - world[joint].translation).norm();
            // Strictly greater keeps the first leaf in joint order on ties, so the result is stable.
            if (d > bestDistance + 1e-12 || (std::abs(d - bestDistance) <= 1e-12 && j < best)) {
                best = j;
                bestDistance = d;
            }
        }
        for (int c : children[j])
            stack.push_back(c);
    }
    return best;
}

std::vector<int> jointPath(const Skeleton &skeleton, int from, int to)
{
    const int n = skeleton.size();
    if (from < 0 || to < 0 || from >= n || to >= n || treeRoot(skeleton, from) != treeRoot(skeleton, to))
        return {};
    int a = from, b = to;
    int da = depth(skeleton, a), db = depth(skeleton, b);
    std::vector<int> up, down; // from -> (lowest common ancestor), to -> (lowest common ancestor)
    while (da > db) {
        up.push_back(a);
        a = skeleton.parents[a];
        --da;
    }
    while (db > da) {
        down.push_back(b);
        b = skeleton.parents[b];
        --db;
    }
    while (a != b) {
        up.push_back(a);
        down.push_back(b);
        a = skeleton.parents[a];
        b = skeleton.parents[b];
    }
    up.push_back(a);
    up.insert(up.end(), down.rbegin(), down.rend());
    return up;
}

namespace {

/** Every descendant of `joint` (not itself), depth first. */
std::vector<int> descendants(const std::vector<std::vector<int>> &children, int joint)
{
    std::vector<int> out, stack(children[joint].begin(), children[joint].end());
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        out.push_back(j);
        stack.insert(stack.end(), children[j].begin(), children[j].end());
    }
    return out;
}

/** A line's end at an extremity: the joint the path ends at, and its tip beyond it if any. */
std::pair<int, LineTip> lineEnd(const Skeleton &skeleton, int extremity, Extremity kind)
{
    const ExtremityEnd end = extremityEnd(skeleton, extremity, kind);
    return {end.leaf >= 0 ? end.leaf : extremity, end.tip};
}

} // namespace

ExtremityEnd extremityEnd(const Skeleton &skeleton, int joint, Extremity kind)
{
    ExtremityEnd end;
    if (joint < 0 || joint >= skeleton.size())
        return end;
    const auto children = skeleton.children();
    if (children[joint].empty())
        return end; // the extremity is a leaf: the line ends at it
    // One unbranched chain down to a leaf (an end site; a foot's toe and its end site): the file
    // says where the tip is, and the chain's joints are the line's own (a toe bends with it).
    int below = joint;
    while (children[below].size() == 1)
        below = children[below][0];
    if (children[below].empty()) {
        end.leaf = below;
        return end;
    }
    const auto world = restWorldTransforms(skeleton);
    const Vec3 at = world[joint].translation;
    const int farthest = extremityTip(skeleton, joint);
    Vec3 tip = world[farthest].translation;
    if (kind == Extremity::Head || kind == Extremity::LeftHand || kind == Extremity::RightHand) {
        // A head continues the neck and a hand the forearm; what the joint carries (a face rig,
        // eyes, fingers) says how far, measured along that bone, not where its farthest leaf
        // points (a brow or a thumb off to one side).
        Vec3 along = Vec3::Zero();
        for (int p = skeleton.parents[joint]; p >= 0 && along.norm() < 1e-9; p = skeleton.parents[p])
            along = at - world[p].translation;
        if (along.norm() >= 1e-9) {
            along.normalize();
            double extent = 0;
            for (int d : descendants(children, joint))
                extent = std::max(extent, (world[d].translation - at).dot(along));
            if (extent > 1e-6 * std::max((tip - at).norm(), 1e-12))
                tip = at + extent * along;
        }
    }
    end.tip.joint = joint;
    end.tip.offset = world[joint].rotation.conjugate() * (tip - at);
    return end;
}

std::vector<int> extremityRiders(const Skeleton &skeleton, int joint, Extremity kind)
{
    if (joint < 0 || joint >= skeleton.size() || extremityEnd(skeleton, joint, kind).leaf >= 0)
        return {};
    std::vector<int> riders = descendants(skeleton.children(), joint);
    std::sort(riders.begin(), riders.end());
    return riders;
}

std::vector<Vec3> linePoints(const BodyLine &line, std::span<const RigidTransform> world)
{
    std::vector<Vec3> points;
    points.reserve(line.joints.size() + 2);
    if (line.tips[0].present())
        points.push_back(line.tips[0].position(world[line.tips[0].joint]));
    for (int j : line.joints)
        points.push_back(world[j].translation);
    if (line.tips[1].present())
        points.push_back(line.tips[1].position(world[line.tips[1].joint]));
    return points;
}

std::vector<int> lineRiders(const Skeleton &skeleton, const BodyLine &line)
{
    const auto children = skeleton.children();
    std::vector<unsigned char> onLine(skeleton.size(), 0);
    for (int j : line.joints)
        onLine[j] = 1;
    std::vector<int> riders;
    for (const LineTip &tip : line.tips)
        if (tip.present())
            for (int d : descendants(children, tip.joint))
                if (!onLine[d])
                    riders.push_back(d);
    std::sort(riders.begin(), riders.end());
    riders.erase(std::unique(riders.begin(), riders.end()), riders.end());
    return riders;
}

std::vector<BodyLine> humanoidBodyLines(const Skeleton &skeleton, const HumanoidMap &map)
{
    std::vector<BodyLine> lines;
    if (!map.complete())
        return lines;
    std::array<std::pair<int, LineTip>, kExtremityCount> ends{};
    for (int e = 0; e < kExtremityCount; ++e)
        ends[e] = lineEnd(skeleton, map.extremities[e], static_cast<Extremity>(e));
    // Pairs in conventions.md order: (head, left_hand), (head, right_hand), ..., (left_foot, right_foot).
    for (int a = 0; a < kExtremityCount; ++a) {
        for (int b = a + 1; b < kExtremityCount; ++b) {
            BodyLine line;
            line.id = std::string(extremityId(static_cast<Extremity>(a))) + "-" +
                      extremityId(static_cast<Extremity>(b));
            line.joints = jointPath(skeleton, ends[a].first, ends[b].first);
            line.tips = {ends[a].second, ends[b].second};
            lines.push_back(std::move(line));
        }
    }
    return lines;
}

std::vector<BodyLine> leafBodyLines(const Skeleton &skeleton)
{
    const auto children = skeleton.children();
    std::vector<int> ends;
    for (int j = 0; j < skeleton.size(); ++j) {
        const int degree = static_cast<int>(children[j].size()) + (skeleton.parents[j] >= 0 ? 1 : 0);
        if (degree == 1)
            ends.push_back(j);
    }
    keepFarthestEnds(skeleton, ends);
    std::vector<BodyLine> lines;
    for (size_t i = 0; i < ends.size(); ++i) {
        for (size_t k = i + 1; k < ends.size(); ++k) {
            std::vector<int> path = jointPath(skeleton, ends[i], ends[k]);
            if (path.empty())
                continue; // different trees: no chain connects them
            lines.push_back({skeleton.names[ends[i]] + "-" + skeleton.names[ends[k]], std::move(path)});
        }
    }
    return lines;
}

namespace {

/** The joint `bones` non-zero bones above `joint` (zero-length bones, as CMU's, do not count). */
int bonesAbove(const Skeleton &skeleton, const std::vector<RigidTransform> &world, int joint, int bones)
{
    int j = joint;
    while (bones > 0 && j >= 0) {
        const int p = skeleton.parents[j];
        if (p < 0)
            return -1;
        if ((world[j].translation - world[p].translation).norm() > 1e-9)
            --bones;
        j = p;
    }
    return j;
}

bool isAncestor(const Skeleton &skeleton, int ancestor, int joint)
{
    for (int j = joint; j >= 0; j = skeleton.parents[j])
        if (j == ancestor)
            return true;
    return false;
}

} // namespace

std::vector<BodyLine> humanoidLimbLines(const Skeleton &skeleton, const HumanoidMap &map)
{
    std::vector<BodyLine> lines;
    if (!map.complete())
        return lines;
    const auto world = restWorldTransforms(skeleton);
    auto add = [&](const char *id, int first, Extremity kind) {
        const auto [last, tip] = lineEnd(skeleton, map.joint(kind), kind);
        if (first < 0 || last < 0 || first == last || !isAncestor(skeleton, first, last))
            return;
        BodyLine line{id, jointPath(skeleton, first, last), {}};
        line.tips[1] = tip;
        lines.push_back(std::move(line));
    };
    for (const auto &[id, kind] : {std::pair{"left_arm", Extremity::LeftHand}, std::pair{"right_arm", Extremity::RightHand},
                                   std::pair{"left_leg", Extremity::LeftFoot}, std::pair{"right_leg", Extremity::RightFoot}})
        add(id, bonesAbove(skeleton, world, map.joint(kind), 2), kind);
    // The neck starts below the joint where the arms leave the spine (the chest).
    const int head = map.joint(Extremity::Head);
    const std::vector<int> toArm = jointPath(skeleton, head, map.joint(Extremity::LeftHand));
    size_t lca = 0;
    while (lca + 1 < toArm.size() && skeleton.parents[toArm[lca]] == toArm[lca + 1])
        ++lca;
    const int neck = lca > 0 ? toArm[lca - 1] : -1; // toArm[lca]: the chest; its child on the head's side
    add("neck", neck, Extremity::Head);
    add("spine", map.root, Extremity::Head);
    return lines;
}

std::vector<BodyLine> leafLimbLines(const Skeleton &skeleton)
{
    const auto children = skeleton.children();
    std::vector<int> ends;
    for (int j = 0; j < skeleton.size(); ++j)
        if (children[j].empty() && skeleton.parents[j] >= 0)
            ends.push_back(j);
    keepFarthestEnds(skeleton, ends);
    std::vector<BodyLine> lines;
    for (int end : ends) {
        int first = end;
        while (skeleton.parents[first] >= 0 && children[skeleton.parents[first]].size() < 2)
            first = skeleton.parents[first];
        if (skeleton.parents[first] < 0 || first == end)
            continue; // a single chain (its maximal line is the limb), or a one-joint branch
        lines.push_back({"limb:" + skeleton.names[first], jointPath(skeleton, first, end)});
    }
    return lines;
}

bool isLimbLineId(std::string_view id)
{
    for (std::string_view limb : {"left_arm", "right_arm", "left_leg", "right_leg", "neck", "spine"})
        if (id == limb)
            return true;
    return id.rfind("limb:", 0) == 0;
}

} // namespace linea
