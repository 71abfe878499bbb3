#include "gl/colortarget.h"

namespace linea {

// An unsized GL_RGBA with BGRA data lets Mesa pick B8G8R8A8, the layout of an X window's
// framebuffer: a copy between the two is then a memcpy. With GL_RGBA8 (R8G8B8A8) llvmpipe
// converts every pixel of every copy into the window, ~10 ms a frame at 1600x1000.
void allocateLikeWindow(QOpenGLExtraFunctions &gl, int width, int height)
{
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_BGRA, GL_UNSIGNED_BYTE, nullptr);
}

void ColorTarget::release()
{
    if (mFbo) {
        mGl->glDeleteFramebuffers(1, &mFbo);
        mGl->glDeleteTextures(1, &mTexture);
    }
    mFbo = mTexture = 0;
    mWidth = mHeight = 0;
}

bool ColorTarget::ensure(int width, int height, bool *reallocated)
{
    const bool same = mFbo && mWidth == width && mHeight == height;
    if (reallocated)
        *reallocated = !same;
    if (same)
        return true;
    release();
    GLint previous = 0;
    mGl->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    mGl->glGenTextures(1, &mTexture);
    mGl->glBindTexture(GL_TEXTURE_2D, mTexture);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    allocateLikeWindow(*mGl, width, height);
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    mGl->glGenFramebuffers(1, &mFbo);
    mGl->glBindFramebuffer(GL_FRAMEBUFFER, mFbo);
    mGl->glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, mTexture, 0);
    const bool ok = mGl->glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    mGl->glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    if (!ok) {
        release();
        return false;
    }
    mWidth = width;
    mHeight = height;
    return true;
}

void ColorTarget::copyToBound()
{
    // Same size and format, no scaling: Mesa turns this blit into a plain copy.
    GLint target = 0;
    mGl->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    mGl->glBindFramebuffer(GL_READ_FRAMEBUFFER, mFbo);
    mGl->glBlitFramebuffer(0, 0, mWidth, mHeight, 0, 0, mWidth, mHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    mGl->glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
}

void ColorTarget::copyFrom(GLuint from)
{
    GLint previous = 0;
    mGl->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    mGl->glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    mGl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, mFbo);
    mGl->glBlitFramebuffer(0, 0, mWidth, mHeight, 0, 0, mWidth, mHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    mGl->glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

} // namespace linea
