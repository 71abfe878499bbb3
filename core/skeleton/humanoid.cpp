// Humanoid extremities: first by joint names (humanoidnames.cpp), then by the shape of the tree in
// its rest pose for whatever the names miss.
#include "skeleton/humanoid.h"

#include "skeleton/humanoidnames.h"

#include <algorithm>
#include <cmath>

namespace linea {

namespace {

constexpr const char *kExtremityIds[kExtremityCount] = {"head", "left_hand", "right_hand", "left_foot",
                                                        "right_foot"};

// ---- Topology ---------------------------------------------------------------------------------

/** One child subtree of a joint, seen from that joint in the rest pose. */
struct Branch {
    int start = -1;            ///< the child joint
    int tip = -1;              ///< its leaf farthest from the branching joint
    int highest = -1;          ///< its highest leaf
    Vec3 reach = Vec3::Zero(); ///< tip - branching joint
};

struct RestShape {
    const Skeleton &skeleton;
    std::vector<std::vector<int>> children;
    std::vector<Vec3> positions;
    double minY = 0, height = 0;
};

RestShape restShape(const Skeleton &skeleton)
{
    RestShape s{skeleton, skeleton.children(), worldPositions(skeleton, Pose::rest(skeleton))};
    if (s.positions.empty())
        return s;
    double maxY = s.positions[0].y();
    s.minY = maxY;
    for (const Vec3 &p : s.positions) {
        s.minY = std::min(s.minY, p.y());
        maxY = std::max(maxY, p.y());
    }
    s.height = maxY - s.minY;
    return s;
}

Branch branchOf(const RestShape &s, int from, int start)
{
    Branch b{start, -1, -1, Vec3::Zero()};
    double far = -1;
    std::vector<int> stack{start};
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        for (int c : s.children[j])
            stack.push_back(c);
        if (!s.children[j].empty())
            continue;
        const double d = (s.positions[j] - s.positions[from]).norm();
        if (d > far)
            far = d, b.tip = j;
        if (b.highest < 0 || s.positions[j].y() > s.positions[b.highest].y())
            b.highest = j;
    }
    b.reach = s.positions[b.tip] - s.positions[from];
    return b;
}

bool reachesFloor(const RestShape &s, const Branch &b)
{
    return s.positions[b.tip].y() - s.minY < 0.15 * s.height;
}

bool isLeg(const RestShape &s, const Branch &b)
{
    return b.reach.norm() >= 0.25 * s.height && b.reach.y() < -0.3 * s.height && reachesFloor(s, b);
}

bool isUp(const RestShape &s, const Branch &b)
{
    return s.positions[b.highest].y() - (s.positions[b.tip] - b.reach).y() > 0.15 * s.height;
}

/** The path from `start` down to `leaf` (leaf must be in start's subtree). */
std::vector<int> pathDown(const Skeleton &skeleton, int start, int leaf)
{
    std::vector<int> path;
    for (int j = leaf; j >= 0; j = skeleton.parents[j]) {
        path.push_back(j);
        if (j == start)
            break;
    }
    std::reverse(path.begin(), path.end());
    return path;
}

/**
 * A leaf that is not a limb of its own: one on its parent joint, or one lying along the parent's
 * bone towards a longer sibling (a twist or roll leaf between the elbow and the wrist).
 */
bool isHelperLeaf(const RestShape &s, int parent, int leaf)
{
    if (!s.children[leaf].empty())
        return false;
    const Vec3 d = s.positions[leaf] - s.positions[parent];
    if (d.norm() < 0.01 * s.height)
        return true;
    for (int sibling : s.children[parent]) {
        const Vec3 bone = s.positions[sibling] - s.positions[parent];
        if (sibling == leaf || bone.norm() <= d.norm())
            continue;
        const double t = d.dot(bone) / bone.squaredNorm();
        if (t > 0 && t < 1 && (d - t * bone).norm() < 0.1 * bone.norm())
            return true;
    }
    return false;
}

/** Children of a joint that branch off on their own: fingers, toes, a heel, face bones, eyes. */
int branchCount(const RestShape &s, int joint)
{
    return static_cast<int>(std::count_if(s.children[joint].begin(), s.children[joint].end(),
                                          [&](int c) { return !isHelperLeaf(s, joint, c); }));
}

double boneLength(const RestShape &s, const std::vector<int> &path, size_t i)
{
    return (s.positions[path[i + 1]] - s.positions[path[i]]).norm();
}

/** The parent of the path's leaf when its last bone is short against the limb's longest bone. */
int beforeShortLastBone(const RestShape &s, const std::vector<int> &path)
{
    const size_t n = path.size();
    if (n < 3)
        return path.back();
    double longest = 0;
    for (size_t i = 0; i + 2 < n; ++i)
        longest = std::max(longest, boneLength(s, path, i));
    return boneLength(s, path, n - 2) < 0.8 * longest ? path[n - 2] : path.back();
}

/** Hand: the first joint where fingers branch, else the wrist before a short last bone. */
int handJoint(const RestShape &s, const Branch &arm)
{
    const auto path = pathDown(s.skeleton, arm.start, arm.tip);
    for (int j : path)
        if (branchCount(s, j) >= 2)
            return j;
    return beforeShortLastBone(s, path);
}

/**
 * Foot: the first joint where toes and a heel branch or whose bone turns forward (more horizontal
 * than vertical), else the ankle before a short last bone (a heel leaf alone).
 */
int footJoint(const RestShape &s, const Branch &leg)
{
    const auto path = pathDown(s.skeleton, leg.start, leg.tip);
    for (size_t i = 0; i + 1 < path.size(); ++i) {
        const Vec3 bone = s.positions[path[i + 1]] - s.positions[path[i]];
        if (branchCount(s, path[i]) >= 2 || std::hypot(bone.x(), bone.z()) > std::abs(bone.y()))
            return path[i];
    }
    return beforeShortLastBone(s, path);
}

/**
 * Head: on the neck above the chest, the first joint where face bones, eyes or a jaw branch (up
 * to the joint it sits on, as Rigify's "face" sits on spine.006). Without one, the parent of the
 * top leaf when that leaf is a head's End Site, or the top leaf itself when its bone is as short
 * as a neck's (a glTF head with no tail).
 */
int headJoint(const RestShape &s, const std::vector<int> &spine, size_t chest)
{
    for (size_t i = chest + 1; i + 1 < spine.size(); ++i) {
        if (branchCount(s, spine[i]) < 2)
            continue;
        size_t h = i;
        while (h > chest + 1 && (s.positions[spine[h]] - s.positions[spine[h - 1]]).norm() < 0.01 * s.height)
            --h;
        return spine[h];
    }
    const size_t n = spine.size();
    return boneLength(s, spine, n - 2) < 0.06 * s.height && n - 1 > chest + 1 ? spine[n - 1] : spine[n - 2];
}

/** Long arms along the spine from the pelvis to the head top, that do not reach the floor. */
std::vector<Branch> armBranches(const RestShape &s, const std::vector<int> &spine)
{
    std::vector<Branch> arms;
    for (size_t i = 1; i + 1 < spine.size(); ++i) {
        for (int c : s.children[spine[i]]) {
            if (c == spine[i + 1])
                continue;
            const Branch b = branchOf(s, spine[i], c);
            if (b.reach.norm() >= 0.15 * s.height && !reachesFloor(s, b))
                arms.push_back(b);
            else if (reachesFloor(s, b))
                return {}; // a front leg: four legs are not a humanoid
        }
    }
    std::sort(arms.begin(), arms.end(),
              [](const Branch &a, const Branch &b) { return a.reach.norm() > b.reach.norm(); });
    return arms;
}

/** The leaf under `joint` farthest from it. */
int farthestLeaf(const RestShape &s, int joint)
{
    return s.children[joint].empty() ? joint : branchOf(s, joint, joint).tip;
}

/**
 * The character's left axis: up x forward, forward along the feet (from the ankles to their
 * toes); the convention's +Z when the feet do not point (no toes, or a heel alone).
 */
Vec3 leftAxis(const RestShape &s, int footA, int footB)
{
    Vec3 forward = Vec3::Zero();
    for (int foot : {footA, footB}) {
        const Vec3 d = s.positions[farthestLeaf(s, foot)] - s.positions[foot];
        if (std::hypot(d.x(), d.z()) > std::abs(d.y()))
            forward += Vec3(d.x(), 0, d.z());
    }
    if (forward.norm() < 0.02 * s.height)
        forward = Vec3::UnitZ();
    return Vec3::UnitY().cross(forward.normalized());
}

/** Orders two branches (left, right) along the left axis; false when they cannot be told apart. */
bool orderLeftRight(const RestShape &s, const Vec3 &left, Branch &a, Branch &b)
{
    const double da = s.positions[a.tip].dot(left), db = s.positions[b.tip].dot(left);
    if (std::abs(da - db) < 1e-3 * s.height)
        return false;
    if (da < db)
        std::swap(a, b);
    return true;
}

std::optional<HumanoidMap> mapAtPelvis(const RestShape &s, int pelvis)
{
    std::vector<Branch> legs, ups;
    for (int c : s.children[pelvis]) {
        const Branch b = branchOf(s, pelvis, c);
        if (isLeg(s, b))
            legs.push_back(b);
        else if (isUp(s, b))
            ups.push_back(b);
    }
    if (legs.size() != 2 || ups.empty())
        return std::nullopt;
    const Branch &up = *std::max_element(ups.begin(), ups.end(), [&](const Branch &a, const Branch &b) {
        return s.positions[a.highest].y() < s.positions[b.highest].y();
    });
    std::vector<int> spine = pathDown(s.skeleton, up.start, up.highest);
    spine.insert(spine.begin(), pelvis);
    std::vector<Branch> arms = armBranches(s, spine);
    if (arms.size() < 2 || spine.size() < 3)
        return std::nullopt;
    const Vec3 left = leftAxis(s, footJoint(s, legs[0]), footJoint(s, legs[1]));
    if (!orderLeftRight(s, left, arms[0], arms[1]) || !orderLeftRight(s, left, legs[0], legs[1]))
        return std::nullopt;
    size_t chest = 0; // where the arms leave the spine
    for (size_t i = 0; i < spine.size(); ++i)
        for (int arm : {arms[0].start, arms[1].start})
            if (s.skeleton.parents[arm] == spine[i])
                chest = std::max(chest, i);
    HumanoidMap map;
    map.root = pelvis;
    map.extremities = {headJoint(s, spine, chest), handJoint(s, arms[0]), handJoint(s, arms[1]),
                       footJoint(s, legs[0]), footJoint(s, legs[1])};
    return map;
}

std::optional<HumanoidMap> mapFromTopology(const Skeleton &skeleton)
{
    const RestShape s = restShape(skeleton);
    if (s.height <= 0)
        return std::nullopt;
    for (int j = 0; j < skeleton.size(); ++j)
        if (s.children[j].size() >= 3)
            if (auto map = mapAtPelvis(s, j))
                return map;
    return std::nullopt;
}

// ---- Checks -----------------------------------------------------------------------------------

bool isAncestor(const Skeleton &skeleton, int ancestor, int joint)
{
    for (int j = skeleton.parents[joint]; j >= 0; j = skeleton.parents[j])
        if (j == ancestor)
            return true;
    return false;
}

int rootOf(const Skeleton &skeleton, int joint)
{
    while (skeleton.parents[joint] >= 0)
        joint = skeleton.parents[joint];
    return joint;
}

/** Why a complete map is not a usable humanoid, or an empty string when it is. */
std::string structureProblem(const Skeleton &skeleton, const HumanoidMap &map)
{
    const int tree = rootOf(skeleton, map.root);
    for (int a = 0; a < kExtremityCount; ++a) {
        const int ja = map.extremities[a];
        if (ja == map.root)
            return std::string(kExtremityIds[a]) + " is the root joint";
        if (rootOf(skeleton, ja) != tree)
            return std::string(kExtremityIds[a]) + " (" + skeleton.names[ja] +
                   ") is not connected to the root";
        for (int b = 0; b < kExtremityCount; ++b) {
            const int jb = map.extremities[b];
            if (a != b && (ja == jb || isAncestor(skeleton, ja, jb)))
                return std::string(kExtremityIds[b]) + " (" + skeleton.names[jb] + ") lies on or below " +
                       kExtremityIds[a] + " (" + skeleton.names[ja] + ")";
        }
    }
    return {};
}

bool usable(const Skeleton &skeleton, const HumanoidMap &map)
{
    return map.complete() && structureProblem(skeleton, map).empty();
}

int commonAncestor(const Skeleton &skeleton, int a, int b)
{
    for (int i = a; i >= 0; i = skeleton.parents[i])
        if (i == b || isAncestor(skeleton, i, b))
            return i;
    return -1;
}

} // namespace

const char *extremityId(Extremity e)
{
    return kExtremityIds[static_cast<int>(e)];
}

std::optional<Extremity> extremityFromId(std::string_view id)
{
    for (int e = 0; e < kExtremityCount; ++e)
        if (id == kExtremityIds[e])
            return static_cast<Extremity>(e);
    return std::nullopt;
}

bool HumanoidMap::complete() const
{
    return root >= 0 && std::all_of(extremities.begin(), extremities.end(), [](int j) { return j >= 0; });
}

std::optional<HumanoidMap> findHumanoid(const Skeleton &skeleton)
{
    if (skeleton.size() < 6 || !skeleton.validate())
        return std::nullopt;
    HumanoidMap named = humanoidMapFromNames(skeleton);
    if (usable(skeleton, named))
        return named;
    const std::optional<HumanoidMap> shaped = mapFromTopology(skeleton);
    HumanoidMap merged = named;
    for (int e = 0; e < kExtremityCount; ++e)
        if (merged.extremities[e] < 0 && shaped)
            merged.extremities[e] = shaped->extremities[e];
    if (merged.root < 0) {
        const int lf = merged.joint(Extremity::LeftFoot), rf = merged.joint(Extremity::RightFoot);
        merged.root = shaped ? shaped->root : (lf >= 0 && rf >= 0 ? commonAncestor(skeleton, lf, rf) : -1);
    }
    if (usable(skeleton, merged))
        return merged;
    if (shaped && usable(skeleton, *shaped))
        return shaped;
    return std::nullopt;
}

Expected<HumanoidMap> applyHumanoidOverride(const Skeleton &skeleton, std::optional<HumanoidMap> found,
                                            const std::map<std::string, std::string> &override_)
{
    HumanoidMap map = found.value_or(HumanoidMap{});
    std::vector<std::string> problems;
    for (const auto &[key, name] : override_) {
        const std::optional<Extremity> e = extremityFromId(key);
        if (!e && key != "root") {
            problems.push_back("unknown key '" + key +
                               "' (use root, head, left_hand, right_hand, left_foot, right_foot)");
            continue;
        }
        const int joint = skeleton.find(name);
        if (joint < 0) {
            problems.push_back("no joint named '" + name + "' for " + key);
            continue;
        }
        (e ? map.extremities[static_cast<int>(*e)] : map.root) = joint;
    }
    if (problems.empty() && !map.complete()) {
        std::string missing;
        if (map.root < 0)
            missing += " root";
        for (int e = 0; e < kExtremityCount; ++e)
            if (map.extremities[e] < 0)
                missing += std::string(" ") + kExtremityIds[e];
        problems.push_back("the rig does not give" + missing + "; name them in \"humanoid\"");
    }
    if (problems.empty())
        if (std::string p = structureProblem(skeleton, map); !p.empty())
            problems.push_back(p);
    if (problems.empty())
        return map;
    std::string message = "humanoid override: " + problems[0];
    for (size_t i = 1; i < problems.size(); ++i)
        message += "; " + problems[i];
    return makeError(message);
}

} // namespace linea
