#include "gl/groundrenderer.h"

#include "gl/glprogram.h"
#include "gl/shaders.h"

#include <algorithm>

namespace linea {

bool GroundRenderer::initialize(QOpenGLExtraFunctions *gl)
{
    mGl = gl;
    mProgram = buildProgram(shaders::kGroundVertex, shaders::kGroundFragment);
    // A unit square scaled in draw() around the view target; two triangles.
    const float square[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    mGl->glGenVertexArrays(1, &mVao);
    mGl->glGenBuffers(1, &mBuffer);
    mGl->glBindVertexArray(mVao);
    mGl->glBindBuffer(GL_ARRAY_BUFFER, mBuffer);
    mGl->glBufferData(GL_ARRAY_BUFFER, sizeof(square), square, GL_STATIC_DRAW);
    mGl->glEnableVertexAttribArray(0);
    mGl->glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    mGl->glBindVertexArray(0);
    mGl->glGenTextures(1, &mShadowTexture);
    mGl->glBindTexture(GL_TEXTURE_2D, mShadowTexture);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    mGl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    mShadowDirty = true;
    return mProgram != nullptr;
}

void GroundRenderer::release()
{
    if (mVao) {
        mGl->glDeleteVertexArrays(1, &mVao);
        mGl->glDeleteBuffers(1, &mBuffer);
        mGl->glDeleteTextures(1, &mShadowTexture);
    }
    mVao = mBuffer = mShadowTexture = 0;
    mProgram.reset();
}

void GroundRenderer::setShadow(ShadowImage shadow)
{
    mShadow = std::move(shadow);
    mShadowDirty = true;
}

void GroundRenderer::uploadShadow()
{
    const bool empty = mShadow.size == 0;
    const unsigned char none = 0;
    mGl->glBindTexture(GL_TEXTURE_2D, mShadowTexture);
    mGl->glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    mGl->glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, empty ? 1 : mShadow.size, empty ? 1 : mShadow.size, 0, GL_RED,
                      GL_UNSIGNED_BYTE, empty ? &none : mShadow.darkness.data());
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    mShadowDirty = false;
}

void GroundRenderer::draw(const RenderFrame &frame)
{
    if (!mProgram)
        return;
    mGl->glEnable(GL_DEPTH_TEST);
    mGl->glDepthMask(GL_FALSE);
    mGl->glEnable(GL_BLEND);
    mGl->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    mProgram->bind();
    mGl->glUniformMatrix4fv(mProgram->uniformLocation("uViewProjection"), 1, GL_FALSE,
                            frame.viewProjection.data());
    // The floor is a square around the target, big enough for the grid's fade-out radius.
    mProgram->setUniformValue("uCenter", frame.target.x(), frame.target.z());
    mProgram->setUniformValue("uExtent", 8.0f * frame.unit);
    mProgram->setUniformValue("uFadeCenter", frame.target.x(), 0.0f, frame.target.z());
    mProgram->setUniformValue("uUnit", frame.unit);
    mProgram->setUniformValue("uLineColor", 0.30f, 0.31f, 0.34f);
    const Vec4 &area = mShadow.area;
    mProgram->setUniformValue("uShadowArea", float(area.x()), float(area.y()), float(area.z()),
                              float(area.w()));
    mProgram->setUniformValue("uShadow", 0);
    if (mShadowDirty)
        uploadShadow();
    mGl->glActiveTexture(GL_TEXTURE0);
    mGl->glBindTexture(GL_TEXTURE_2D, mShadowTexture);
    mGl->glBindVertexArray(mVao);
    mGl->glDrawArrays(GL_TRIANGLES, 0, 6);
    mGl->glBindVertexArray(0);
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    mProgram->release();
    mGl->glDisable(GL_BLEND);
    mGl->glDepthMask(GL_TRUE);
}

} // namespace linea
