#pragma once
// GLSL 3.30 core sources of the canvas's passes.

namespace linea::shaders {

constexpr int kMaxJoints = 256;       ///< 256 mat4 = 16 KiB, GL 3.3's minimum uniform block size
constexpr int kMaxShadowBones = 32;   ///< bones that cast the contact shadow
constexpr int kShadowImageSize = 64; ///< texels a side of the contact shadow (soft: 2-3 cm a texel is plenty)
constexpr int kShadowSides = 32;      ///< the shadow is drawn as this polygon around its ellipse

extern const char *const kMeshVertex;
extern const char *const kMeshFragment;
extern const char *const kSkyVertex;
extern const char *const kSkyFragment;
extern const char *const kShadowVertex;
extern const char *const kShadowFragment;
extern const char *const kOverlayVertex;
extern const char *const kOverlayFragment;
extern const char *const kImageVertex;
extern const char *const kImageFragment;
extern const char *const kFxaaVertex;
extern const char *const kFxaaFragment;

} // namespace linea::shaders
