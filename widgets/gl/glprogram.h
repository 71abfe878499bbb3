#pragma once
// Compiling the canvas's shader programs.

#include <QOpenGLShaderProgram>

#include <memory>

namespace linea {

/** Compiles and links a program; on failure logs the GL log and returns nullptr. */
std::unique_ptr<QOpenGLShaderProgram> buildProgram(const char *vertex, const char *fragment);

} // namespace linea
