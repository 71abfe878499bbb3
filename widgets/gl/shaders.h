#pragma once
// GLSL 3.30 core sources of the canvas's passes.

namespace linea::shaders {

constexpr int kMaxJoints = 256;       ///< 256 mat4 = 16 KiB, GL 3.3's minimum uniform block size
constexpr int kMaxShadowBones = 32;   ///< bones that cast the contact shadow
constexpr int kShadowImageSize = 128; ///< texels a side of the contact shadow

extern const char *const kBackgroundVertex;
extern const char *const kBackgroundFragment;
extern const char *const kMeshVertex;
extern const char *const kMeshFragment;
extern const char *const kGroundVertex;
extern const char *const kGroundFragment;
extern const char *const kStrokeVertex;
extern const char *const kStrokeFragment;

} // namespace linea::shaders
