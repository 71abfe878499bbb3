#include "io/fbxwriter.h"

#include "io/atomicfile.h"
#include "io/euler.h"
#include "io/fbxscene.h"

#include <algorithm>

namespace linea {

using namespace fbx;

namespace {

Node modelNode(std::int64_t id, const std::string &name, const std::string &type, const Vec3 &t, const Vec3 &r)
{
    Node model("Model", id, objectName(name, "Model"), type);
    model.add("Version", std::int32_t(232));
    Node &p = model.add("Properties70");
    p.add(property70("RotationActive", "bool", "", "", std::int32_t(1)));
    p.add(property70("InheritType", "enum", "", "", std::int32_t(1)));
    p.add(property70("ScalingMax", "Vector3D", "Vector", "", 0.0, 0.0, 0.0));
    p.add(property70("DefaultAttributeIndex", "int", "Integer", "", std::int32_t(0)));
    p.add(property70("Lcl Translation", "Lcl Translation", "", "A", t.x(), t.y(), t.z()));
    p.add(property70("Lcl Rotation", "Lcl Rotation", "", "A", r.x(), r.y(), r.z()));
    p.add(property70("Lcl Scaling", "Lcl Scaling", "", "A", 1.0, 1.0, 1.0));
    model.add("MultiLayer", std::int32_t(0));
    model.add("MultiTake", std::int32_t(0));
    model.add("Shading", true);
    model.add("Culling", std::string("CullingOff"));
    return model;
}

/** LimbNode models and attributes for every joint, parented through OO connections. */
std::vector<std::int64_t> addSkeleton(SceneBuilder &scene, const Skeleton &skeleton, double boneSize)
{
    std::vector<std::int64_t> ids(skeleton.names.size());
    for (int j = 0; j < skeleton.size(); ++j) {
        ids[j] = scene.newId();
        const std::int64_t attr = scene.newId();
        const Vec3 rot = eulerXYZDegrees(skeleton.restRotations[j]);
        scene.addObject(modelNode(ids[j], skeleton.names[j], "LimbNode", skeleton.restTranslations[j], rot), "Model");
        Node attribute("NodeAttribute", attr, objectName(skeleton.names[j], "NodeAttribute"), std::string("LimbNode"));
        attribute.add("Properties70").add(property70("Size", "double", "Number", "", boneSize));
        attribute.add("TypeFlags", std::string("Skeleton"));
        scene.addObject(std::move(attribute), "NodeAttribute");
        scene.connect(attr, ids[j]);
        scene.connect(ids[j], skeleton.parents[j] < 0 ? 0 : ids[skeleton.parents[j]]);
    }
    return ids;
}

Node geometryNode(std::int64_t id, const SkinnedMesh &mesh)
{
    Node geom("Geometry", id, objectName(mesh.name, "Geometry"), std::string("Mesh"));
    geom.add("Properties70");
    geom.add("GeometryVersion", std::int32_t(124));
    std::vector<double> vertices;
    vertices.reserve(mesh.positions.size() * 3);
    for (const Vec3f &p : mesh.positions)
        vertices.insert(vertices.end(), {double(p.x()), double(p.y()), double(p.z())});
    std::vector<std::int32_t> polygon(mesh.indices.begin(), mesh.indices.end());
    std::vector<double> normals;
    normals.reserve(mesh.indices.size() * 3);
    for (size_t i = 0; i < polygon.size(); ++i) {
        const Vec3f n = mesh.normals.empty() ? Vec3f(0, 1, 0) : mesh.normals[mesh.indices[i]];
        normals.insert(normals.end(), {double(n.x()), double(n.y()), double(n.z())});
        if (i % 3 == 2)
            polygon[i] = ~polygon[i]; // the last index of a polygon is stored as -(index + 1)
    }
    geom.add("Vertices", std::move(vertices));
    geom.add("PolygonVertexIndex", std::move(polygon));
    Node &n = geom.add("LayerElementNormal", std::int32_t(0));
    n.add("Version", std::int32_t(101));
    n.add("Name", std::string(""));
    n.add("MappingInformationType", std::string("ByPolygonVertex"));
    n.add("ReferenceInformationType", std::string("Direct"));
    n.add("Normals", std::move(normals));
    Node &layer = geom.add("Layer", std::int32_t(0));
    layer.add("Version", std::int32_t(100));
    Node &element = layer.add("LayerElement");
    element.add("Type", std::string("LayerElementNormal"));
    element.add("TypedIndex", std::int32_t(0));
    return geom;
}

/** Per joint, the vertices it influences and their weights. */
std::vector<std::pair<std::vector<std::int32_t>, std::vector<double>>> clusterWeights(const SkinnedMesh &mesh,
                                                                                      int jointCount)
{
    std::vector<std::pair<std::vector<std::int32_t>, std::vector<double>>> out(jointCount);
    for (size_t v = 0; v < mesh.joints.size(); ++v)
        for (int k = 0; k < 4; ++k) {
            const int j = mesh.joints[v][k];
            const float w = mesh.weights[v][k];
            if (w > 0 && j >= 0 && j < jointCount) {
                out[j].first.push_back(static_cast<std::int32_t>(v));
                out[j].second.push_back(w);
            }
        }
    return out;
}

/** The mesh model, geometry, skin, clusters; returns the mesh model's id for the bind pose. */
std::int64_t addMesh(SceneBuilder &scene, const SkinnedMesh &mesh, const Skeleton &skeleton,
                     const std::vector<std::int64_t> &jointIds, const std::vector<RigidTransform> &restWorld)
{
    const std::int64_t modelId = scene.newId(), geomId = scene.newId(), skinId = scene.newId();
    scene.addObject(modelNode(modelId, mesh.name, "Mesh", Vec3::Zero(), Vec3::Zero()), "Model");
    scene.addObject(geometryNode(geomId, mesh), "Geometry");
    Node skin("Deformer", skinId, objectName(mesh.name + " Skin", "Deformer"), std::string("Skin"));
    skin.add("Version", std::int32_t(101));
    skin.add("Link_DeformAcuracy", 50.0);
    scene.addObject(std::move(skin), "Deformer");
    scene.connect(modelId, 0);
    scene.connect(geomId, modelId);
    scene.connect(skinId, geomId);

    auto weights = clusterWeights(mesh, skeleton.size());
    for (int j = 0; j < skeleton.size(); ++j) {
        if (weights[j].first.empty())
            continue;
        const std::int64_t clusterId = scene.newId();
        Node cluster("Deformer", clusterId, objectName("Cluster " + skeleton.names[j], "SubDeformer"),
                     std::string("Cluster"));
        cluster.add("Version", std::int32_t(100));
        cluster.add("UserData", std::string(""), std::string(""));
        cluster.add("Indexes", std::move(weights[j].first));
        cluster.add("Weights", std::move(weights[j].second));
        // The mesh sits at the origin in bind space: Transform = bone^-1 * mesh, TransformLink = bone.
        cluster.add("Transform", matrixArray(restWorld[j].inverse().matrix()));
        cluster.add("TransformLink", matrixArray(restWorld[j].matrix()));
        scene.addObject(std::move(cluster), "Deformer");
        scene.connect(clusterId, skinId);
        scene.connect(jointIds[j], clusterId);
    }
    return modelId;
}

void addBindPose(SceneBuilder &scene, const std::vector<std::int64_t> &jointIds,
                 const std::vector<RigidTransform> &restWorld, const std::vector<std::int64_t> &meshIds)
{
    Node pose("Pose", scene.newId(), objectName("BindPose", "Pose"), std::string("BindPose"));
    pose.add("Type", std::string("BindPose"));
    pose.add("Version", std::int32_t(100));
    pose.add("NbPoseNodes", std::int32_t(jointIds.size() + meshIds.size()));
    for (size_t j = 0; j < jointIds.size(); ++j) {
        Node &pn = pose.add("PoseNode");
        pn.add("Node", jointIds[j]);
        pn.add("Matrix", matrixArray(restWorld[j].matrix()));
    }
    for (std::int64_t id : meshIds) {
        Node &pn = pose.add("PoseNode");
        pn.add("Node", id);
        pn.add("Matrix", matrixArray(Mat4::Identity()));
    }
    scene.addObject(std::move(pose), "Pose");
}

Node curveNode(std::int64_t id, const std::vector<std::int64_t> &times, std::vector<float> values)
{
    Node curve("AnimationCurve", id, objectName("", "AnimCurve"), std::string(""));
    curve.add("Default", values.empty() ? 0.0 : double(values.front()));
    curve.add("KeyVer", std::int32_t(4008));
    curve.add("KeyTime", times);
    curve.add("KeyValueFloat", std::move(values));
    curve.add("KeyAttrFlags", std::vector<std::int32_t>{0x4 | 0x100}); // linear keys
    curve.add("KeyAttrDataFloat", std::vector<float>{0, 0, 0, 0});
    curve.add("KeyAttrRefCount", std::vector<std::int32_t>{std::int32_t(times.size())});
    return curve;
}

/** One AnimationCurveNode (T or R) of a joint with its three d|X, d|Y, d|Z curves. */
void addChannel(SceneBuilder &scene, std::int64_t layerId, std::int64_t modelId, const char *kind,
                const std::vector<std::int64_t> &times, std::vector<Vec3> values)
{
    const std::int64_t nodeId = scene.newId();
    Node node("AnimationCurveNode", nodeId, objectName(kind, "AnimCurveNode"), std::string(""));
    Node &p = node.add("Properties70");
    const Vec3 first = values.empty() ? Vec3::Zero() : values.front();
    for (int a = 0; a < 3; ++a)
        p.add(property70(std::string("d|") + "XYZ"[a], "Number", "", "A", first[a]));
    scene.addObject(std::move(node), "AnimationCurveNode");
    scene.connect(nodeId, layerId);
    scene.connectProperty(nodeId, modelId, kind[0] == 'T' ? "Lcl Translation" : "Lcl Rotation");
    for (int a = 0; a < 3; ++a) {
        std::vector<float> component(values.size());
        for (size_t i = 0; i < values.size(); ++i)
            component[i] = static_cast<float>(values[i][a]);
        const std::int64_t curveId = scene.newId();
        scene.addObject(curveNode(curveId, times, std::move(component)), "AnimationCurve");
        scene.connectProperty(curveId, nodeId, std::string("d|") + "XYZ"[a]);
    }
}

bool addAnimation(SceneBuilder &scene, const FbxExportInput &in, const std::vector<std::int64_t> &jointIds,
                  const ExportProgressFn &progress)
{
    const Skeleton &sk = in.character->skeleton;
    const std::int64_t stackId = scene.newId(), layerId = scene.newId();
    const std::int64_t start = frameToTicks(in.firstFrame, in.fps);
    const std::int64_t stop = frameToTicks(in.firstFrame + double(in.frames.size()) - 1, in.fps);
    Node stack("AnimationStack", stackId, objectName(in.takeName, "AnimStack"), std::string(""));
    stack.nested = true;
    Node &sp = stack.add("Properties70");
    for (const char *name : {"LocalStart", "ReferenceStart"})
        sp.add(property70(name, "KTime", "Time", "", start));
    for (const char *name : {"LocalStop", "ReferenceStop"})
        sp.add(property70(name, "KTime", "Time", "", stop));
    scene.addObject(std::move(stack), "AnimationStack");
    Node layer("AnimationLayer", layerId, objectName("BaseLayer", "AnimLayer"), std::string(""));
    layer.nested = true;
    scene.addObject(std::move(layer), "AnimationLayer");
    scene.connect(layerId, stackId);

    std::vector<std::int64_t> times(in.frames.size());
    for (size_t i = 0; i < times.size(); ++i)
        times[i] = frameToTicks(in.firstFrame + double(i), in.fps);
    for (int j = 0; j < sk.size(); ++j) {
        std::vector<Vec3> rotations(in.frames.size());
        Vec3 previous = eulerXYZDegrees(sk.restRotations[j]);
        for (size_t i = 0; i < in.frames.size(); ++i)
            previous = rotations[i] = eulerXYZDegrees(sk.restRotations[j] * in.frames[i].rotations[j], previous);
        addChannel(scene, layerId, jointIds[j], "R", times, std::move(rotations));
        if (sk.parents[j] < 0) {
            std::vector<Vec3> translations(in.frames.size());
            for (size_t i = 0; i < in.frames.size(); ++i)
                translations[i] = sk.restTranslations[j] + (in.frames[i].root - sk.restTranslations[0]);
            addChannel(scene, layerId, jointIds[j], "T", times, std::move(translations));
        }
        if (progress && !progress(0.9 * double(j + 1) / sk.size()))
            return false;
    }
    return true;
}

Status validateInput(const FbxExportInput &in)
{
    if (!in.character || in.character->skeleton.size() == 0)
        return makeError("FBX export needs a character with a skeleton");
    if (in.frames.empty())
        return makeError("FBX export needs at least one frame");
    if (!(in.fps > 0 && in.fps <= 1000))
        return makeError("FBX export needs a frame rate between 0 and 1000 fps");
    for (const Pose &pose : in.frames)
        if (pose.rotations.size() != in.character->skeleton.names.size() || !pose.isFinite())
            return makeError("FBX export got a pose that does not fit the character's skeleton");
    return {};
}

} // namespace

Expected<std::string> buildFbx(const FbxExportInput &in, const ExportProgressFn &progress)
{
    if (Status s = validateInput(in); !s)
        return s.error();
    const Character &character = *in.character;
    const Skeleton &sk = character.skeleton;
    const auto restWorld = restWorldTransforms(sk);

    SceneBuilder scene;
    const auto jointIds = addSkeleton(scene, sk, std::max(character.height, 1e-3) * 0.02);
    std::vector<std::int64_t> meshIds;
    for (const SkinnedMesh &mesh : character.meshes)
        meshIds.push_back(addMesh(scene, mesh, sk, jointIds, restWorld));
    addBindPose(scene, jointIds, restWorld, meshIds);
    if (!addAnimation(scene, in, jointIds, progress))
        return makeError("export cancelled");

    const std::int64_t start = frameToTicks(in.firstFrame, in.fps);
    const std::int64_t stop = frameToTicks(in.firstFrame + double(in.frames.size()) - 1, in.fps);
    std::vector<Node> top = headerNodes();
    const double unitScaleFactor = in.metresPerUnit > 0 ? in.metresPerUnit * 100 : 100.0;
    top.push_back(globalSettingsNode(in.fps, start, stop, unitScaleFactor));
    top.push_back(documentsNode(in.takeName));
    top.emplace_back("References");
    top.push_back(scene.definitionsNode());
    top.push_back(scene.takeObjectsNode());
    top.push_back(scene.connectionsNode());
    top.push_back(takesNode(in.takeName, start, stop));
    std::string bytes = encodeBinary(top);
    if (progress && !progress(1.0))
        return makeError("export cancelled");
    return bytes;
}

Status writeFbx(const FbxExportInput &input, const std::filesystem::path &path, const ExportProgressFn &progress)
{
    auto bytes = buildFbx(input, progress);
    if (!bytes)
        return bytes.error();
    return writeFileAtomically(path, *bytes);
}

} // namespace linea
