#include "gl/glprogram.h"

#include <QDebug>

namespace linea {

std::unique_ptr<QOpenGLShaderProgram> buildProgram(const char *vertex, const char *fragment)
{
    auto program = std::make_unique<QOpenGLShaderProgram>();
    if (!program->addShaderFromSourceCode(QOpenGLShader::Vertex, vertex) ||
        !program->addShaderFromSourceCode(QOpenGLShader::Fragment, fragment) || !program->link()) {
        qWarning().noquote() << "linea: shader program failed:" << program->log();
        return nullptr;
    }
    return program;
}

} // namespace linea
