#include "gl/imagerenderer.h"

#include "gl/glprogram.h"
#include "gl/shaders.h"

namespace linea {

bool ImageRenderer::initialize(QOpenGLExtraFunctions *gl)
{
    mGl = gl;
    mProgram = buildProgram(shaders::kImageVertex, shaders::kImageFragment);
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

void ImageRenderer::release()
{
    if (mVao) {
        mGl->glDeleteVertexArrays(1, &mVao);
        mGl->glDeleteTextures(1, &mTexture);
    }
    mVao = mTexture = 0;
    mHasImage = false;
    mProgram.reset();
}

void ImageRenderer::setImage(const QImage &image)
{
    mHasImage = !image.isNull();
    if (!mHasImage)
        return;
    // Row 0 of the texture is the image's top row: vUv.y = 0 at the rectangle's top edge.
    const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888);
    mGl->glBindTexture(GL_TEXTURE_2D, mTexture);
    mGl->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    mGl->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, rgba.width(), rgba.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      rgba.constBits());
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
}

void ImageRenderer::draw(const RenderFrame &frame, const QRectF &rect, float opacity)
{
    if (!mProgram || !mHasImage || rect.isEmpty())
        return;
    mGl->glEnable(GL_DEPTH_TEST);
    mGl->glDepthFunc(GL_LEQUAL); // at the far plane: the character stays in front
    mGl->glDepthMask(GL_FALSE);
    mGl->glEnable(GL_BLEND);
    mGl->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    mProgram->bind();
    mProgram->setUniformValue("uRect", float(rect.x()), float(rect.y()), float(rect.width()), float(rect.height()));
    mProgram->setUniformValue("uViewport", frame.width, frame.height);
    mProgram->setUniformValue("uOpacity", opacity);
    mProgram->setUniformValue("uImage", 0);
    mGl->glActiveTexture(GL_TEXTURE0);
    mGl->glBindTexture(GL_TEXTURE_2D, mTexture);
    mGl->glBindVertexArray(mVao);
    mGl->glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    mGl->glBindVertexArray(0);
    mGl->glBindTexture(GL_TEXTURE_2D, 0);
    mProgram->release();
    mGl->glDisable(GL_BLEND);
    mGl->glDepthMask(GL_TRUE);
    mGl->glDepthFunc(GL_LESS);
}

} // namespace linea
