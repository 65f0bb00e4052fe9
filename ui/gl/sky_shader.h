// GLSL of the viewer's sky pass: engine/src/shading/sky.cpp's skyRadiance per pixel of a
// full-screen triangle, on the tracer's primary-ray direction for that pixel
// (engine/src/render/camera_rays.cpp), and encoded to 8-bit sRGB as kdtrace::linearToSrgb8 rounds.
// The cube map is a GL cube map, whose face selection and (s, t) are the ones sky.cpp writes out
// (OpenGL 4.6, table 8.19), sampled without seamless filtering (clamped per face, as the tracer
// does).
#pragma once

namespace kdtrace::ui {

inline constexpr const char* kSkyVertexShader = R"(#version 330 core
void main() {
  // One triangle that covers the viewport: (-1,-1), (3,-1), (-1,3).
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

inline constexpr const char* kSkyFragmentShader = R"(#version 330 core
out vec4 fragColour;
uniform vec2 uViewport;  // width, height in pixels
uniform vec3 uForward, uRight, uUp;
uniform float uTanHalfFovY, uAspect;
uniform int uType;  // 1 cube, 2 equirect, 3 procedural (Sky::Type)
uniform int uLeftHanded;
uniform samplerCube uCube;
uniform sampler2D uEquirect;
uniform vec3 uZenith, uHorizon, uGround, uSunDirection, uSunColour;
uniform float uCosSun;

float srgb8(float c);  // gl/srgb_shader.h

void main() {
  // gl_FragCoord.y counts from the bottom; the tracer's py from the top: 1 - 2 py / H is this.
  float sx = (2.0 * gl_FragCoord.x / uViewport.x - 1.0) * uTanHalfFovY * uAspect;
  float sy = (2.0 * gl_FragCoord.y / uViewport.y - 1.0) * uTanHalfFovY;
  vec3 d = normalize(uForward + sx * uRight + sy * uUp);
  vec3 c;
  if (uType == 1) {
    c = texture(uCube, uLeftHanded != 0 ? vec3(d.xy, -d.z) : d).rgb;
  } else if (uType == 2) {
    float u = 0.5 + atan(d.x, -d.z) / (2.0 * 3.14159265358979);
    float v = 0.5 + asin(clamp(d.y, -1.0, 1.0)) / 3.14159265358979;
    c = texture(uEquirect, vec2(u, 1.0 - v)).rgb;
  } else {
    float y = clamp(d.y, -1.0, 1.0);
    c = y >= 0.0 ? mix(uHorizon, uZenith, sqrt(y)) : mix(uHorizon, uGround, sqrt(-y));
    if (dot(d, uSunDirection) >= uCosSun) c += uSunColour;
  }
  fragColour = vec4(srgb8(c.r), srgb8(c.g), srgb8(c.b), 1.0);
}
)";

}  // namespace kdtrace::ui
