#include "gl/backgroundrenderer.h"

#include "gl/glprogram.h"
#include "gl/shaders.h"

namespace linea {

bool BackgroundRenderer::initialize(QOpenGLExtraFunctions *gl)
{
    mGl = gl;
    mProgram = buildProgram(shaders::kBackgroundVertex, shaders::kBackgroundFragment);
    mGl->glGenVertexArrays(1, &mVao); // core profile draws need a bound VAO, even an empty one
    return mProgram != nullptr;
}

void BackgroundRenderer::release()
{
    if (mVao)
        mGl->glDeleteVertexArrays(1, &mVao);
    mVao = 0;
    mProgram.reset();
}

void BackgroundRenderer::draw()
{
    if (!mProgram)
        return;
    mGl->glDisable(GL_DEPTH_TEST);
    mGl->glDepthMask(GL_FALSE);
    mProgram->bind();
    mProgram->setUniformValue("uTop", 0.50f, 0.53f, 0.58f);
    mProgram->setUniformValue("uBottom", 0.78f, 0.77f, 0.75f);
    mGl->glBindVertexArray(mVao);
    mGl->glDrawArrays(GL_TRIANGLES, 0, 3);
    mGl->glBindVertexArray(0);
    mProgram->release();
    mGl->glDepthMask(GL_TRUE);
}

} // namespace linea
