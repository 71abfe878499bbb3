#include "gl/overlayrenderer.h"

#include "gl/glprogram.h"
#include "gl/shaders.h"

#include <cstddef>

namespace linea {

bool OverlayRenderer::initialize(QOpenGLExtraFunctions *gl)
{
    mGl = gl;
    mProgram = buildProgram(shaders::kOverlayVertex, shaders::kOverlayFragment);
    mGl->glGenVertexArrays(1, &mVao);
    mGl->glGenBuffers(1, &mBuffer);
    mGl->glBindVertexArray(mVao);
    mGl->glBindBuffer(GL_ARRAY_BUFFER, mBuffer);
    const auto offset = [](size_t o) { return reinterpret_cast<const void *>(o); };
    const GLsizei stride = sizeof(OverlayVertex);
    for (GLuint a = 0; a < 3; ++a)
        mGl->glEnableVertexAttribArray(a);
    mGl->glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, offset(offsetof(OverlayVertex, x)));
    mGl->glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, offset(offsetof(OverlayVertex, r)));
    mGl->glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, offset(offsetof(OverlayVertex, edge)));
    mGl->glBindVertexArray(0);
    return mProgram != nullptr;
}

void OverlayRenderer::release()
{
    if (mVao) {
        mGl->glDeleteVertexArrays(1, &mVao);
        mGl->glDeleteBuffers(1, &mBuffer);
    }
    mVao = mBuffer = 0;
    mProgram.reset();
}

void OverlayRenderer::setVertices(const std::vector<OverlayVertex> &vertices)
{
    mVertexCount = static_cast<GLsizei>(vertices.size());
    mGl->glBindBuffer(GL_ARRAY_BUFFER, mBuffer);
    mGl->glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(OverlayVertex), vertices.data(), GL_DYNAMIC_DRAW);
    mGl->glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void OverlayRenderer::draw(const RenderFrame &frame)
{
    if (!mProgram || mVertexCount == 0)
        return;
    mGl->glDisable(GL_DEPTH_TEST);
    mGl->glEnable(GL_BLEND);
    mGl->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    mProgram->bind();
    mProgram->setUniformValue("uViewport", frame.width, frame.height);
    mGl->glBindVertexArray(mVao);
    mGl->glDrawArrays(GL_TRIANGLES, 0, mVertexCount);
    mGl->glBindVertexArray(0);
    mProgram->release();
    mGl->glDisable(GL_BLEND);
}

} // namespace linea
