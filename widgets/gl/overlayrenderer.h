#pragma once

#include "view/overlaygeometry.h"
#include "gl/renderframe.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include <memory>
#include <vector>

namespace linea {

/** The 2-D overlay over the scene: antialiased strips in widget pixels (overlaygeometry.h). */
class OverlayRenderer
{
public:
    bool initialize(QOpenGLExtraFunctions *gl);
    void release();
    void setVertices(const std::vector<OverlayVertex> &vertices);
    void draw(const RenderFrame &frame);

private:
    QOpenGLExtraFunctions *mGl = nullptr;
    std::unique_ptr<QOpenGLShaderProgram> mProgram;
    GLuint mVao = 0, mBuffer = 0;
    GLsizei mVertexCount = 0;
};

} // namespace linea
