#include "gl/shaders.h"

namespace linea::shaders {

// Written for Mesa's llvmpipe as much as for GPUs: on a CPU rasteriser every fragment-shader
// instruction is paid 1.6 million times a frame, so per-pixel work is kept to what cannot be
// interpolated (pow by multiplications, gamma by sqrt, the wood grain baked into vertex colours).

// Linear blend skinning: four joints a vertex, joint matrices world_pose * world_rest^-1.
// The lighting is computed per vertex too (warm wood: wrapped diffuse key + fill, hemisphere
// ambient, soft Blinn specular, a faint rim) and interpolated: on llvmpipe the per-pixel version
// cost ~2 ms more a frame, and the mannequin's smooth, finely tessellated surfaces look the same.
// uTint mixes towards a colour and sets the opacity (onion-skin ghosts); (0, 0, 0, 1) for the
// character itself.
const char *const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
layout(location = 3) in vec4 aWeights;
layout(location = 4) in ivec4 aJoints;
layout(std140) uniform JointBlock { mat4 uJoints[256]; };
uniform mat4 uViewProjection;
uniform float uUnit;
uniform vec3 uEye;
uniform vec3 uKeyDir;
uniform vec3 uFillDir;
uniform vec4 uTint;
uniform float uTintAmount;
out vec4 vColor;
void main() {
    mat4 skin = aWeights.x * uJoints[aJoints.x] + aWeights.y * uJoints[aJoints.y]
              + aWeights.z * uJoints[aJoints.z] + aWeights.w * uJoints[aJoints.w];
    vec4 world = skin * vec4(aPosition, 1.0);
    vec3 n = normalize(mat3(skin) * aNormal);
    float contact = mix(0.55, 1.0, smoothstep(0.0, 0.18 * uUnit, world.y)); // darker near the floor
    vec3 v = normalize(uEye - world.xyz);
    vec3 base = mix(aColor, uTint.rgb, uTintAmount);

    float key = max((dot(n, uKeyDir) + 0.25) * 0.8, 0.0);
    float fill = max((dot(n, uFillDir) + 0.4) * 0.714, 0.0);
    vec3 ambient = mix(vec3(0.34, 0.27, 0.21), vec3(0.62, 0.66, 0.75), n.y * 0.5 + 0.5);

    vec3 h = normalize(uKeyDir + v);
    float f = 1.0 - max(dot(h, v), 0.0);
    float fresnel = 0.04 + 0.96 * pow(f, 5.0);
    float spec = pow(max(dot(n, h), 0.0), 28.0) * fresnel * 1.6;
    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.12;

    vec3 c = base * (ambient * 0.42 * contact + vec3(1.0, 0.95, 0.86) * key * 0.95
                     + vec3(0.55, 0.62, 0.75) * fill * 0.22)
           + (vec3(1.0, 0.96, 0.9) * spec + vec3(0.85, 0.9, 1.0) * rim) * contact;
    c = c / (1.0 + 0.25 * c);
    vColor = vec4(sqrt(c), uTint.a);
    gl_Position = uViewProjection * world;
})";

const char *const kMeshFragment = R"(#version 330 core
in vec4 vColor;
out vec4 fragColor;
void main() { fragColor = vColor; })";

// The backdrop is drawn first, in layers: on llvmpipe a single full-screen shader with the grid
// and the shadow cost ~18 ms a frame at 1600x1000; now the grid is geometry (floorgrid.h) and
// the camera-only part is cached.

// The sky: a vertical gradient with a faint vignette, the same for every camera, so it is drawn
// once for a size and copied (a copy is llvmpipe's cheapest way to fill a screen: ~0.5 ms at
// 1600x1000, against ~2.5 ms for even a colour-only shader). Computed per vertex of a screen
// mesh and interpolated: the vignette is the only curve in it.
const char *const kSkyVertex = R"(#version 330 core
layout(location = 0) in vec2 aNdc;
uniform vec3 uTop;
uniform vec3 uBottom;
out vec4 vColor;
void main() {
    vec2 uv = aNdc * 0.5 + 0.5;
    vec2 d = uv - 0.5;
    vColor = vec4(mix(uBottom, uTop, uv.y) * (1.0 - 0.18 * dot(d, d)), 1.0);
    gl_Position = vec4(aNdc, 1.0, 1.0);
})";

const char *const kSkyFragment = R"(#version 330 core
in vec4 vColor;
out vec4 fragColor;
void main() { fragColor = vColor; })";

// The contact shadow on the floor y = 0: the image is dark only inside the ellipse inscribed in
// uShadowArea (centre x, z, half extents), so it is drawn as a fan of 32 sides around that
// ellipse (no vertex buffer: vertex 0 is the centre, the others the rim, from gl_VertexID) and
// not as the whole rectangle. The texture holds the shadow's colour and opacity.
const char *const kShadowVertex = R"(#version 330 core
uniform mat4 uViewProjection;
uniform vec4 uShadowArea;
out vec2 vUv;
void main() {
    vec2 s = vec2(0.0);
    if (gl_VertexID > 0) {
        float a = float(gl_VertexID - 1) * (6.2831853 / 32.0);
        s = vec2(cos(a), sin(a)) * 1.0049; // the polygon's edges just outside the ellipse
    }
    vUv = s * 0.5 + 0.5;
    vec2 q = uShadowArea.xy + s * uShadowArea.zw;
    gl_Position = uViewProjection * vec4(q.x, 0.0, q.y, 1.0);
})";

const char *const kShadowFragment = R"(#version 330 core
in vec2 vUv;
uniform sampler2D uShadow;
out vec4 fragColor;
void main() { fragColor = texture(uShadow, vUv); })";

// A 2-D overlay in widget pixels (origin top-left, y down): strokes, curves, bones. aEdge is
// (signed distance from the centre line, half width) in pixels: coverage is computed from it,
// so lines are antialiased without multisampling.
const char *const kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec2 aPixel;
layout(location = 1) in vec4 aColor;
layout(location = 2) in vec2 aEdge;
uniform vec2 uViewport;
out vec4 vColor;
out vec2 vEdge;
void main() {
    vColor = aColor;
    vEdge = aEdge;
    gl_Position = vec4(aPixel.x / uViewport.x * 2.0 - 1.0, 1.0 - aPixel.y / uViewport.y * 2.0, 0.0, 1.0);
})";

const char *const kOverlayFragment = R"(#version 330 core
in vec4 vColor;
in vec2 vEdge;
out vec4 fragColor;
void main() {
    float coverage = clamp(vEdge.y - abs(vEdge.x) + 0.5, 0.0, 1.0);
    fragColor = vec4(vColor.rgb, vColor.a * coverage);
})";

// A textured screen rectangle (the reference image), in widget pixels like the overlay.
const char *const kImageVertex = R"(#version 330 core
uniform vec4 uRect; // x, y, width, height in widget pixels
uniform vec2 uViewport;
out vec2 vUv;
void main() {
    vec2 p = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
    vUv = p;
    vec2 pixel = uRect.xy + p * uRect.zw;
    gl_Position = vec4(pixel.x / uViewport.x * 2.0 - 1.0, 1.0 - pixel.y / uViewport.y * 2.0, 1.0, 1.0);
})";

const char *const kImageFragment = R"(#version 330 core
in vec2 vUv;
uniform sampler2D uImage;
uniform float uOpacity;
out vec4 fragColor;
void main() {
    vec4 c = texture(uImage, vUv);
    fragColor = vec4(c.rgb, c.a * uOpacity);
})";

// FXAA (Lottes' console variant): on software GL, where 4x MSAA costs more than the whole frame,
// it smooths the character's edges inside its screen rectangle only. uScene holds a copy of that
// rectangle; uOrigin is its lower-left corner in framebuffer pixels.
const char *const kFxaaVertex = R"(#version 330 core
uniform vec4 uRect; // x, y, width, height in framebuffer pixels, GL origin
uniform vec2 uFramebuffer;
void main() {
    vec2 p = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
    vec2 pixel = uRect.xy + p * uRect.zw;
    gl_Position = vec4(pixel / uFramebuffer * 2.0 - 1.0, 0.0, 1.0);
})";

const char *const kFxaaFragment = R"(#version 330 core
uniform sampler2D uScene;
uniform vec2 uOrigin;
uniform vec2 uTexel;
out vec4 fragColor;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
float lumaAt(ivec2 p) { return luma(texelFetch(uScene, p, 0).rgb); }
void main() {
    // Texel fetches, not filtered samples, wherever the console variant's maths allows: on
    // llvmpipe a bilinear sample costs several fetches. Flat pixels stop after five.
    ivec2 p = ivec2(gl_FragCoord.xy - uOrigin);
    vec3 m = texelFetch(uScene, p, 0).rgb;
    float lM = luma(m);
    float lN = lumaAt(p + ivec2(0, 1)), lS = lumaAt(p + ivec2(0, -1));
    float lE = lumaAt(p + ivec2(1, 0)), lW = lumaAt(p + ivec2(-1, 0));
    float lMax = max(lM, max(max(lN, lS), max(lE, lW)));
    if (lMax - min(lM, min(min(lN, lS), min(lE, lW))) < max(0.04, lMax * 0.125)) {
        fragColor = vec4(m, 1.0);
        return;
    }
    // The console variant's samples half a texel off each corner are the means of 2x2 texels
    // (luma is linear), so the diagonal neighbours give them exactly.
    float cSW = 0.25 * (lM + lW + lS + lumaAt(p + ivec2(-1, -1)));
    float cSE = 0.25 * (lM + lE + lS + lumaAt(p + ivec2(1, -1)));
    float cNW = 0.25 * (lM + lW + lN + lumaAt(p + ivec2(-1, 1)));
    float cNE = 0.25 * (lM + lE + lN + lumaAt(p + ivec2(1, 1)));
    float lMin = min(lM, min(min(cSW, cSE), min(cNW, cNE)));
    lMax = max(lM, max(max(cSW, cSE), max(cNW, cNE)));
    vec2 dir = vec2(-((cSW + cSE) - (cNW + cNE)), (cSW + cNW) - (cSE + cNE));
    float reduce = max((cSW + cSE + cNW + cNE) * 0.03125, 1.0 / 128.0);
    dir = clamp(dir / (min(abs(dir.x), abs(dir.y)) + reduce), -4.0, 4.0) * uTexel;
    vec2 uv = (gl_FragCoord.xy - uOrigin) * uTexel;
    vec3 a = 0.5 * (textureLod(uScene, uv - dir * 0.1667, 0.0).rgb + textureLod(uScene, uv + dir * 0.1667, 0.0).rgb);
    vec3 b = 0.5 * a + 0.25 * (textureLod(uScene, uv - dir * 0.5, 0.0).rgb + textureLod(uScene, uv + dir * 0.5, 0.0).rgb);
    float lB = luma(b);
    fragColor = vec4((lB < lMin || lB > lMax) ? a : b, 1.0);
})";

} // namespace linea::shaders
