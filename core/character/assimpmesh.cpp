// Assimp meshes to SkinnedMesh: world bind space, at most four renormalised weights a vertex.
#include "character/assimpscene.h"

#include <assimp/material.h>

#include <algorithm>
#include <functional>

namespace linea {

namespace {

const Vec3f kDefaultColor{0.8f, 0.8f, 0.8f};

Vec3f baseColor(const aiScene &scene, const aiMesh &mesh)
{
    aiColor4D c;
    if (mesh.mMaterialIndex < scene.mNumMaterials &&
        scene.mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, c) == aiReturn_SUCCESS)
        return {c.r, c.g, c.b};
    return kDefaultColor;
}

/** The joint a mesh without skin weights (or a vertex without any) follows: its node's nearest joint. */
int owningJoint(const aiNode *node, const SceneSkeleton &skeleton)
{
    for (const aiNode *n = node; n; n = n->mParent)
        if (auto it = skeleton.jointByName.find(n->mName.C_Str()); it != skeleton.jointByName.end())
            return it->second;
    return 0;
}

/** Keeps the four largest influences of every vertex and makes them sum to 1. */
void setWeights(const aiMesh &mesh, int fallbackJoint, const SceneSkeleton &skeleton, SkinnedMesh &out)
{
    std::vector<std::vector<std::pair<float, int>>> influences(mesh.mNumVertices);
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
        const aiBone *bone = mesh.mBones[b];
        const auto joint = skeleton.jointByName.find(bone->mName.C_Str());
        if (joint == skeleton.jointByName.end())
            continue;
        for (unsigned w = 0; w < bone->mNumWeights; ++w)
            if (bone->mWeights[w].mWeight > 0 && bone->mWeights[w].mVertexId < mesh.mNumVertices)
                influences[bone->mWeights[w].mVertexId].emplace_back(bone->mWeights[w].mWeight,
                                                                     joint->second);
    }
    for (auto &list : influences) {
        std::sort(list.begin(), list.end(), std::greater<>());
        list.resize(std::min<size_t>(list.size(), 4));
        float total = 0;
        for (const auto &[w, j] : list)
            total += w;
        std::array<int, 4> joints{fallbackJoint, 0, 0, 0};
        std::array<float, 4> weights{1, 0, 0, 0};
        for (size_t i = 0; i < list.size() && total > 0; ++i) {
            joints[i] = list[i].second;
            weights[i] = list[i].first / total;
        }
        out.joints.push_back(joints);
        out.weights.push_back(weights);
    }
}

SkinnedMesh convertMesh(const aiScene &scene, const aiMesh &mesh, const aiNode *node,
                        const SceneSkeleton &skeleton)
{
    SkinnedMesh out;
    out.name = mesh.mName.C_Str();
    const Mat4 world = skeleton.world.at(node);
    const Mat3 normalMatrix = world.topLeftCorner<3, 3>().inverse().transpose();
    const Vec3f color = baseColor(scene, mesh);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D &p = mesh.mVertices[v];
        out.positions.push_back((world * Vec4(p.x, p.y, p.z, 1)).head<3>().cast<float>());
        Vec3 n = Vec3::UnitY();
        if (mesh.HasNormals())
            n = normalMatrix * Vec3(mesh.mNormals[v].x, mesh.mNormals[v].y, mesh.mNormals[v].z);
        out.normals.push_back(n.norm() > 0 ? Vec3f(n.normalized().cast<float>()) : Vec3f(Vec3f::UnitY()));
        if (mesh.HasVertexColors(0))
            out.colors.emplace_back(mesh.mColors[0][v].r, mesh.mColors[0][v].g, mesh.mColors[0][v].b);
        else
            out.colors.push_back(color);
    }
    const bool mirrored = world.topLeftCorner<3, 3>().determinant() < 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace &face = mesh.mFaces[f];
        if (face.mNumIndices != 3)
            continue; // points and lines left over after triangulation
        out.indices.insert(out.indices.end(), {face.mIndices[0], face.mIndices[mirrored ? 2 : 1],
                                               face.mIndices[mirrored ? 1 : 2]});
    }
    setWeights(mesh, owningJoint(node, skeleton), skeleton, out);
    return out;
}

} // namespace

std::vector<SkinnedMesh> sceneMeshes(const aiScene &scene, const SceneSkeleton &skeleton)
{
    std::vector<SkinnedMesh> meshes;
    std::function<void(const aiNode *)> visit = [&](const aiNode *node) {
        for (unsigned k = 0; k < node->mNumMeshes; ++k) {
            const aiMesh *mesh = scene.mMeshes[node->mMeshes[k]];
            if (mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)
                meshes.push_back(convertMesh(scene, *mesh, node, skeleton));
        }
        for (unsigned i = 0; i < node->mNumChildren; ++i)
            visit(node->mChildren[i]);
    };
    visit(scene.mRootNode);
    std::erase_if(meshes, [](const SkinnedMesh &m) { return m.indices.empty(); });
    return meshes;
}

} // namespace linea
