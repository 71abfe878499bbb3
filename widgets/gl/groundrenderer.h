#pragma once

#include "gl/renderframe.h"
#include "scenegeometry.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include <memory>
#include <vector>

namespace linea {

/** The floor y = 0: a grid fading with distance plus the character's soft contact shadow. */
class GroundRenderer
{
public:
    bool initialize(QOpenGLExtraFunctions *gl);
    void release();
    /** The contact shadow, uploaded as a texture on the next draw. */
    void setShadow(ShadowImage shadow);
    void draw(const RenderFrame &frame);

private:
    QOpenGLExtraFunctions *mGl = nullptr;
    std::unique_ptr<QOpenGLShaderProgram> mProgram;
    GLuint mVao = 0, mBuffer = 0, mShadowTexture = 0;
    ShadowImage mShadow;
    bool mShadowDirty = false;

    void uploadShadow();
};

} // namespace linea
