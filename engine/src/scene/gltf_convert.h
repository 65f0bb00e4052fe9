// glTF's conventions turned into ours, without tinygltf: node transforms, cameras, punctual
// lights, PBR metallic-roughness to Phong, and decoded 8/16-bit sRGB pixels to a linear Texture.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "kdtrace/scene.h"

namespace kdtrace {

/// A node's local transform: its column-major `matrix` when it has 16 entries, else T·R·S from
/// translation (3), rotation quaternion (x, y, z, w) and scale (3), each optional.
glm::mat4 nodeTransform(const std::vector<double>& matrix, const std::vector<double>& translation,
                        const std::vector<double>& rotation, const std::vector<double>& scale);

/// A perspective camera at a node: it looks down the node's -Z with +Y up; yfov in radians; the
/// image is 640 wide and 640 / aspectRatio high when the aspect ratio is given.
Camera cameraAtNode(double yfov, double aspectRatio, const glm::mat4& world);

/// KHR_lights_punctual at a node: point and spot lights fall off with distance², spot lights and
/// directional lights shine down the node's -Z; a spot's cone angles are in radians.
Light punctualLightAtNode(const std::string& type, glm::vec3 colour, float intensity,
                          const glm::mat4& world, double innerCone = 0.0,
                          double outerCone = 0.7853981633974483);

struct PbrMaterial {
  glm::vec3 baseColor{1.0f};
  float metallic = 1.0f, roughness = 1.0f;  ///< glTF's defaults
  float transmission = 0.0f;                ///< KHR_materials_transmission
  float ior = 1.5f;                         ///< KHR_materials_ior
};

/// A Phong stand-in for a PBR material: dielectrics keep their base colour as diffuse and a 4%
/// grey specular, metals move the base colour into the specular (and mirror) term (the F0 blend of
/// the glTF 2.0 specification, Appendix B). The Blinn-Phong exponent matching a GGX/Beckmann lobe
/// of width α = roughness² is 2/α² − 2 (Walter et al., "Microfacet Models for Refraction through
/// Rough Surfaces", EGSR 2007), clamped to [1, 4096]. Mirror weight fades with roughness, since a
/// Whitted mirror is perfectly sharp. Transmissive materials are Fresnel dielectrics: their
/// transmission weight is added to the mirror weight and both are weighted by Fresnel's F.
Material phongFromPbr(const PbrMaterial& pbr);

/// Means of the blue (metallic) and green (roughness) channels of a metallicRoughnessTexture, as
/// stored: (metallic, roughness) in [0, 1]. These maps hold linear data, not sRGB colour. The first
/// form takes decoded 8/16-bit pixels (as textureFromPixels), the second a Texture from
/// readTexture, whose sRGB decoding of integer formats it undoes.
glm::vec2 meanMetallicRoughness(const std::vector<unsigned char>& pixels, int width, int height,
                                int components, int bits, const std::string& where);
glm::vec2 meanMetallicRoughness(const Texture& decoded);

/// Width × height read from a PNG, JPEG, BMP or GIF header, or 0 for another format: lets a loader
/// refuse an absurd image before a decoder allocates for it.
std::uint64_t encodedImagePixels(const std::vector<unsigned char>& bytes);

/// sRGB-encoded 8- or 16-bit pixels (1-4 channels, row 0 at the top) to linear RGB; grey is spread
/// to RGB and alpha ignored. With `linear` (data maps) the values are value / max, not decoded.
/// Throws InputError naming `where` when the buffer does not match.
Texture textureFromPixels(const std::vector<unsigned char>& pixels, int width, int height,
                          int components, int bits, const std::string& where, bool linear = false);

/// KHR_texture_transform's uv' = T(offset) · R(rotation) · S(scale) · uv (the extension's README:
/// R = mat3(cos, sin, 0, −sin, cos, 0, 0, 0, 1), column-major, rotation in radians), turned into
/// Texture's uv convention (v_ours = 1 − v_glTF) for Material's uv transforms: F · M · F with
/// F(u, v) = (u, 1 − v).
glm::mat3 uvTransformFromGltf(glm::vec2 offset, float rotation, glm::vec2 scale);

}  // namespace kdtrace
