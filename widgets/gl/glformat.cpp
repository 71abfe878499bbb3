#include "gl/glformat.h"

#include <QSurfaceFormat>

namespace linea {

void setDefaultSurfaceFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    // No multisampled default framebuffer: QOpenGLWidget would resolve it every frame. The canvas
    // picks its own antialiasing once it knows the GL (gl/antialiasing.h). LINEA_GL_SAMPLES still
    // forces samples on the widget's framebuffer, for comparisons.
    const bool override = qEnvironmentVariableIsSet("LINEA_GL_SAMPLES");
    format.setSamples(override ? qEnvironmentVariableIntValue("LINEA_GL_SAMPLES") : 0);
    QSurfaceFormat::setDefaultFormat(format);
}

} // namespace linea
