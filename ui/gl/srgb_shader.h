// The sRGB encoding of kdtrace::linearToSrgb8 in GLSL, compiled once as its own fragment-shader
// object and linked into every program, so that the preview and the tracer's PNG share one
// definition of the 8-bit pixel. Fragment shaders declare `float srgb8(float c);` to use it.
#pragma once

namespace kdtrace::ui {

inline constexpr const char* kSrgbFragmentLibrary = R"(#version 330 core
// linearToSrgb8, then back to [0,1] so that the UNORM8 store keeps the same byte.
float srgb8(float c) {
  if (!(c > 0.0)) return 0.0;
  if (c >= 1.0) return 1.0;
  float s = c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
  return floor(s * 255.0 + 0.5) / 255.0;
}
)";

}  // namespace kdtrace::ui
