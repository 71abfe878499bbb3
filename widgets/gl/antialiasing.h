#pragma once
// Antialiasing the character's edges: 4x MSAA on GPUs; on software GL (Mesa llvmpipe), where
// MSAA quadruples the cost of a frame, FXAA over the character's screen rectangle only.

#include "gl/aamode.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QRect>

#include <memory>
#include <span>

namespace linea {

/** A 4x multisampled colour + depth framebuffer, resolved into the widget's framebuffer. */
class MsaaTarget
{
public:
    void initialize(QOpenGLExtraFunctions *gl) { mGl = gl; }
    void release();
    /** (Re)allocates at the framebuffer size; false when the driver refuses. */
    bool ensure(int width, int height, int samples = 4);
    void bind();
    void resolveInto(GLuint framebuffer);

private:
    QOpenGLExtraFunctions *mGl = nullptr;
    GLuint mFbo = 0, mColor = 0, mDepth = 0;
    int mWidth = 0, mHeight = 0;
};

/** FXAA over rectangles of the bound framebuffer (it copies their bounding box to a texture). */
class FxaaPass
{
public:
    bool initialize(QOpenGLExtraFunctions *gl);
    void release();
    /**
     * Smooths the pixels of `regions` (framebuffer pixels, GL origin bottom-left, not
     * overlapping, e.g. tileRuns()); fbWidth/Height the whole target.
     */
    void apply(std::span<const QRect> regions, int fbWidth, int fbHeight);

private:
    QOpenGLExtraFunctions *mGl = nullptr;
    std::unique_ptr<QOpenGLShaderProgram> mProgram;
    GLuint mVao = 0, mTexture = 0;
    int mTexWidth = 0, mTexHeight = 0;
};

} // namespace linea
