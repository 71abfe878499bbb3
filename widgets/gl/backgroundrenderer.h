#pragma once

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include <memory>

namespace linea {

/** The canvas's gradient backdrop, a full-screen triangle. */
class BackgroundRenderer
{
public:
    bool initialize(QOpenGLExtraFunctions *gl);
    void release();
    void draw();

private:
    QOpenGLExtraFunctions *mGl = nullptr;
    std::unique_ptr<QOpenGLShaderProgram> mProgram;
    GLuint mVao = 0;
};

} // namespace linea
