#pragma once

#include <QOpenGLExtraFunctions>

namespace linea {

/** Allocates the bound 2-D texture in the layout a window's framebuffer has (copies stay cheap). */
void allocateLikeWindow(QOpenGLExtraFunctions &gl, int width, int height);

/** An RGBA8 texture with its framebuffer, for caching a rendered layer and copying it back. */
class ColorTarget
{
public:
    void initialize(QOpenGLExtraFunctions *gl) { mGl = gl; }
    void release();
    /**
     * (Re)allocates for the size; false when the driver refuses the framebuffer. *reallocated
     * tells whether the contents were lost (a new size).
     */
    bool ensure(int width, int height, bool *reallocated = nullptr);
    GLuint framebuffer() const { return mFbo; }
    /** Copies the whole target into the framebuffer bound for drawing (same size, no scaling). */
    void copyToBound();
    /** Copies the whole framebuffer `from` (same size) into this target. */
    void copyFrom(GLuint from);

private:
    QOpenGLExtraFunctions *mGl = nullptr;
    GLuint mFbo = 0, mTexture = 0;
    int mWidth = 0, mHeight = 0;
};

} // namespace linea
