#include "gl/shaders.h"

namespace linea::shaders {

// A full-screen triangle with a soft vertical gradient and a faint vignette.
const char *const kBackgroundVertex = R"(#version 330 core
out vec2 vUv;
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vUv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
})";

const char *const kBackgroundFragment = R"(#version 330 core
in vec2 vUv;
uniform vec3 uTop;
uniform vec3 uBottom;
out vec4 fragColor;
void main() {
    vec3 c = mix(uBottom, uTop, smoothstep(0.0, 1.0, vUv.y));
    vec2 d = vUv - 0.5;
    c *= 1.0 - 0.18 * dot(d, d);
    fragColor = vec4(c, 1.0);
})";

// Linear blend skinning: four joints a vertex, joint matrices world_pose * world_rest^-1.
const char *const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
layout(location = 3) in vec4 aWeights;
layout(location = 4) in ivec4 aJoints;
layout(std140) uniform JointBlock { mat4 uJoints[256]; };
uniform mat4 uViewProjection;
out vec3 vWorld;
out vec3 vNormal;
out vec3 vColor;
out vec3 vRest;
void main() {
    mat4 skin = aWeights.x * uJoints[aJoints.x] + aWeights.y * uJoints[aJoints.y]
              + aWeights.z * uJoints[aJoints.z] + aWeights.w * uJoints[aJoints.w];
    vec4 world = skin * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vNormal = mat3(skin) * aNormal;
    vColor = aColor;
    vRest = aPosition;
    gl_Position = uViewProjection * world;
})";

// Warm wood: wrapped diffuse key + fill, hemisphere ambient, soft Blinn specular, a faint rim,
// procedural grain from the bind-space position so it sticks to the body as it moves.
const char *const kMeshFragment = R"(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
in vec3 vColor;
in vec3 vRest;
uniform vec3 uEye;
uniform vec3 uKeyDir;
uniform vec3 uFillDir;
uniform float uUnit;
out vec4 fragColor;

float hash(vec3 p) {
    p = fract(p * 0.3183099 + 0.1);
    p *= 17.0;
    return fract(p.x * p.y * p.z * (p.x + p.y + p.z));
}
float noise(vec3 x) {
    vec3 i = floor(x), f = fract(x);
    f = f * f * (3.0 - 2.0 * f);
    return mix(mix(mix(hash(i), hash(i + vec3(1, 0, 0)), f.x),
                   mix(hash(i + vec3(0, 1, 0)), hash(i + vec3(1, 1, 0)), f.x), f.y),
               mix(mix(hash(i + vec3(0, 0, 1)), hash(i + vec3(1, 0, 1)), f.x),
                   mix(hash(i + vec3(0, 1, 1)), hash(i + vec3(1, 1, 1)), f.x), f.y), f.z);
}
float grain(vec3 p) {
    vec3 q = p / uUnit * vec3(9.0, 1.6, 9.0);
    float rings = sin((noise(q) * 7.0 + q.x * 0.7) * 6.2831);
    return 0.93 + 0.07 * rings;
}
void main() {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(uEye - vWorld);
    vec3 base = vColor * grain(vRest);

    float key = max((dot(n, uKeyDir) + 0.25) / 1.25, 0.0);
    float fill = max((dot(n, uFillDir) + 0.4) / 1.4, 0.0);
    vec3 sky = vec3(0.62, 0.66, 0.75), bounce = vec3(0.34, 0.27, 0.21);
    vec3 ambient = mix(bounce, sky, n.y * 0.5 + 0.5);
    float contact = mix(0.55, 1.0, smoothstep(0.0, 0.18 * uUnit, vWorld.y));

    vec3 h = normalize(uKeyDir + v);
    float fresnel = 0.04 + 0.96 * pow(1.0 - max(dot(h, v), 0.0), 5.0);
    float spec = pow(max(dot(n, h), 0.0), 28.0) * fresnel * 1.6;
    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.12;

    vec3 c = base * (ambient * 0.42 * contact + vec3(1.0, 0.95, 0.86) * key * 0.95
                     + vec3(0.55, 0.62, 0.75) * fill * 0.22)
           + vec3(1.0, 0.96, 0.9) * spec * contact + vec3(0.85, 0.9, 1.0) * rim * contact;
    c = c / (1.0 + 0.25 * c);
    fragColor = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
})";

// The floor y = 0: an antialiased grid that fades with distance, and the contact shadow of the
// bones near the floor (soft capsules whose blur grows with height).
const char *const kGroundVertex = R"(#version 330 core
layout(location = 0) in vec2 aXz;
uniform mat4 uViewProjection;
uniform vec2 uCenter;
uniform float uExtent;
out vec3 vWorld;
void main() {
    vWorld = vec3(uCenter.x + aXz.x * uExtent, 0.0, uCenter.y + aXz.y * uExtent);
    gl_Position = uViewProjection * vec4(vWorld, 1.0);
})";

const char *const kGroundFragment = R"(#version 330 core
in vec3 vWorld;
uniform vec3 uFadeCenter;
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

vec4 over(vec4 src, vec4 dst) {
    float a = src.a + dst.a * (1.0 - src.a);
    vec3 c = (src.rgb * src.a + dst.rgb * dst.a * (1.0 - src.a)) / max(a, 1e-5);
    return vec4(c, a);
}

void main() {
    vec2 q = vWorld.xz;
    float fade = 1.0 - smoothstep(1.2 * uUnit, 6.5 * uUnit, length(q - uFadeCenter.xz));
    float minor = gridLine(q / (0.25 * uUnit));
    float major = gridLine(q / uUnit);
    float grid = max(minor * 0.2, major * 0.5) * fade;

    vec2 uv = (q - uShadowArea.xy) / max(uShadowArea.zw, vec2(1e-6)) * 0.5 + 0.5;
    float inside = step(0.0, uv.x) * step(uv.x, 1.0) * step(0.0, uv.y) * step(uv.y, 1.0);
    float shade = texture(uShadow, uv).r * inside;
    vec4 acc = over(vec4(uLineColor, grid), vec4(vec3(0.40, 0.40, 0.43), 0.10 * fade));
    acc = over(vec4(vec3(0.07, 0.06, 0.06), shade * 0.72), acc);
    fragColor = acc;
})";

// A 2-D overlay in widget pixels (origin top-left, y down), for the stroke being drawn.
const char *const kStrokeVertex = R"(#version 330 core
layout(location = 0) in vec2 aPixel;
uniform vec2 uViewport;
void main() {
    gl_Position = vec4(aPixel.x / uViewport.x * 2.0 - 1.0, 1.0 - aPixel.y / uViewport.y * 2.0, 0.0, 1.0);
})";

const char *const kStrokeFragment = R"(#version 330 core
uniform vec4 uColor;
out vec4 fragColor;
void main() { fragColor = uColor; })";

} // namespace linea::shaders
