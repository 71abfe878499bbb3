#include "glformat.h"

#include <QSurfaceFormat>

namespace linea {

void setDefaultSurfaceFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    // LINEA_GL_SAMPLES overrides the 4x MSAA, for measuring its cost on software GL.
    const bool override = qEnvironmentVariableIsSet("LINEA_GL_SAMPLES");
    format.setSamples(override ? qEnvironmentVariableIntValue("LINEA_GL_SAMPLES") : 4);
    QSurfaceFormat::setDefaultFormat(format);
}

} // namespace linea
