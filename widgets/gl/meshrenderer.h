#pragma once

#include "character/character.h"
#include "gl/renderframe.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include <memory>
#include <span>
#include <vector>

namespace linea {

/** Draws a character's skinned meshes, skinned on the GPU (4 weights, joint matrices in a UBO). */
class MeshRenderer
{
public:
    bool initialize(QOpenGLExtraFunctions *gl);
    void release();
    /** Uploads the meshes of a character (replacing any previous ones). */
    void setCharacter(const Character &character);
    /** Uploads the skinning transforms world_pose(j) * world_rest(j)^-1. */
    void setSkinning(std::span<const RigidTransform> skinning);
    void draw(const RenderFrame &frame);

private:
    struct GpuMesh {
        GLuint vao = 0, vertices = 0, indices = 0;
        GLsizei indexCount = 0;
    };
    void clearMeshes();

    QOpenGLExtraFunctions *mGl = nullptr;
    std::unique_ptr<QOpenGLShaderProgram> mProgram;
    std::vector<GpuMesh> mMeshes;
    GLuint mJointBuffer = 0;
};

} // namespace linea
