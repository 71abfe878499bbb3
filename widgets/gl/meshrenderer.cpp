#include "gl/meshrenderer.h"

#include "gl/glprogram.h"
#include "gl/shaders.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace linea {

namespace {

constexpr GLuint kJointBlockBinding = 0;

struct GpuVertex {
    float position[3], normal[3], color[3], weights[4];
    GLint joints[4];
};

// Wood grain, once per vertex on the CPU (value noise of the bind-space position): the shader
// used to evaluate eight hashes a pixel, the largest cost of a software-rendered frame.
float hash(const Vec3f &q)
{
    Vec3f p = (q * 0.3183099f + Vec3f::Constant(0.1f)).unaryExpr([](float x) { return x - std::floor(x); });
    p *= 17.0f;
    const float h = p.x() * p.y() * p.z() * (p.x() + p.y() + p.z());
    return h - std::floor(h);
}

float noise(const Vec3f &x)
{
    const Vec3f i = x.unaryExpr([](float v) { return std::floor(v); });
    Vec3f f = x - i;
    f = f.cwiseProduct(f).cwiseProduct(Vec3f::Constant(3.0f) - 2.0f * f);
    const auto h = [&](float a, float b, float c) { return hash(i + Vec3f(a, b, c)); };
    const auto mix = [](float a, float b, float t) { return a + (b - a) * t; };
    return mix(mix(mix(h(0, 0, 0), h(1, 0, 0), f.x()), mix(h(0, 1, 0), h(1, 1, 0), f.x()), f.y()),
               mix(mix(h(0, 0, 1), h(1, 0, 1), f.x()), mix(h(0, 1, 1), h(1, 1, 1), f.x()), f.y()), f.z());
}

float grain(const Vec3f &p, float unit)
{
    const Vec3f q = (p / unit).cwiseProduct(Vec3f(9.0f, 1.6f, 9.0f));
    return 0.93f + 0.07f * std::sin((noise(q) * 7.0f + q.x() * 0.7f) * 6.2831853f);
}

std::vector<GpuVertex> gpuVertices(const SkinnedMesh &mesh, float unit)
{
    std::vector<GpuVertex> out(mesh.vertexCount());
    const Vec3f woodFallback(0.72f, 0.48f, 0.28f);
    for (size_t i = 0; i < out.size(); ++i) {
        GpuVertex &v = out[i];
        const Vec3f n = i < mesh.normals.size() ? mesh.normals[i] : Vec3f::UnitY();
        const Vec3f c = (i < mesh.colors.size() ? mesh.colors[i] : woodFallback) * grain(mesh.positions[i], unit);
        for (int k = 0; k < 3; ++k) {
            v.position[k] = mesh.positions[i][k];
            v.normal[k] = n[k];
            v.color[k] = c[k];
        }
        // A vertex without skin data follows joint 0; unused slots must still index safely.
        const bool skinned = i < mesh.joints.size() && i < mesh.weights.size();
        for (int k = 0; k < 4; ++k) {
            int j = skinned ? mesh.joints[i][k] : 0;
            float w = skinned ? mesh.weights[i][k] : (k == 0 ? 1.0f : 0.0f);
            if (j < 0 || j >= shaders::kMaxJoints)
                j = 0, w = 0;
            v.joints[k] = j;
            v.weights[k] = w;
        }
    }
    return out;
}

} // namespace

bool MeshRenderer::initialize(QOpenGLExtraFunctions *gl)
{
    mGl = gl;
    mProgram = buildProgram(shaders::kMeshVertex, shaders::kMeshFragment);
    if (!mProgram)
        return false;
    const GLuint block = mGl->glGetUniformBlockIndex(mProgram->programId(), "JointBlock");
    mGl->glUniformBlockBinding(mProgram->programId(), block, kJointBlockBinding);
    mGl->glGenBuffers(1, &mJointBuffer);
    mGl->glBindBuffer(GL_UNIFORM_BUFFER, mJointBuffer);
    std::vector<float> identity(16 * shaders::kMaxJoints, 0.0f);
    for (int j = 0; j < shaders::kMaxJoints; ++j)
        for (int k = 0; k < 4; ++k)
            identity[16 * j + 5 * k] = 1.0f;
    mGl->glBufferData(GL_UNIFORM_BUFFER, identity.size() * sizeof(float), identity.data(), GL_DYNAMIC_DRAW);
    mGl->glBindBuffer(GL_UNIFORM_BUFFER, 0);
    return true;
}

void MeshRenderer::release()
{
    clearMeshes();
    if (mJointBuffer)
        mGl->glDeleteBuffers(1, &mJointBuffer);
    mJointBuffer = 0;
    mProgram.reset();
}

void MeshRenderer::clearMeshes()
{
    for (GpuMesh &m : mMeshes) {
        mGl->glDeleteVertexArrays(1, &m.vao);
        mGl->glDeleteBuffers(1, &m.vertices);
        mGl->glDeleteBuffers(1, &m.indices);
    }
    mMeshes.clear();
}

void MeshRenderer::setCharacter(const Character &character, float unit)
{
    clearMeshes();
    for (const SkinnedMesh &mesh : character.meshes) {
        const std::vector<GpuVertex> vertices = gpuVertices(mesh, unit);
        GpuMesh m;
        m.indexCount = static_cast<GLsizei>(mesh.indices.size());
        m.closed = mesh.closed;
        mGl->glGenVertexArrays(1, &m.vao);
        mGl->glGenBuffers(1, &m.vertices);
        mGl->glGenBuffers(1, &m.indices);
        mGl->glBindVertexArray(m.vao);
        mGl->glBindBuffer(GL_ARRAY_BUFFER, m.vertices);
        mGl->glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(GpuVertex), vertices.data(),
                          GL_STATIC_DRAW);
        mGl->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.indices);
        mGl->glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(std::uint32_t),
                          mesh.indices.data(), GL_STATIC_DRAW);
        const auto offset = [](size_t o) { return reinterpret_cast<const void *>(o); };
        const GLsizei stride = sizeof(GpuVertex);
        for (GLuint a = 0; a < 5; ++a)
            mGl->glEnableVertexAttribArray(a);
        mGl->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, offset(offsetof(GpuVertex, position)));
        mGl->glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, offset(offsetof(GpuVertex, normal)));
        mGl->glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, offset(offsetof(GpuVertex, color)));
        mGl->glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, offset(offsetof(GpuVertex, weights)));
        mGl->glVertexAttribIPointer(4, 4, GL_INT, stride, offset(offsetof(GpuVertex, joints)));
        mGl->glBindVertexArray(0);
        mMeshes.push_back(m);
    }
}

void MeshRenderer::setSkinning(std::span<const RigidTransform> skinning)
{
    const size_t count = std::min<size_t>(skinning.size(), shaders::kMaxJoints);
    std::vector<float> data(16 * count);
    for (size_t j = 0; j < count; ++j) {
        const Eigen::Matrix4f m = skinning[j].matrix().cast<float>();
        std::copy(m.data(), m.data() + 16, data.begin() + 16 * j); // column-major, as std140 wants
    }
    mGl->glBindBuffer(GL_UNIFORM_BUFFER, mJointBuffer);
    mGl->glBufferSubData(GL_UNIFORM_BUFFER, 0, data.size() * sizeof(float), data.data());
    mGl->glBindBuffer(GL_UNIFORM_BUFFER, 0);
}

void MeshRenderer::draw(const RenderFrame &frame, const MeshLook &look)
{
    if (!mProgram || mMeshes.empty())
        return;
    mGl->glEnable(GL_DEPTH_TEST);
    mGl->glDepthFunc(GL_LESS);
    mProgram->bind();
    mGl->glUniformMatrix4fv(mProgram->uniformLocation("uViewProjection"), 1, GL_FALSE,
                            frame.viewProjection.data());
    mProgram->setUniformValue("uEye", frame.eye.x(), frame.eye.y(), frame.eye.z());
    mProgram->setUniformValue("uKeyDir", frame.keyDir.x(), frame.keyDir.y(), frame.keyDir.z());
    mProgram->setUniformValue("uFillDir", frame.fillDir.x(), frame.fillDir.y(), frame.fillDir.z());
    mProgram->setUniformValue("uUnit", frame.unit);
    mProgram->setUniformValue("uTint", look.tint.x(), look.tint.y(), look.tint.z(), look.opacity);
    mProgram->setUniformValue("uTintAmount", look.tintAmount);
    const bool ghost = look.opacity < 1.0f;
    if (ghost) { // translucent and behind whatever is already drawn: no depth writes
        mGl->glDepthMask(GL_FALSE);
        mGl->glEnable(GL_BLEND);
        mGl->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    }
    mGl->glBindBufferBase(GL_UNIFORM_BUFFER, kJointBlockBinding, mJointBuffer);
    for (const GpuMesh &m : mMeshes) {
        if (m.closed)
            mGl->glEnable(GL_CULL_FACE);
        else
            mGl->glDisable(GL_CULL_FACE);
        mGl->glBindVertexArray(m.vao);
        mGl->glDrawElements(GL_TRIANGLES, m.indexCount, GL_UNSIGNED_INT, nullptr);
    }
    mGl->glDisable(GL_CULL_FACE);
    mGl->glBindVertexArray(0);
    mProgram->release();
    if (ghost) {
        mGl->glDepthMask(GL_TRUE);
        mGl->glDisable(GL_BLEND);
    }
}

} // namespace linea
