#include "gltf_convert.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "kdtrace/error.h"

namespace kdtrace {

Material phongFromPbr(const PbrMaterial& pbr) {
  const float metallic = std::clamp(pbr.metallic, 0.0f, 1.0f);
  const float roughness = std::clamp(pbr.roughness, 0.0f, 1.0f);
  const float transmission = std::clamp(pbr.transmission, 0.0f, 1.0f);
  const glm::vec3 base = glm::clamp(pbr.baseColor, 0.0f, 1.0f);
  Material m;
  m.kd = base * (1.0f - metallic) * (1.0f - transmission);
  m.ka = m.kd;
  m.ks = glm::mix(glm::vec3(0.04f), base, metallic);
  const float alpha = std::max(roughness * roughness, 1e-3f);
  m.shininess = std::clamp(2.0f / (alpha * alpha) - 2.0f, 1.0f, 4096.0f);
  m.kr = base * metallic * (1.0f - roughness);
  m.kt = glm::vec3(transmission * (1.0f - metallic));
  m.ior = pbr.ior > 0.0f ? pbr.ior : 1.5f;
  return m;
}

namespace {

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

Texture textureFromPixels(const std::vector<unsigned char>& pixels, int width, int height,
                          int components, int bits, const std::string& where) {
  if (width <= 0 || height <= 0 || components < 1 || components > 4 || (bits != 8 && bits != 16))
    throw InputError(where, "embedded image has an unsupported layout (" + std::to_string(width) +
                                "x" + std::to_string(height) + ", " + std::to_string(components) +
                                " channels, " + std::to_string(bits) + " bits)");
  const std::size_t bytes = std::size_t(bits / 8);
  const std::size_t texels = std::size_t(width) * std::size_t(height);
  if (pixels.size() != texels * std::size_t(components) * bytes)
    throw InputError(where, "embedded image data does not match its size");
  static const std::array<float, 256> table8 = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[std::size_t(i)] = srgbToLinear(float(i) / 255.0f);
    return t;
  }();
  const auto channel = [&](std::size_t i, int c) {
    const std::size_t at = (i * std::size_t(components) + std::size_t(c)) * bytes;
    if (bytes == 1) return table8[pixels[at]];
    std::uint16_t v;
    std::memcpy(&v, &pixels[at], 2);
    return srgbToLinear(float(v) / 65535.0f);
  };
  Texture t;
  t.width = width;
  t.height = height;
  t.texels.resize(texels);
  const bool grey = components < 3;
  for (std::size_t i = 0; i < texels; ++i)
    t.texels[i] =
        grey ? glm::vec3(channel(i, 0)) : glm::vec3(channel(i, 0), channel(i, 1), channel(i, 2));
  return t;
}

}  // namespace kdtrace
