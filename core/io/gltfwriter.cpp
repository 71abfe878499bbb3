#include "io/gltfwriter.h"

#include "io/atomicfile.h"

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include <memory>

namespace linea {

namespace {

aiMatrix4x4 toAi(const Mat4 &m)
{
    return aiMatrix4x4(float(m(0, 0)), float(m(0, 1)), float(m(0, 2)), float(m(0, 3)), float(m(1, 0)),
                       float(m(1, 1)), float(m(1, 2)), float(m(1, 3)), float(m(2, 0)), float(m(2, 1)),
                       float(m(2, 2)), float(m(2, 3)), float(m(3, 0)), float(m(3, 1)), float(m(3, 2)),
                       float(m(3, 3)));
}

aiVector3D toAi(const Vec3 &v) { return aiVector3D(float(v.x()), float(v.y()), float(v.z())); }
aiQuaternion toAi(const Quat &q) { return aiQuaternion(float(q.w()), float(q.x()), float(q.y()), float(q.z())); }

template <typename T>
T *newArray(size_t n)
{
    return n ? new T[n] : nullptr;
}

/** Joint nodes under the scene root, each at its local rest transform. */
void addJointNodes(aiNode *root, const Skeleton &sk, std::vector<aiNode *> &nodes)
{
    nodes.assign(sk.names.size(), nullptr);
    auto children = sk.children();
    std::vector<std::vector<aiNode *>> kids(sk.names.size());
    for (int j = 0; j < sk.size(); ++j) {
        nodes[j] = new aiNode(sk.names[j]);
        nodes[j]->mTransformation = toAi(RigidTransform{sk.restRotations[j], sk.restTranslations[j]}.matrix());
    }
    std::vector<aiNode *> roots;
    for (int j = 0; j < sk.size(); ++j) {
        aiNode *parent = sk.parents[j] < 0 ? root : nodes[sk.parents[j]];
        nodes[j]->mParent = parent;
        (sk.parents[j] < 0 ? roots : kids[sk.parents[j]]).push_back(nodes[j]);
    }
    auto attach = [](aiNode *parent, const std::vector<aiNode *> &list) {
        parent->mNumChildren = unsigned(list.size());
        parent->mChildren = newArray<aiNode *>(list.size());
        for (size_t i = 0; i < list.size(); ++i)
            parent->mChildren[i] = list[i];
    };
    for (int j = 0; j < sk.size(); ++j)
        attach(nodes[j], kids[j]);
    attach(root, roots);
}

aiMesh *makeMesh(const SkinnedMesh &src, const Skeleton &sk, const std::vector<RigidTransform> &restWorld)
{
    auto *mesh = new aiMesh();
    mesh->mName = src.name;
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mNumVertices = unsigned(src.positions.size());
    mesh->mVertices = newArray<aiVector3D>(src.positions.size());
    mesh->mNormals = newArray<aiVector3D>(src.positions.size());
    for (size_t v = 0; v < src.positions.size(); ++v) {
        mesh->mVertices[v] = aiVector3D(src.positions[v].x(), src.positions[v].y(), src.positions[v].z());
        const Vec3f n = src.normals.size() > v ? src.normals[v] : Vec3f(0, 1, 0);
        mesh->mNormals[v] = aiVector3D(n.x(), n.y(), n.z());
    }
    mesh->mNumFaces = unsigned(src.indices.size() / 3);
    mesh->mFaces = newArray<aiFace>(mesh->mNumFaces);
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        mesh->mFaces[f].mNumIndices = 3;
        mesh->mFaces[f].mIndices = new unsigned[3]{src.indices[3 * f], src.indices[3 * f + 1], src.indices[3 * f + 2]};
    }
    std::vector<std::vector<aiVertexWeight>> weights(sk.names.size());
    for (size_t v = 0; v < src.joints.size(); ++v)
        for (int k = 0; k < 4; ++k)
            if (src.weights[v][k] > 0 && src.joints[v][k] >= 0 && src.joints[v][k] < sk.size())
                weights[src.joints[v][k]].push_back(aiVertexWeight(unsigned(v), src.weights[v][k]));
    std::vector<aiBone *> bones;
    // Every joint becomes a bone, weighted or not: glTF's skin lists only bones as joints, and a
    // joint missing from it would come out of Blender as a plain empty instead of a bone.
    for (int j = 0; j < sk.size(); ++j) {
        auto *bone = new aiBone();
        bone->mName = sk.names[j];
        bone->mOffsetMatrix = toAi(restWorld[j].inverse().matrix()); // mesh at the origin in bind space
        bone->mNumWeights = unsigned(weights[j].size());
        bone->mWeights = newArray<aiVertexWeight>(weights[j].size());
        std::copy(weights[j].begin(), weights[j].end(), bone->mWeights);
        bones.push_back(bone);
    }
    mesh->mNumBones = unsigned(bones.size());
    mesh->mBones = newArray<aiBone *>(bones.size());
    std::copy(bones.begin(), bones.end(), mesh->mBones);
    return mesh;
}

aiAnimation *makeAnimation(const GltfExportInput &in)
{
    const Skeleton &sk = in.character->skeleton;
    auto *anim = new aiAnimation();
    anim->mName = in.takeName;
    anim->mTicksPerSecond = in.fps;
    anim->mDuration = double(in.frames.size() - 1);
    anim->mNumChannels = unsigned(sk.size());
    anim->mChannels = newArray<aiNodeAnim *>(sk.names.size());
    const size_t n = in.frames.size();
    for (int j = 0; j < sk.size(); ++j) {
        auto *ch = anim->mChannels[j] = new aiNodeAnim();
        ch->mNodeName = sk.names[j];
        ch->mNumPositionKeys = ch->mNumRotationKeys = unsigned(n);
        ch->mPositionKeys = newArray<aiVectorKey>(n);
        ch->mRotationKeys = newArray<aiQuatKey>(n);
        ch->mNumScalingKeys = 1;
        ch->mScalingKeys = new aiVectorKey[1]{aiVectorKey(0.0, aiVector3D(1, 1, 1))};
        for (size_t f = 0; f < n; ++f) {
            const Pose &pose = in.frames[f];
            const Vec3 t = sk.parents[j] < 0 ? Vec3(sk.restTranslations[j] + pose.root - sk.restTranslations[0])
                                              : sk.restTranslations[j];
            ch->mPositionKeys[f] = aiVectorKey(double(f), toAi(t));
            ch->mRotationKeys[f] = aiQuatKey(double(f), toAi(sk.restRotations[j] * pose.rotations[j]));
        }
    }
    return anim;
}

std::unique_ptr<aiScene> makeScene(const GltfExportInput &in)
{
    const Skeleton &sk = in.character->skeleton;
    const auto restWorld = restWorldTransforms(sk);
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode("Scene");
    std::vector<aiNode *> jointNodes;
    addJointNodes(scene->mRootNode, sk, jointNodes);

    const auto &meshes = in.character->meshes;
    scene->mNumMaterials = 1;
    scene->mMaterials = new aiMaterial *[1]{new aiMaterial()};
    const aiColor4D wood(0.78f, 0.58f, 0.38f, 1.0f);
    scene->mMaterials[0]->AddProperty(&wood, 1, AI_MATKEY_BASE_COLOR);
    scene->mNumMeshes = unsigned(meshes.size());
    scene->mMeshes = newArray<aiMesh *>(meshes.size());
    aiNode *root = scene->mRootNode;
    std::vector<aiNode *> children(root->mChildren, root->mChildren + root->mNumChildren);
    for (size_t m = 0; m < meshes.size(); ++m) {
        scene->mMeshes[m] = makeMesh(meshes[m], sk, restWorld);
        auto *node = new aiNode(meshes[m].name.empty() ? "Mesh" : meshes[m].name);
        node->mParent = root;
        node->mNumMeshes = 1;
        node->mMeshes = new unsigned[1]{unsigned(m)};
        children.push_back(node);
    }
    delete[] root->mChildren;
    root->mNumChildren = unsigned(children.size());
    root->mChildren = newArray<aiNode *>(children.size());
    std::copy(children.begin(), children.end(), root->mChildren);
    scene->mNumAnimations = 1;
    scene->mAnimations = new aiAnimation *[1]{makeAnimation(in)};
    return scene;
}

} // namespace

Status writeGlb(const GltfExportInput &in, const std::filesystem::path &path, const ExportProgressFn &progress)
{
    if (!in.character || in.character->skeleton.size() == 0 || in.frames.empty() || !(in.fps > 0))
        return makeError("glTF export needs a character, at least one frame and a positive frame rate");
    for (const Pose &pose : in.frames)
        if (pose.rotations.size() != in.character->skeleton.names.size() || !pose.isFinite())
            return makeError("glTF export got a pose that does not fit the character's skeleton");
    if (progress && !progress(0.0))
        return makeError("export cancelled");
    const auto scene = makeScene(in);
    Assimp::Exporter exporter;
    const aiExportDataBlob *blob = exporter.ExportToBlob(scene.get(), "glb2");
    if (!blob)
        return makeError(std::string("glTF export failed: ") + exporter.GetErrorString());
    if (progress && !progress(1.0))
        return makeError("export cancelled");
    return writeFileAtomically(path, std::string_view(static_cast<const char *>(blob->data), blob->size));
}

} // namespace linea
