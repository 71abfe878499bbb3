#pragma once

#include "gl/renderframe.h"
#include "scenegeometry.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include <memory>

namespace linea {

/**
 * The gradient backdrop and the floor y = 0 (a grid fading with distance plus the character's
 * soft contact shadow) in one full-screen pass at the far plane. Draw it after the opaque
 * character: the depth test then skips the pixels the character covers.
 */
class BackdropRenderer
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
    GLuint mVao = 0, mShadowTexture = 0;
    ShadowImage mShadow;
    bool mShadowDirty = false;

    void uploadShadow();
};

} // namespace linea
