#pragma once

#include "character/character.h"
#include "gl/renderframe.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include <memory>
#include <span>
#include <vector>

namespace linea {

/** How a draw looks: the character itself (defaults) or a tinted, translucent onion-skin ghost. */
struct MeshLook {
    Vec3f tint = Vec3f::Zero();
    float tintAmount = 0; ///< 0: wood, 1: the tint colour
    float opacity = 1;    ///< below 1: blended, no depth writes
};

/** Draws a character's skinned meshes, skinned on the GPU (4 weights, joint matrices in a UBO). */
class MeshRenderer
{
public:
    bool initialize(QOpenGLExtraFunctions *gl);
    void release();
    /** Uploads the meshes of a character (replacing any previous ones); unit scales the grain. */
    void setCharacter(const Character &character, float unit);
    /** Uploads the skinning transforms world_pose(j) * world_rest(j)^-1. */
    void setSkinning(std::span<const RigidTransform> skinning);
    void draw(const RenderFrame &frame, const MeshLook &look = {});

private:
    struct GpuMesh {
        GLuint vao = 0, vertices = 0, indices = 0;
        GLsizei indexCount = 0;
        bool closed = false; ///< back faces culled
    };
    void clearMeshes();

    QOpenGLExtraFunctions *mGl = nullptr;
    std::unique_ptr<QOpenGLShaderProgram> mProgram;
    std::vector<GpuMesh> mMeshes;
    GLuint mJointBuffer = 0;
};

} // namespace linea
