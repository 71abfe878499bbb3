#include "gl/backdroprenderer.h"

#include "gl/glprogram.h"
#include "gl/shaders.h"

namespace linea {

bool BackdropRenderer::initialize(QOpenGLExtraFunctions *gl)
{
    mGl = gl;
    mProgram = buildProgram(shaders::kBackdropVertex, shaders::kBackdropFragment);
    mGl->glGenVertexArrays(1, &mVao); // core profile draws need a bound VAO, even an empty one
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

void BackdropRenderer::release()
{
    if (mVao) {
        mGl->glDeleteVertexArrays(1, &mVao);
        mGl->glDeleteTextures(1, &mShadowTexture);
    }
    mVao = mShadowTexture = 0;
    mProgram.reset();
}

void BackdropRenderer::setShadow(ShadowImage shadow)
{
    mShadow = std::move(shadow);
    mShadowDirty = true;
}

void BackdropRenderer::uploadShadow()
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

void BackdropRenderer::draw(const RenderFrame &frame)
{
    if (!mProgram)
        return;
    mGl->glEnable(GL_DEPTH_TEST);
    mGl->glDepthFunc(GL_LEQUAL);
    mGl->glDepthMask(GL_FALSE);
    mProgram->bind();
    mProgram->setUniformValue("uRayBase", frame.rayBase.x(), frame.rayBase.y(), frame.rayBase.z());
    mProgram->setUniformValue("uRayX", frame.rayX.x(), frame.rayX.y(), frame.rayX.z());
    mProgram->setUniformValue("uRayY", frame.rayY.x(), frame.rayY.y(), frame.rayY.z());
    mProgram->setUniformValue("uTop", 0.50f, 0.53f, 0.58f);
    mProgram->setUniformValue("uBottom", 0.78f, 0.77f, 0.75f);
    mProgram->setUniformValue("uEye", frame.eye.x(), frame.eye.y(), frame.eye.z());
    // Seen from below, the floor would hide the character (it is not depth tested): leave it out.
    mProgram->setUniformValue("uFloorVisible", frame.eye.y() > 0 ? 1.0f : 0.0f);
    mProgram->setUniformValue("uFadeCenter", frame.target.x(), frame.target.z());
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
    mGl->glDrawArrays(GL_TRIANGLES, 0, 3);
    mGl->glBindVertexArray(0);
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    mProgram->release();
    mGl->glDepthMask(GL_TRUE);
    mGl->glDepthFunc(GL_LESS);
}

} // namespace linea
