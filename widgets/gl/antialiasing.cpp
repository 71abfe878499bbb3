#include "gl/antialiasing.h"

#include "gl/colortarget.h"
#include "gl/glprogram.h"
#include "gl/shaders.h"

#include <cstring>

namespace linea {

AaMode chooseAaMode(const char *glRenderer)
{
    const QByteArray forced = qgetenv("LINEA_AA");
    if (forced == "none")
        return AaMode::None;
    if (forced == "fxaa")
        return AaMode::Fxaa;
    if (forced == "msaa")
        return AaMode::Msaa;
    const bool software = glRenderer && (std::strstr(glRenderer, "llvmpipe") || std::strstr(glRenderer, "softpipe") ||
                                         std::strstr(glRenderer, "SWR"));
    return software ? AaMode::Fxaa : AaMode::Msaa;
}

const char *aaModeId(AaMode mode)
{
    switch (mode) {
    case AaMode::None:
        return "none";
    case AaMode::Fxaa:
        return "fxaa";
    case AaMode::Msaa:
        return "msaa4";
    }
    return "none";
}

void MsaaTarget::release()
{
    if (mFbo) {
        mGl->glDeleteFramebuffers(1, &mFbo);
        mGl->glDeleteRenderbuffers(1, &mColor);
        mGl->glDeleteRenderbuffers(1, &mDepth);
    }
    mFbo = mColor = mDepth = 0;
    mWidth = mHeight = 0;
}

bool MsaaTarget::ensure(int width, int height, int samples)
{
    if (mFbo && width == mWidth && height == mHeight)
        return true;
    release();
    mGl->glGenFramebuffers(1, &mFbo);
    mGl->glGenRenderbuffers(1, &mColor);
    mGl->glGenRenderbuffers(1, &mDepth);
    mGl->glBindRenderbuffer(GL_RENDERBUFFER, mColor);
    mGl->glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    mGl->glBindRenderbuffer(GL_RENDERBUFFER, mDepth);
    mGl->glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    mGl->glBindFramebuffer(GL_FRAMEBUFFER, mFbo);
    mGl->glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, mColor);
    mGl->glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, mDepth);
    const bool ok = mGl->glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    mGl->glBindRenderbuffer(GL_RENDERBUFFER, 0);
    mWidth = width;
    mHeight = height;
    if (!ok)
        release();
    return ok;
}

void MsaaTarget::bind()
{
    mGl->glBindFramebuffer(GL_FRAMEBUFFER, mFbo);
}

void MsaaTarget::resolveInto(GLuint framebuffer)
{
    mGl->glBindFramebuffer(GL_READ_FRAMEBUFFER, mFbo);
    mGl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    mGl->glBlitFramebuffer(0, 0, mWidth, mHeight, 0, 0, mWidth, mHeight, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    mGl->glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

bool FxaaPass::initialize(QOpenGLExtraFunctions *gl)
{
    mGl = gl;
    mProgram = buildProgram(shaders::kFxaaVertex, shaders::kFxaaFragment);
    mGl->glGenVertexArrays(1, &mVao);
    mGl->glGenTextures(1, &mTexture);
    mGl->glBindTexture(GL_TEXTURE_2D, mTexture);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    return mProgram != nullptr;
}

void FxaaPass::release()
{
    if (mVao) {
        mGl->glDeleteVertexArrays(1, &mVao);
        mGl->glDeleteTextures(1, &mTexture);
    }
    mVao = mTexture = 0;
    mTexWidth = mTexHeight = 0;
    mProgram.reset();
}

void FxaaPass::apply(std::span<const QRect> regions, int fbWidth, int fbHeight)
{
    // One copy of the regions' bounding box, then the filter over each region only.
    QRect copy;
    for (const QRect &r : regions)
        copy |= r;
    copy = copy.intersected(QRect(0, 0, fbWidth, fbHeight));
    if (!mProgram || copy.width() < 4 || copy.height() < 4)
        return;
    mGl->glBindTexture(GL_TEXTURE_2D, mTexture);
    if (mTexWidth < copy.width() || mTexHeight < copy.height()) {
        mTexWidth = fbWidth;
        mTexHeight = fbHeight;
        allocateLikeWindow(*mGl, mTexWidth, mTexHeight);
    }
    mGl->glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, copy.x(), copy.y(), copy.width(), copy.height());
    // The copy's outer ring would sample texels outside it: filter one pixel inside.
    const QRect inner = copy.adjusted(1, 1, -1, -1);
    mGl->glDisable(GL_DEPTH_TEST);
    mGl->glDisable(GL_BLEND);
    mProgram->bind();
    mProgram->setUniformValue("uFramebuffer", float(fbWidth), float(fbHeight));
    mProgram->setUniformValue("uOrigin", float(copy.x()), float(copy.y()));
    mProgram->setUniformValue("uTexel", 1.0f / mTexWidth, 1.0f / mTexHeight);
    mProgram->setUniformValue("uScene", 0);
    mGl->glActiveTexture(GL_TEXTURE0);
    mGl->glBindVertexArray(mVao);
    for (const QRect &region : regions) {
        const QRect r = region.intersected(inner);
        if (r.isEmpty())
            continue;
        mProgram->setUniformValue("uRect", float(r.x()), float(r.y()), float(r.width()), float(r.height()));
        mGl->glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    mGl->glBindVertexArray(0);
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    mProgram->release();
}

} // namespace linea
