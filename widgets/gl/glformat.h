#pragma once

namespace linea {

/**
 * Sets the default surface format (OpenGL 3.3 core, depth 24, no multisampling: the canvas
 * antialiases itself; the environment variable LINEA_GL_SAMPLES sets a sample count); call
 * before QApplication.
 */
void setDefaultSurfaceFormat();

} // namespace linea
