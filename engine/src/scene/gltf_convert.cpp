#include "scene/gltf_convert.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "kdtrace/error.h"

namespace kdtrace {

glm::mat4 nodeTransform(const std::vector<double>& matrix, const std::vector<double>& translation,
                        const std::vector<double>& rotation, const std::vector<double>& scale) {
  glm::mat4 m(1.0f);
  if (matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = float(matrix[std::size_t(c * 4 + r)]);
    return m;
  }
  if (translation.size() == 3)
    m = glm::translate(m, glm::vec3(translation[0], translation[1], translation[2]));
  if (rotation.size() == 4)
    m *= glm::mat4_cast(glm::normalize(
        glm::quat(float(rotation[3]), float(rotation[0]), float(rotation[1]), float(rotation[2]))));
  if (scale.size() == 3) m = glm::scale(m, glm::vec3(scale[0], scale[1], scale[2]));
  return m;
}

Camera cameraAtNode(double yfov, double aspectRatio, const glm::mat4& world) {
  Camera cam;
  cam.fovY = float(glm::degrees(yfov));
  if (aspectRatio > 0.0)
    cam.height = std::clamp(int(std::lround(cam.width / aspectRatio)), 1, 65536);
  const glm::mat3 r(world);
  cam.position = glm::vec3(world[3]);
  cam.lookAt = cam.position + glm::normalize(r * glm::vec3(0, 0, -1));
  cam.up = glm::normalize(r * glm::vec3(0, 1, 0));
  return cam;
}

Light punctualLightAtNode(const std::string& type, glm::vec3 colour, float intensity,
                          const glm::mat4& world, double innerCone, double outerCone) {
  Light l;
  l.intensity = colour * intensity;
  const glm::vec3 down = glm::normalize(glm::mat3(world) * glm::vec3(0, 0, -1));
  if (type == "directional") {
    l.type = Light::Type::Directional;
    l.direction = down;
    return l;
  }
  l.type = type == "spot" ? Light::Type::Spot : Light::Type::Point;
  l.position = glm::vec3(world[3]);
  l.inverseSquare = true;
  if (l.type == Light::Type::Spot) {
    l.direction = down;
    l.innerAngle = float(glm::degrees(innerCone));
    l.outerAngle = float(glm::degrees(outerCone));
  }
  return l;
}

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
  if (transmission > 0.0f) {
    // The dielectric's own reflection, weighted by its Fresnel reflectance like the transmission
    // (KHR_materials_transmission: the glass is a dielectric BTDF under a Fresnel-weighted BRDF).
    m.kr = glm::min(m.kr + m.kt, glm::vec3(1.0f));
    m.fresnel = true;
  }
  return m;
}

namespace {

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float srgbEncode(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace

glm::vec2 meanMetallicRoughness(const std::vector<unsigned char>& pixels, int width, int height,
                                int components, int bits, const std::string& where) {
  const std::size_t texels = std::size_t(std::max(width, 0)) * std::size_t(std::max(height, 0));
  const std::size_t bytes = bits == 16 ? 2 : 1;
  if (texels == 0 || components < 1 || components > 4 || (bits != 8 && bits != 16) ||
      pixels.size() != texels * std::size_t(components) * bytes)
    throw InputError(where, "metallic-roughness image has an unsupported layout");
  // Grey images carry the same value in every channel.
  const std::size_t g = components >= 3 ? 1 : 0, b = components >= 3 ? 2 : 0;
  const auto value = [&](std::size_t i, std::size_t c) {
    const std::size_t at = (i * std::size_t(components) + c) * bytes;
    if (bytes == 1) return double(pixels[at]) / 255.0;
    std::uint16_t v;
    std::memcpy(&v, &pixels[at], 2);
    return double(v) / 65535.0;
  };
  double metallic = 0.0, roughness = 0.0;
  for (std::size_t i = 0; i < texels; ++i) {
    metallic += value(i, b);
    roughness += value(i, g);
  }
  return {float(metallic / double(texels)), float(roughness / double(texels))};
}

glm::vec2 meanMetallicRoughness(const Texture& t) {
  if (t.texels.empty()) return glm::vec2(1.0f);
  double metallic = 0.0, roughness = 0.0;
  for (const glm::vec3& c : t.texels) {
    metallic += srgbEncode(c.b);
    roughness += srgbEncode(c.g);
  }
  const double n = double(t.texels.size());
  return {float(metallic / n), float(roughness / n)};
}

std::uint64_t encodedImagePixels(const std::vector<unsigned char>& b) {
  const auto be16 = [&](std::size_t i) { return std::uint64_t(b[i]) << 8 | b[i + 1]; };
  const auto le16 = [&](std::size_t i) { return std::uint64_t(b[i + 1]) << 8 | b[i]; };
  const auto be32 = [&](std::size_t i) { return be16(i) << 16 | be16(i + 2); };
  const auto le32 = [&](std::size_t i) { return le16(i + 2) << 16 | le16(i); };
  const std::size_t n = b.size();
  if (n >= 24 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G')
    return be32(16) * be32(20);
  if (n >= 26 && b[0] == 'B' && b[1] == 'M') {
    const std::uint64_t h = le32(22);
    return le32(18) * (h & 0x80000000u ? (0x100000000ull - h) : h);  // negative: top-down
  }
  if (n >= 10 && b[0] == 'G' && b[1] == 'I' && b[2] == 'F') return le16(6) * le16(8);
  if (n >= 4 && b[0] == 0xFF && b[1] == 0xD8) {
    // Walk the JPEG segments to the first start-of-frame marker (SOF0-15 but DHT, JPG, DAC).
    for (std::size_t i = 2; i + 9 < n && b[i] == 0xFF;) {
      const unsigned marker = b[i + 1];
      if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC)
        return be16(i + 5) * be16(i + 7);
      i += 2 + std::size_t(be16(i + 2));
    }
  }
  return 0;
}

Texture textureFromPixels(const std::vector<unsigned char>& pixels, int width, int height,
                          int components, int bits, const std::string& where, bool linear) {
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
    if (bytes == 1) return linear ? float(pixels[at]) / 255.0f : table8[pixels[at]];
    std::uint16_t v;
    std::memcpy(&v, &pixels[at], 2);
    return linear ? float(v) / 65535.0f : srgbToLinear(float(v) / 65535.0f);
  };
  Texture t;
  t.linear = linear;
  t.width = width;
  t.height = height;
  t.texels.resize(texels);
  const bool grey = components < 3;
  for (std::size_t i = 0; i < texels; ++i)
    t.texels[i] =
        grey ? glm::vec3(channel(i, 0)) : glm::vec3(channel(i, 0), channel(i, 1), channel(i, 2));
  return t;
}

glm::mat3 uvTransformFromGltf(glm::vec2 offset, float rotation, glm::vec2 scale) {
  const float c = std::cos(rotation), s = std::sin(rotation);
  // Column-major like GLSL's mat3, entry for entry as the extension's README writes them.
  const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  const glm::mat3 r(c, s, 0, -s, c, 0, 0, 0, 1);
  const glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  const glm::mat3 flip(1, 0, 0, 0, -1, 0, 0, 1, 1);  // (u, v) -> (u, 1 - v), its own inverse
  return flip * t * r * sc * flip;
}

}  // namespace kdtrace
