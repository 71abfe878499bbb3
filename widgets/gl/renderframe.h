#pragma once

#include "math/types.h"

namespace linea {

/** What every pass of one canvas frame needs: the camera's matrices and the scene's scale. */
struct RenderFrame {
    Eigen::Matrix4f viewProjection = Eigen::Matrix4f::Identity();
    Vec3f eye = Vec3f::Zero();
    Vec3f target = Vec3f::Zero();
    Vec3f keyDir = Vec3f::UnitY();  ///< towards the key light (follows the camera)
    Vec3f fillDir = Vec3f::UnitX(); ///< towards the fill light
    float unit = 1.0f;              ///< sceneUnit(): 1 for a character in metres
    float width = 1, height = 1;    ///< viewport in widget pixels
    int fbWidth = 1, fbHeight = 1;  ///< framebuffer in device pixels
};

} // namespace linea
