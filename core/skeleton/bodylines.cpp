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

std::vector<BodyLine> humanoidBodyLines(const Skeleton &skeleton, const HumanoidMap &map)
{
    std::vector<BodyLine> lines;
    if (!map.complete())
        return lines;
    std::array<int, kExtremityCount> tips{};
    for (int e = 0; e < kExtremityCount; ++e)
        tips[e] = extremityTip(skeleton, map.extremities[e]);
    // Pairs in conventions.md order: (head, left_hand), (head, right_hand), ..., (left_foot, right_foot).
    for (int a = 0; a < kExtremityCount; ++a) {
        for (int b = a + 1; b < kExtremityCount; ++b) {
            BodyLine line;
            line.id = std::string(extremityId(static_cast<Extremity>(a))) + "-" +
                      extremityId(static_cast<Extremity>(b));
            line.joints = jointPath(skeleton, tips[a], tips[b]);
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

} // namespace linea
