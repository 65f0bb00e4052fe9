// GLSL of the OpenGL preview: the tracer's local Whitted/Phong term (engine/src/render/shading.cpp)
// evaluated per fragment, without shadows, reflection or refraction, and encoded to 8-bit sRGB
// exactly as kdtrace::linearToSrgb8 rounds. Normal maps bend the normal as SceneGeometry::surface
// does; emission is added to the local term; every texture reads uv through its uv transform.
#pragma once

namespace kdtrace::ui {

inline constexpr int kMaxGlLights = 16;

/// Vertex attribute locations: per vertex (Mesh), then per copy (Placement, mesh_placements.h).
inline constexpr unsigned kAttribPosition = 0, kAttribNormal = 1, kAttribUv = 2, kAttribTangent = 3;
inline constexpr unsigned kAttribObjectToWorld = 4;  ///< a mat4: locations 4 to 7
inline constexpr unsigned kAttribNormalMatrix = 8;   ///< a mat3: locations 8 to 10
inline constexpr unsigned kAttribWinding = 11;

// Normals (by A^-T) and tangents (by A) are moved and re-normalised per vertex, as the loaders'
// transformMesh moves a placed object's (engine/src/scene/mesh_utils.h): a copy drawn here shades
// as the same mesh flattened into world space. A mirror turns the bitangent w · cross(N, T), so it
// flips w as well.
inline constexpr const char* kPhongVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aTangent;
layout(location = 4) in mat4 aObjectToWorld;
layout(location = 8) in mat3 aNormalMatrix;
layout(location = 11) in float aWinding;
uniform mat4 uViewProjection;
out vec3 vPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;
flat out float vWinding;
vec3 unit(vec3 v) { return dot(v, v) > 0.0 ? normalize(v) : v; }  // zero: a mesh without tangents
void main() {
  vec4 world = aObjectToWorld * vec4(aPosition, 1.0);  // the identity for non-instanced meshes
  vPosition = world.xyz;
  vNormal = unit(aNormalMatrix * aNormal);
  vUv = aUv;
  vTangent = vec4(unit(mat3(aObjectToWorld) * aTangent.xyz), aTangent.w * aWinding);
  vWinding = aWinding;
  gl_Position = uViewProjection * world;
}
)";

inline constexpr const char* kPhongFragmentShader = R"(#version 330 core
in vec3 vPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;
flat in float vWinding;
out vec4 fragColour;

const int kMaxLights = 16;
uniform int uLightCount;
uniform int uLightType[kMaxLights];  // 0 point, 1 directional, 2 spot
uniform float uLightSpotScale[kMaxLights];  // kdtrace/spot_cone.h
uniform float uLightSpotOffset[kMaxLights];
uniform vec3 uLightPosition[kMaxLights];
uniform vec3 uLightDirection[kMaxLights];
uniform vec3 uLightIntensity[kMaxLights];
uniform int uLightInverseSquare[kMaxLights];
uniform vec3 uEye;
uniform vec3 uAmbient;
uniform vec3 uKa, uKd, uKs;
uniform float uShininess;
uniform int uHasTexture;
uniform sampler2D uTexture;
uniform mat3 uDiffuseUv;
uniform int uHasNormalMap;
uniform sampler2D uNormalMap;
uniform mat3 uNormalUv;
uniform float uNormalScale;
uniform vec3 uKe;
uniform int uHasEmissiveMap;
uniform sampler2D uEmissiveMap;
uniform mat3 uEmissiveUv;

float srgb8(float c);  // gl/srgb_shader.h

// The tracer's texel centres put v = 1 at row 0, the first row uploaded (t = 0).
vec3 lookup(sampler2D map, mat3 uvTransform) {
  vec2 uv = (uvTransform * vec3(vUv, 1.0)).xy;
  return texture(map, vec2(uv.x, 1.0 - uv.y)).rgb;
}

// SceneGeometry::perturbedNormal: glTF's (2c - 1)(scale, scale, 1) in the interpolated frame.
vec3 shadingNormal() {
  vec3 fallback = normalize(vNormal);
  if (uHasNormalMap == 0) return fallback;
  vec3 c = (2.0 * lookup(uNormalMap, uNormalUv) - 1.0) * vec3(uNormalScale, uNormalScale, 1.0);
  vec3 bitangent = (vTangent.w < 0.0 ? -1.0 : 1.0) * cross(vNormal, vTangent.xyz);
  vec3 p = c.x * vTangent.xyz + c.y * bitangent + c.z * vNormal;
  return length(p) > 0.0 ? normalize(p) : fallback;
}

void main() {
  vec3 dir = normalize(vPosition - uEye);
  vec3 shading = shadingNormal();
  // With a normal map the triangle's side decides, as in the tracer: front faces are its winding's,
  // in object space (a mirrored copy's world winding is reversed).
  bool front = gl_FrontFacing == (vWinding > 0.0);
  bool back = uHasNormalMap != 0 ? !front : dot(shading, dir) > 0.0;
  vec3 n = back ? -shading : shading;
  // Only the side of the true surface matters below, so the sign of this normal does not.
  vec3 geometric = cross(dFdx(vPosition), dFdy(vPosition));
  vec3 toViewer = -dir;
  float viewerSide = dot(geometric, toViewer);

  vec3 tex = uHasTexture != 0 ? lookup(uTexture, uDiffuseUv) : vec3(1.0);
  vec3 kd = uKd * tex;
  vec3 colour = uAmbient * uKa * tex;
  colour += uKe * (uHasEmissiveMap != 0 ? lookup(uEmissiveMap, uEmissiveUv) : vec3(1.0));
  for (int i = 0; i < uLightCount; ++i) {
    vec3 toLight;
    vec3 intensity = uLightIntensity[i];
    if (uLightType[i] != 1) {
      toLight = uLightPosition[i] - vPosition;
      float d2 = dot(toLight, toLight);
      if (!(d2 > 0.0)) continue;
      if (uLightInverseSquare[i] != 0) intensity /= d2;
    } else {
      toLight = -uLightDirection[i];
    }
    vec3 l = normalize(toLight);
    if (uLightType[i] == 2) {
      float cosAxis = dot(normalize(uLightDirection[i]), -l);
      float t = clamp(cosAxis * uLightSpotScale[i] + uLightSpotOffset[i], 0.0, 1.0);
      intensity *= t * t;
    }
    float cosTheta = dot(n, l);
    if (!(cosTheta > 0.0) || dot(geometric, l) * viewerSide <= 0.0) continue;
    vec3 r = reflect(-l, n);
    float rv = max(0.0, dot(r, toViewer));
    float spec = uShininess == 0.0 ? 1.0 : pow(rv, uShininess);
    colour += intensity * (kd * cosTheta + uKs * spec);
  }
  fragColour = vec4(srgb8(colour.r), srgb8(colour.g), srgb8(colour.b), 1.0);
}
)";

}  // namespace kdtrace::ui
