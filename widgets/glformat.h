#pragma once

namespace linea {

/**
 * Sets the default surface format (OpenGL 3.3 core, depth 24, 4x MSAA; the environment variable
 * LINEA_GL_SAMPLES overrides the sample count); call before QApplication.
 */
void setDefaultSurfaceFormat();

} // namespace linea
