// Which aiNodes are joints, in what order, and where they sit in the rest pose.
//
// Joint set: nodes that meshes reference as bones, the nodes between two bones, a node where
// three or more bone chains meet (a pelvis without skin weights), and end-site leaves right under
// a joint (so an extremity keeps its own bone: head to head top). Nodes above the topmost bones
// (an "Armature" with its scale and axis change) are not joints; their transforms are baked into
// the roots. Without any mesh bones (BVH, a bare FBX skeleton) every node is a joint except the
// scene root (unless it is animated, as BVH's ROOT is), mesh-only nodes, lights, cameras,
// Assimp's helper nodes and the End Site stubs Linea's BVH export writes (isExportStub).
#include "character/assimpscene.h"

#include <Eigen/SVD>
#include <algorithm>
#include <functional>
#include <set>
#include <string_view>

namespace linea {

Mat4 toMat4(const aiMatrix4x4 &m)
{
    Mat4 r;
    r << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
    return r;
}

namespace {

using NodeSet = std::set<const aiNode *>;

bool isHelper(const aiNode *node)
{
    return std::string_view(node->mName.C_Str()).find("$AssimpFbx$") != std::string_view::npos;
}

// Scene nodes may sit above the joints (the scene root, an armature, a null): a few more levels.
constexpr int kMaxNodeDepth = kMaxJointDepth + 8;

/** Refuses trees nested deeper than kMaxNodeDepth, with an explicit stack. */
Status checkNesting(const aiNode &root)
{
    std::vector<std::pair<const aiNode *, int>> stack{{&root, 0}};
    while (!stack.empty()) {
        const auto [node, depth] = stack.back();
        stack.pop_back();
        if (depth > kMaxNodeDepth)
            return makeError("its nodes nest more than " + std::to_string(kMaxNodeDepth) +
                             " deep; Linea poses chains of up to " + std::to_string(kMaxJointDepth) + " joints");
        for (unsigned i = 0; i < node->mNumChildren; ++i)
            stack.emplace_back(node->mChildren[i], depth + 1);
    }
    return {};
}

void collectWorld(const aiNode *node, const Mat4 &parent, std::map<const aiNode *, Mat4> &world)
{
    const Mat4 w = parent * toMat4(node->mTransformation);
    world[node] = w;
    for (unsigned i = 0; i < node->mNumChildren; ++i)
        collectWorld(node->mChildren[i], w, world);
}

/** Nodes referenced as bones by any mesh. */
NodeSet boneNodes(const aiScene &scene)
{
    NodeSet bones;
    for (unsigned m = 0; m < scene.mNumMeshes; ++m)
        for (unsigned b = 0; b < scene.mMeshes[m]->mNumBones; ++b)
            if (const aiNode *n = scene.mRootNode->FindNode(scene.mMeshes[m]->mBones[b]->mName))
                bones.insert(n);
    return bones;
}

/** Marks the nodes strictly between a marked node and a marked ancestor. */
void markBetween(NodeSet &marked)
{
    const NodeSet seeds = marked;
    for (const aiNode *n : seeds) {
        std::vector<const aiNode *> path;
        for (const aiNode *p = n->mParent; p; p = p->mParent) {
            if (marked.count(p)) {
                marked.insert(path.begin(), path.end());
                break;
            }
            path.push_back(p);
        }
    }
}

bool subtreeHasMarked(const aiNode *node, const NodeSet &marked)
{
    if (marked.count(node))
        return true;
    for (unsigned i = 0; i < node->mNumChildren; ++i)
        if (subtreeHasMarked(node->mChildren[i], marked))
            return true;
    return false;
}

/** A weightless pelvis: an unmarked node from which three or more bone chains hang. */
bool markBranchPoints(const aiNode *node, NodeSet &marked, const aiNode *sceneRoot)
{
    bool changed = false;
    if (node != sceneRoot && !marked.count(node) && !isHelper(node)) {
        int chains = 0;
        for (unsigned i = 0; i < node->mNumChildren; ++i)
            chains += subtreeHasMarked(node->mChildren[i], marked) ? 1 : 0;
        if (chains >= 3)
            changed = marked.insert(node).second;
    }
    for (unsigned i = 0; i < node->mNumChildren; ++i)
        changed |= markBranchPoints(node->mChildren[i], marked, sceneRoot);
    return changed;
}

/** End sites: childless, meshless nodes right under a joint (Blender "_end", Mixamo "_End", Max "Nub"). */
void markEndSites(const aiScene &scene, NodeSet &marked)
{
    NodeSet excluded;
    for (unsigned i = 0; i < scene.mNumLights; ++i)
        excluded.insert(scene.mRootNode->FindNode(scene.mLights[i]->mName));
    for (unsigned i = 0; i < scene.mNumCameras; ++i)
        excluded.insert(scene.mRootNode->FindNode(scene.mCameras[i]->mName));
    const NodeSet joints = marked;
    for (const aiNode *joint : joints) {
        for (unsigned i = 0; i < joint->mNumChildren; ++i) {
            const aiNode *c = joint->mChildren[i];
            if (c->mNumChildren == 0 && c->mNumMeshes == 0 && !isHelper(c) && !excluded.count(c))
                marked.insert(c);
        }
    }
}

bool isAnimated(const aiScene &scene, const aiNode *node)
{
    for (unsigned a = 0; a < scene.mNumAnimations; ++a)
        for (unsigned c = 0; c < scene.mAnimations[a]->mNumChannels; ++c)
            if (scene.mAnimations[a]->mChannels[c]->mNodeName == node->mName)
                return true;
    return false;
}

/** A node that only carries geometry: it has meshes, and so does everything below it. */
bool isMeshOnly(const aiNode *node)
{
    if (node->mNumMeshes == 0)
        return false;
    for (unsigned i = 0; i < node->mNumChildren; ++i)
        if (!isMeshOnly(node->mChildren[i]))
            return false;
    return true;
}

/**
 * The End Site that Linea's BVH export writes under a leaf beside other children (docs/export.md):
 * Assimp's "EndSite_<leaf>", the leaf's only child, repeating the leaf's own offset. It stands for
 * no point of the rig (the leaf was its end; BVH wants an End Site there), so it is not a joint,
 * and a rig exported and imported again is the same skeleton (issue 16). Other End Sites are.
 */
bool isExportStub(const aiNode *node)
{
    const aiNode *leaf = node->mParent;
    if (!leaf || !leaf->mParent || leaf->mNumChildren != 1 || leaf->mParent->mNumChildren < 2 ||
        node->mNumChildren != 0 || node->mNumMeshes != 0)
        return false;
    if (std::string_view(node->mName.C_Str()) != "EndSite_" + std::string(leaf->mName.C_Str()))
        return false;
    const aiMatrix4x4 &a = node->mTransformation, &b = leaf->mTransformation;
    const aiMatrix4x4 translation(1, 0, 0, b.a4, 0, 1, 0, b.b4, 0, 0, 1, b.c4, 0, 0, 0, 1);
    const bool moved = b.a4 != 0 || b.b4 != 0 || b.c4 != 0;
    return moved && a == b && b == translation; // BVH offsets: pure translations, written alike
}

NodeSet hierarchyJoints(const aiScene &scene)
{
    NodeSet excluded;
    for (unsigned i = 0; i < scene.mNumLights; ++i)
        if (const aiNode *n = scene.mRootNode->FindNode(scene.mLights[i]->mName))
            excluded.insert(n);
    for (unsigned i = 0; i < scene.mNumCameras; ++i)
        if (const aiNode *n = scene.mRootNode->FindNode(scene.mCameras[i]->mName))
            excluded.insert(n);
    NodeSet joints;
    std::function<void(const aiNode *)> visit = [&](const aiNode *node) {
        if (excluded.count(node) || isMeshOnly(node) || isExportStub(node))
            return;
        const bool isRoot = node == scene.mRootNode;
        if (!isHelper(node) && (!isRoot || isAnimated(scene, node)))
            joints.insert(node);
        for (unsigned i = 0; i < node->mNumChildren; ++i)
            visit(node->mChildren[i]);
    };
    visit(scene.mRootNode);
    return joints;
}

NodeSet jointNodes(const aiScene &scene)
{
    NodeSet marked = boneNodes(scene);
    if (marked.empty())
        return hierarchyJoints(scene);
    do
        markBetween(marked);
    while (markBranchPoints(scene.mRootNode, marked, scene.mRootNode));
    std::erase_if(marked, isHelper);
    markEndSites(scene, marked);
    return marked;
}

/** Preorder of the joints, parents before children; the largest tree first (it holds joint 0). */
void orderJoints(const aiNode *sceneRoot, const NodeSet &joints, SceneSkeleton &out)
{
    std::vector<std::vector<std::pair<const aiNode *, const aiNode *>>> trees; // (node, parent joint)
    std::function<void(const aiNode *, const aiNode *)> visit = [&](const aiNode *node,
                                                                    const aiNode *parent) {
        if (joints.count(node)) {
            if (!parent)
                trees.emplace_back();
            trees.back().emplace_back(node, parent);
            parent = node;
        }
        for (unsigned i = 0; i < node->mNumChildren; ++i)
            visit(node->mChildren[i], parent);
    };
    visit(sceneRoot, nullptr);
    std::stable_sort(trees.begin(), trees.end(),
                     [](const auto &a, const auto &b) { return a.size() > b.size(); });
    std::map<const aiNode *, int> index;
    for (const auto &tree : trees) {
        for (const auto &[node, parent] : tree) {
            index[node] = static_cast<int>(out.nodes.size());
            out.nodes.push_back(node);
            out.skeleton.names.emplace_back(node->mName.C_Str());
            out.skeleton.parents.push_back(parent ? index.at(parent) : -1);
        }
    }
}

/** World bind matrix of each bone: the mesh node's world transform times the inverse offset. */
std::map<std::string, Mat4> boneBinds(const aiScene &scene, const std::map<const aiNode *, Mat4> &world)
{
    std::map<std::string, Mat4> binds;
    std::function<void(const aiNode *)> visit = [&](const aiNode *node) {
        for (unsigned k = 0; k < node->mNumMeshes; ++k) {
            const aiMesh *mesh = scene.mMeshes[node->mMeshes[k]];
            for (unsigned b = 0; b < mesh->mNumBones; ++b)
                binds.emplace(mesh->mBones[b]->mName.C_Str(),
                              world.at(node) * toMat4(mesh->mBones[b]->mOffsetMatrix).inverse());
        }
        for (unsigned i = 0; i < node->mNumChildren; ++i)
            visit(node->mChildren[i]);
    };
    visit(scene.mRootNode);
    return binds;
}

/** The rotation nearest to an affine matrix's linear part (polar decomposition). */
Quat rotationOf(const Mat4 &m)
{
    const Eigen::JacobiSVD<Mat3> svd(m.topLeftCorner<3, 3>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat3 u = svd.matrixU();
    if ((u * svd.matrixV().transpose()).determinant() < 0)
        u.col(2) *= -1; // a mirror: keep a proper rotation, the positions still carry the flip
    return Quat(u * svd.matrixV().transpose()).normalized();
}

/** Rest pose: bones from their bind matrices, other joints from node transforms relative to their parent. */
void restPose(const aiScene &scene, SceneSkeleton &out)
{
    const auto binds = boneBinds(scene, out.world);
    Skeleton &s = out.skeleton;
    std::vector<Quat> worldRotation(out.nodes.size());
    for (size_t i = 0; i < out.nodes.size(); ++i) {
        const aiNode *node = out.nodes[i];
        const int p = s.parents[i];
        auto bind = binds.find(node->mName.C_Str());
        if (bind != binds.end())
            out.bindWorld.push_back(bind->second);
        else if (p >= 0)
            out.bindWorld.push_back(out.bindWorld[p] * out.world.at(out.nodes[p]).inverse() *
                                    out.world.at(node));
        else
            out.bindWorld.push_back(out.world.at(node));
        // Our joints are rigid: scale goes into the positions, the rotation is the nearest one.
        const Vec3 position = out.bindWorld[i].topRightCorner<3, 1>();
        worldRotation[i] = rotationOf(out.bindWorld[i]);
        const Vec3 parentPosition = p >= 0 ? Vec3(out.bindWorld[p].topRightCorner<3, 1>()) : Vec3::Zero();
        const Quat parentRotation = p >= 0 ? worldRotation[p] : Quat::Identity();
        s.restTranslations.push_back(parentRotation.conjugate() * (position - parentPosition));
        s.restRotations.push_back((parentRotation.conjugate() * worldRotation[i]).normalized());
        out.jointByName.emplace(s.names[i], static_cast<int>(i));
    }
}

} // namespace

Expected<SceneSkeleton> sceneSkeleton(const aiScene &scene, const std::string &fileName)
{
    // Before anything walks the tree recursively (the walks above): a file of 100,000 nested joints.
    if (Status nesting = checkNesting(*scene.mRootNode); !nesting)
        return makeError("cannot import '" + fileName + "': " + nesting.message());
    SceneSkeleton out;
    collectWorld(scene.mRootNode, Mat4::Identity(), out.world);
    const NodeSet joints = jointNodes(scene);
    if (joints.size() > static_cast<size_t>(kMaxJoints))
        return makeError("cannot import '" + fileName + "': it has " + std::to_string(joints.size()) +
                         " joints; Linea poses rigs of up to " + std::to_string(kMaxJoints));
    orderJoints(scene.mRootNode, joints, out);
    if (out.nodes.size() < 2)
        return makeError("'" + fileName +
                         "' has no skeleton: no mesh has bones and no node hierarchy "
                         "holds joints; Linea needs a rigged character (BVH, FBX, glTF, Collada, .x)");
    restPose(scene, out);
    if (Status valid = out.skeleton.validate(); !valid)
        return makeError("cannot import '" + fileName + "': " + valid.message());
    return out;
}

} // namespace linea
