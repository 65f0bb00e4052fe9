// The scene: one source of truth for the tracer and the viewer. Meshes are stored in world space
// (object transforms are applied at load), so both renderers read the same triangles, except the
// meshes that instances place: those are stored once, in object space (docs/instancing.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace kdtrace {

/// Whitted/Phong material; every colour term is per RGB channel.
struct Material {
  std::string name = "default";
  glm::vec3 ka{1.0f};  ///< ambient reflectance (multiplies Scene::ambient)
  glm::vec3 kd{0.7f};  ///< diffuse reflectance
  glm::vec3 ks{0.2f};  ///< specular reflectance
  float shininess = 32.0f;
  glm::vec3 kr{0.0f};       ///< mirror reflection weight
  glm::vec3 kt{0.0f};       ///< transmission weight
  float ior = 1.5f;         ///< index of refraction of the inside (outside is 1)
  int diffuseTexture = -1;  ///< index into Scene::textures, or -1; multiplies kd (and ka)
  /// Each texture's uv map (glTF KHR_texture_transform), applied to the mesh's uv as
  /// M · (u, v, 1) in Texture's convention (v = 1 at the top row); the identity leaves uv as is.
  glm::mat3 diffuseUvTransform{1.0f};
  /// Tangent-space normal map (Texture::linear data, glTF's convention: +X along the tangent, +Y
  /// along the bitangent, +Z out of the surface), or -1. The mesh needs Mesh::tangents.
  int normalTexture = -1;
  float normalScale = 1.0f;  ///< scales the map's X and Y (glTF normalTexture.scale)
  glm::mat3 normalUvTransform{1.0f};
  /// Emitted radiance, added to the local term: seen directly and in reflections, but it lights
  /// no other surface (Whitted: only lights do).
  glm::vec3 ke{0.0f};
  int emissiveTexture = -1;  ///< sRGB colour map multiplying ke, or -1
  glm::mat3 emissiveUvTransform{1.0f};
  /// Reflection and transmission weighted by the unpolarised dielectric Fresnel reflectance F for
  /// ior: F·kr and (1 − F)·kt (kr and kt act as tints); off: kr and kt as they are.
  bool fresnel = false;
  /// Shadow rays pass through this surface with their weight multiplied by kt (when kt > 0)
  /// instead of being blocked; they are not refracted (render/shading.h, shadowTransmittance).
  bool transmissiveShadows = false;
};

struct Light {
  enum class Type { Point, Directional, Spot };
  Type type = Type::Point;
  glm::vec3 position{0.0f};  ///< point and spot lights
  /// Directional lights: the direction light travels; spot lights: the cone's axis, pointing away
  /// from the light. Unit length.
  glm::vec3 direction{0.0f, -1.0f, 0.0f};
  glm::vec3 intensity{1.0f};   ///< RGB
  bool inverseSquare = false;  ///< point and spot lights: divide by distance²
  /// Spot lights: degrees from the axis, 0 <= innerAngle <= outerAngle <= 90, as glTF
  /// KHR_lights_punctual's innerConeAngle / outerConeAngle (kdtrace/spot_cone.h).
  float innerAngle = 0.0f;
  float outerAngle = 45.0f;
};

/// Pinhole camera. fovY is the full vertical field of view in degrees.
struct Camera {
  glm::vec3 position{0.0f, 0.0f, 5.0f};
  glm::vec3 lookAt{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovY = 45.0f;
  int width = 640;
  int height = 480;
};

/// Linear-RGB texture, row 0 at the top of the image (v = 1 at row 0, as OpenGL/glTF flip it).
struct Texture {
  enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
  std::string name;
  int width = 0, height = 0;
  std::vector<glm::vec3> texels;
  Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
  /// Data, not colour (normal maps): integer formats are the stored value / max, not sRGB-decoded.
  bool linear = false;
};

/// Indexed triangle mesh in world space. normals, uvs and tangents are empty or one per position.
struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  /// For normal maps, glTF's TANGENT convention: xyz a unit tangent along +u, w = ±1 the
  /// handedness, bitangent = w · cross(normal, tangent) (along +v in Texture's convention).
  std::vector<glm::vec4> tangents;
  std::vector<glm::uvec3> triangles;
  int material = 0;  ///< index into Scene::materials
  /// In object space and drawn only where Scene::instances place it; otherwise in world space and
  /// drawn once, as it is.
  bool instanced = false;
};

/// One placement of instanced meshes: Scene::meshes[firstMesh, firstMesh + meshCount), which all
/// have Mesh::instanced set, drawn with objectToWorld applied. The map is affine (last row
/// 0 0 0 1) and invertible; it may mirror and scale unevenly. Instances with the same mesh range
/// share one acceleration structure.
struct Instance {
  std::uint32_t firstMesh = 0;
  std::uint32_t meshCount = 1;
  glm::mat4 objectToWorld{1.0f};
};

/// What rays that leave the scene see (docs/scene-format.md, "sky"). Cube faces follow the OpenGL
/// cube-map convention (face selection and (s, t) of the OpenGL 4.6 specification, table 8.19),
/// with row 0 of each image at t = 0; the viewer draws the same faces as a GL cube map.
struct Sky {
  enum class Type { None, Cube, Equirect, Procedural };
  Type type = Type::None;       ///< None: Scene::background
  std::vector<Texture> images;  ///< Cube: +X, -X, +Y, -Y, +Z, -Z (square, one size); Equirect: one
  /// Cube: faces made for a left-handed world (Direct3D, Unity, Irrlicht): the lookup negates z, so
  /// that +Z is the face ahead of a camera looking down -Z and no face appears mirrored.
  bool leftHanded = false;
  glm::vec3 zenith{0.18f, 0.36f, 0.78f};        ///< Procedural: colour straight up,
  glm::vec3 horizon{0.7f, 0.8f, 0.92f};         ///< at the horizon,
  glm::vec3 ground{0.25f, 0.23f, 0.2f};         ///< and straight down
  glm::vec3 sunDirection{0.0f, 0.5f, -0.866f};  ///< unit, towards the sun
  glm::vec3 sunColour{12.0f, 11.0f, 9.0f};      ///< radiance of the sun disc
  float sunAngularRadius = 1.5f;                ///< degrees
};

struct LoadStats {
  std::size_t degenerateTrianglesDropped = 0;
  std::size_t normalsComputed = 0;  ///< meshes whose smooth normals were computed at load
  /// What a loader accepted but does not render as written, each "FILE: what"; the CLI prints
  /// them as "kdtrace: warning: FILE: what" and counts them in its summary.
  std::vector<std::string> warnings;
};

/// Render settings a scene file suggests (its "render" object, docs/scene-format.md), which the
/// programs use where their command line leaves a setting unset (kdtrace/render_hints.h).
struct RenderHints {
  std::optional<int> spp;
  std::optional<std::string> aa;  ///< a name of aaPatternNames() (kdtrace/setting_names.h)
  std::optional<float> aaThreshold;
  std::optional<int> maxDepth;
};

struct Scene {
  std::filesystem::path source;  ///< the file the scene came from (empty when built in code)
  Camera camera;
  glm::vec3 ambient{0.1f};
  glm::vec3 background{0.0f};  ///< colour of rays that leave the scene when it has no sky
  Sky sky;
  std::vector<Light> lights;
  std::vector<Material> materials{Material{}};
  std::vector<Texture> textures;
  std::vector<Mesh> meshes;
  std::vector<Instance> instances;
  RenderHints render;
  LoadStats loadStats;

  /// Triangles stored: each mesh once, instanced or not.
  std::size_t triangleCount() const {
    std::size_t n = 0;
    for (const Mesh& m : meshes) n += m.triangles.size();
    return n;
  }
  /// Triangles drawn: the non-instanced meshes' plus each instance's.
  std::size_t drawnTriangleCount() const {
    std::size_t n = 0;
    for (const Mesh& m : meshes)
      if (!m.instanced) n += m.triangles.size();
    for (const Instance& i : instances)
      for (std::uint32_t k = 0; k < i.meshCount; ++k)
        n += meshes[std::size_t(i.firstMesh) + k].triangles.size();
    return n;
  }
};

}  // namespace kdtrace
