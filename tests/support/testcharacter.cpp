#include "testcharacter.h"

namespace linea::test {

namespace {

// Appends a quad centred at c spanning c +- u +- v, facing u x v.
void addQuad(SkinnedMesh &mesh, const Vec3 &c, const Vec3 &u, const Vec3 &v, int joint)
{
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    const Vec3 normal = u.cross(v).normalized();
    const Vec3 corners[4] = {c - u - v, c + u - v, c + u + v, c - u + v};
    for (const Vec3 &p : corners) {
        mesh.positions.push_back(p.cast<float>());
        mesh.normals.push_back(normal.cast<float>());
        mesh.colors.push_back(Vec3f(0.72f, 0.45f, 0.24f));
        mesh.joints.push_back({joint, 0, 0, 0});
        mesh.weights.push_back({1.0f, 0.0f, 0.0f, 0.0f});
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
        mesh.indices.push_back(base + i);
}

// Appends a box of half width hw around the bone a -> b, rigidly weighted to joint.
void addBox(SkinnedMesh &mesh, const Vec3 &a, const Vec3 &b, double hw, int joint)
{
    const Vec3 axis = (b - a).normalized();
    const Vec3 side = axis.unitOrthogonal(), front = axis.cross(side);
    const Vec3 halfLength = (b - a) / 2;
    const Vec3 normals[4] = {side, -side, front, -front};
    for (const Vec3 &n : normals)
        addQuad(mesh, (a + b) / 2 + n * hw, halfLength, n.cross(axis) * hw, joint);
    addQuad(mesh, b, side * hw, axis.cross(side) * hw, joint);
    addQuad(mesh, a, side * hw, (-axis).cross(side) * hw, joint);
}

} // namespace

Character makeBoxFigure()
{
    Character c;
    c.spec = "test:boxfigure";
    Skeleton &s = c.skeleton;
    const int pelvis = s.addJoint("pelvis", -1, Vec3(0, 0.95, 0));
    const int spine = s.addJoint("spine", pelvis, Vec3(0, 0.45, 0));
    s.addJoint("head", spine, Vec3(0, 0.35, 0));
    for (const double side : {1.0, -1.0}) {
        const std::string p = side > 0 ? "left_" : "right_";
        const int hip = s.addJoint(p + "hip", pelvis, Vec3(0.1 * side, -0.05, 0));
        const int knee = s.addJoint(p + "knee", hip, Vec3(0, -0.43, 0));
        const int ankle = s.addJoint(p + "ankle", knee, Vec3(0, -0.42, 0));
        s.addJoint(p + "toe", ankle, Vec3(0, -0.03, 0.18));
        const int shoulder = s.addJoint(p + "shoulder", spine, Vec3(0.2 * side, 0.0, 0));
        const int elbow = s.addJoint(p + "elbow", shoulder, Vec3(0.0, -0.3, 0));
        s.addJoint(p + "hand", elbow, Vec3(0.0, -0.28, 0));
    }
    const std::vector<Vec3> world = worldPositions(s, Pose::rest(s));
    SkinnedMesh mesh;
    mesh.name = "boxes";
    for (int j = 1; j < s.size(); ++j) {
        const int parent = s.parents[j];
        const bool torso = s.names[j] == "spine";
        const bool head = s.names[j] == "head";
        addBox(mesh, world[parent], world[j], torso ? 0.15 : head ? 0.1 : 0.05, parent);
    }
    c.meshes.push_back(std::move(mesh));
    c.height = 1.75;
    return c;
}

} // namespace linea::test
