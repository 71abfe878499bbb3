#include "gl/shaders.h"

namespace linea::shaders {

// Written for Mesa's llvmpipe as much as for GPUs: on a CPU rasteriser every fragment-shader
// instruction is paid 1.6 million times a frame, so per-pixel work is kept to what cannot be
// interpolated (pow by multiplications, gamma by sqrt, the wood grain baked into vertex colours).

// Linear blend skinning: four joints a vertex, joint matrices world_pose * world_rest^-1.
const char *const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
layout(location = 3) in vec4 aWeights;
layout(location = 4) in ivec4 aJoints;
layout(std140) uniform JointBlock { mat4 uJoints[256]; };
uniform mat4 uViewProjection;
uniform float uUnit;
out vec3 vWorld;
out vec3 vNormal;
out vec3 vColor;
out float vContact;
void main() {
    mat4 skin = aWeights.x * uJoints[aJoints.x] + aWeights.y * uJoints[aJoints.y]
              + aWeights.z * uJoints[aJoints.z] + aWeights.w * uJoints[aJoints.w];
    vec4 world = skin * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vNormal = mat3(skin) * aNormal;
    vColor = aColor;
    vContact = mix(0.55, 1.0, smoothstep(0.0, 0.18 * uUnit, world.y)); // darker near the floor
    gl_Position = uViewProjection * world;
})";

// Warm wood: wrapped diffuse key + fill, hemisphere ambient, soft Blinn specular, a faint rim.
// uTint mixes towards a colour and sets the opacity (onion-skin ghosts); (0, 0, 0, 1) for the
// character itself.
const char *const kMeshFragment = R"(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
in vec3 vColor;
in float vContact;
uniform vec3 uEye;
uniform vec3 uKeyDir;
uniform vec3 uFillDir;
uniform vec4 uTint;
uniform float uTintAmount;
out vec4 fragColor;
void main() {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(uEye - vWorld);
    vec3 base = mix(vColor, uTint.rgb, uTintAmount);

    float key = max((dot(n, uKeyDir) + 0.25) * 0.8, 0.0);
    float fill = max((dot(n, uFillDir) + 0.4) * 0.714, 0.0);
    vec3 ambient = mix(vec3(0.34, 0.27, 0.21), vec3(0.62, 0.66, 0.75), n.y * 0.5 + 0.5);

    vec3 h = normalize(uKeyDir + v);
    float f = 1.0 - max(dot(h, v), 0.0);
    float f2 = f * f;
    float fresnel = 0.04 + 0.96 * f2 * f2 * f;
    float s = max(dot(n, h), 0.0);
    float s4 = s * s; s4 *= s4;
    float s8 = s4 * s4;
    float spec = s8 * s8 * s8 * s4 * fresnel * 1.6; // s^28
    float r = 1.0 - max(dot(n, v), 0.0);
    float rim = r * r * r * 0.12;

    vec3 c = base * (ambient * 0.42 * vContact + vec3(1.0, 0.95, 0.86) * key * 0.95
                     + vec3(0.55, 0.62, 0.75) * fill * 0.22)
           + (vec3(1.0, 0.96, 0.9) * spec + vec3(0.85, 0.9, 1.0) * rim) * vContact;
    c = c / (1.0 + 0.25 * c);
    fragColor = vec4(sqrt(c), uTint.a);
})";

// One full-screen triangle at the far plane for the backdrop and the floor together: drawn after
// the character with GL_LEQUAL, so llvmpipe's early depth test skips the pixels the body covers
// and every other pixel is shaded once. The view ray is linear in NDC, so it is interpolated.
const char *const kBackdropVertex = R"(#version 330 core
uniform vec3 uRayBase;
uniform vec3 uRayX;
uniform vec3 uRayY;
out vec2 vUv;
out vec3 vRay;
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vec2 ndc = p * 2.0 - 1.0;
    vUv = p;
    vRay = uRayBase + ndc.x * uRayX + ndc.y * uRayY;
    gl_Position = vec4(ndc, 1.0, 1.0);
})";

// The gradient with a faint vignette, then the floor y = 0 where the view ray meets it: an
// antialiased grid fading with distance and the contact shadow (a texture of soft capsules).
const char *const kBackdropFragment = R"(#version 330 core
in vec2 vUv;
in vec3 vRay;
uniform vec3 uTop;
uniform vec3 uBottom;
uniform vec3 uEye;
uniform float uFloorVisible;
uniform vec2 uFadeCenter;
uniform float uUnit;
uniform vec3 uLineColor;
uniform vec4 uShadowArea;
uniform sampler2D uShadow;
out vec4 fragColor;

float gridLine(vec2 coord) {
    vec2 w = fwidth(coord);
    vec2 g = abs(fract(coord - 0.5) - 0.5) / max(w, 1e-6);
    float line = 1.0 - min(min(g.x, g.y), 1.0);
    return line * (1.0 - smoothstep(0.2, 0.5, max(w.x, w.y)));
}

void main() {
    vec3 c = mix(uBottom, uTop, vUv.y);
    vec2 d = vUv - 0.5;
    c *= 1.0 - 0.18 * dot(d, d);
    float t = -uEye.y / min(vRay.y, -1e-6);
    vec2 q = uEye.xz + t * vRay.xz;
    float r = length(q - uFadeCenter);
    // Most of the screen is sky or floor beyond the fade: skip the grid there (llvmpipe skips a
    // branch for a whole block of pixels; fwidth still sees the block's neighbours).
    if (vRay.y < 0.0 && uFloorVisible > 0.0 && r < 6.5 * uUnit) {
        float fade = 1.0 - smoothstep(1.2 * uUnit, 6.5 * uUnit, r);
        float minor = gridLine(q * (4.0 / uUnit));
        float major = gridLine(q / uUnit);
        c = mix(c, vec3(0.40, 0.40, 0.43), 0.10 * fade);
        c = mix(c, uLineColor, max(minor * 0.2, major * 0.5) * fade);
        vec2 uv = (q - uShadowArea.xy) / max(uShadowArea.zw, vec2(1e-6)) * 0.5 + 0.5;
        if (all(greaterThan(uv, vec2(0.0))) && all(lessThan(uv, vec2(1.0))))
            c = mix(c, vec3(0.07, 0.06, 0.06), textureLod(uShadow, uv, 0.0).r * 0.72);
    }
    fragColor = vec4(c, 1.0);
})";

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
void main() {
    vec2 uv = (gl_FragCoord.xy - uOrigin) * uTexel;
    vec3 m = textureLod(uScene, uv, 0.0).rgb;
    float lNW = luma(textureLod(uScene, uv + vec2(-0.5, -0.5) * uTexel, 0.0).rgb);
    float lNE = luma(textureLod(uScene, uv + vec2(0.5, -0.5) * uTexel, 0.0).rgb);
    float lSW = luma(textureLod(uScene, uv + vec2(-0.5, 0.5) * uTexel, 0.0).rgb);
    float lSE = luma(textureLod(uScene, uv + vec2(0.5, 0.5) * uTexel, 0.0).rgb);
    float lM = luma(m);
    float lMin = min(lM, min(min(lNW, lNE), min(lSW, lSE)));
    float lMax = max(lM, max(max(lNW, lNE), max(lSW, lSE)));
    if (lMax - lMin < max(0.04, lMax * 0.125)) {
        fragColor = vec4(m, 1.0);
        return;
    }
    vec2 dir = vec2(-((lNW + lNE) - (lSW + lSE)), (lNW + lSW) - (lNE + lSE));
    float reduce = max((lNW + lNE + lSW + lSE) * 0.03125, 1.0 / 128.0);
    dir = clamp(dir / (min(abs(dir.x), abs(dir.y)) + reduce), -4.0, 4.0) * uTexel;
    vec3 a = 0.5 * (textureLod(uScene, uv - dir * 0.1667, 0.0).rgb + textureLod(uScene, uv + dir * 0.1667, 0.0).rgb);
    vec3 b = 0.5 * a + 0.25 * (textureLod(uScene, uv - dir * 0.5, 0.0).rgb + textureLod(uScene, uv + dir * 0.5, 0.0).rgb);
    float lB = luma(b);
    fragColor = vec4((lB < lMin || lB > lMax) ? a : b, 1.0);
})";

} // namespace linea::shaders
