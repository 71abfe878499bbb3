#pragma once

#include "gl/renderframe.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include <memory>
#include <vector>

namespace linea {

/** The stroke being drawn, as a thick polyline in widget pixels over the scene. */
class StrokeRenderer
{
public:
    bool initialize(QOpenGLExtraFunctions *gl);
    void release();
    /** Triangles from polylineTriangles(), x, y pairs in widget pixels. */
    void setTriangles(const std::vector<float> &xy);
    void draw(const RenderFrame &frame);

private:
    QOpenGLExtraFunctions *mGl = nullptr;
    std::unique_ptr<QOpenGLShaderProgram> mProgram;
    GLuint mVao = 0, mBuffer = 0;
    GLsizei mVertexCount = 0;
};

} // namespace linea
