#include "gl/strokerenderer.h"

#include "gl/glprogram.h"
#include "gl/shaders.h"

namespace linea {

bool StrokeRenderer::initialize(QOpenGLExtraFunctions *gl)
{
    mGl = gl;
    mProgram = buildProgram(shaders::kStrokeVertex, shaders::kStrokeFragment);
    mGl->glGenVertexArrays(1, &mVao);
    mGl->glGenBuffers(1, &mBuffer);
    mGl->glBindVertexArray(mVao);
    mGl->glBindBuffer(GL_ARRAY_BUFFER, mBuffer);
    mGl->glEnableVertexAttribArray(0);
    mGl->glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    mGl->glBindVertexArray(0);
    return mProgram != nullptr;
}

void StrokeRenderer::release()
{
    if (mVao) {
        mGl->glDeleteVertexArrays(1, &mVao);
        mGl->glDeleteBuffers(1, &mBuffer);
    }
    mVao = mBuffer = 0;
    mProgram.reset();
}

void StrokeRenderer::setTriangles(const std::vector<float> &xy)
{
    mVertexCount = static_cast<GLsizei>(xy.size() / 2);
    mGl->glBindBuffer(GL_ARRAY_BUFFER, mBuffer);
    mGl->glBufferData(GL_ARRAY_BUFFER, xy.size() * sizeof(float), xy.data(), GL_DYNAMIC_DRAW);
    mGl->glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void StrokeRenderer::draw(const RenderFrame &frame)
{
    if (!mProgram || mVertexCount == 0)
        return;
    mGl->glDisable(GL_DEPTH_TEST);
    mGl->glEnable(GL_BLEND);
    mGl->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    mProgram->bind();
    mProgram->setUniformValue("uViewport", frame.width, frame.height);
    mProgram->setUniformValue("uColor", 0.13f, 0.17f, 0.32f, 1.0f);
    mGl->glBindVertexArray(mVao);
    mGl->glDrawArrays(GL_TRIANGLES, 0, mVertexCount);
    mGl->glBindVertexArray(0);
    mProgram->release();
    mGl->glDisable(GL_BLEND);
}

} // namespace linea
