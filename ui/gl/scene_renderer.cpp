#include "gl/scene_renderer.h"

#include <algorithm>
#include <cstdio>

#include <glm/gtc/type_ptr.hpp>

#include "gl/phong_shader.h"
#include "kdtrace/image_io.h"
#include "kdtrace/spot_cone.h"
#include "view_projection.h"

namespace kdtrace::ui {
namespace {

GLint glWrap(Texture::Wrap wrap) {
  switch (wrap) {
    case Texture::Wrap::ClampToEdge:
      return GL_CLAMP_TO_EDGE;
    case Texture::Wrap::MirroredRepeat:
      return GL_MIRRORED_REPEAT;
    case Texture::Wrap::Repeat:
      break;
  }
  return GL_REPEAT;
}

GLuint uploadTexture(const Texture& t) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  // Linear float texels and plain bilinear filtering without mipmaps: the tracer's
  // sampleBilinear, with the same wrap modes.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, t.width, t.height, 0, GL_RGB, GL_FLOAT,
               t.texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(t.wrapS));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(t.wrapT));
  return id;
}

}  // namespace

SceneRenderer::SceneRenderer(const Scene& scene, CopyDraw copyDraw)
    : program_(kPhongVertexShader, kPhongFragmentShader),
      sky_(scene.sky),
      copyDraw_(copyDraw),
      world_(worldBounds(scene)) {
  const std::vector<std::vector<Placement>> placements = meshPlacements(scene);
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (!placements[m].empty())
      meshes_.push_back(std::make_unique<GpuMesh>(scene.meshes[m], placements[m]));
  for (const Texture& t : scene.textures) textures_.push_back(uploadTexture(t));
}

SceneRenderer::~SceneRenderer() {
  meshes_.clear();
  if (!textures_.empty()) glDeleteTextures(GLsizei(textures_.size()), textures_.data());
}

void SceneRenderer::setLights(const ShadingParams& params) const {
  const int count = std::min(int(params.lights.size()), kMaxGlLights);
  glUniform1i(program_.uniform("uLightCount"), count);
  const auto at = [this](const char* name, int i) {
    char element[64];
    std::snprintf(element, sizeof element, "%s[%d]", name, i);
    return program_.uniform(element);
  };
  for (int i = 0; i < count; ++i) {
    const Light& l = params.lights[std::size_t(i)];
    const int type = l.type == Light::Type::Point ? 0 : l.type == Light::Type::Directional ? 1 : 2;
    glUniform1i(at("uLightType", i), type);
    const SpotCone cone = spotCone(l);
    glUniform1f(at("uLightSpotScale", i), cone.scale);
    glUniform1f(at("uLightSpotOffset", i), cone.offset);
    glUniform3fv(at("uLightPosition", i), 1, glm::value_ptr(l.position));
    glUniform3fv(at("uLightDirection", i), 1, glm::value_ptr(l.direction));
    glUniform3fv(at("uLightIntensity", i), 1, glm::value_ptr(l.intensity));
    glUniform1i(at("uLightInverseSquare", i), l.inverseSquare ? 1 : 0);
  }
}

void SceneRenderer::setMaterial(const Material& m) const {
  glUniform3fv(program_.uniform("uKa"), 1, glm::value_ptr(m.ka));
  glUniform3fv(program_.uniform("uKd"), 1, glm::value_ptr(m.kd));
  glUniform3fv(program_.uniform("uKs"), 1, glm::value_ptr(m.ks));
  glUniform1f(program_.uniform("uShininess"), m.shininess);
  glUniform3fv(program_.uniform("uKe"), 1, glm::value_ptr(m.ke));
  glUniform1f(program_.uniform("uNormalScale"), m.normalScale);
  bindMap(m.diffuseTexture, m.diffuseUvTransform, 0, "uHasTexture", "uDiffuseUv");
  bindMap(m.normalTexture, m.normalUvTransform, 1, "uHasNormalMap", "uNormalUv");
  bindMap(m.emissiveTexture, m.emissiveUvTransform, 2, "uHasEmissiveMap", "uEmissiveUv");
}

void SceneRenderer::bindMap(int texture, const glm::mat3& uvTransform, int unit, const char* has,
                            const char* transform) const {
  const bool mapped = texture >= 0 && std::size_t(texture) < textures_.size();
  glUniform1i(program_.uniform(has), mapped ? 1 : 0);
  glUniformMatrix3fv(program_.uniform(transform), 1, GL_FALSE, glm::value_ptr(uvTransform));
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D, mapped ? textures_[std::size_t(texture)] : 0);
}

void SceneRenderer::draw(const ShadingParams& params, const Camera& camera) const {
  glViewport(0, 0, camera.width, camera.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // the tracer sees both sides of every triangle
  glDisable(GL_BLEND);
  // The clear stores exactly these bytes: k / 255 converts back to k.
  glClearColor(float(linearToSrgb8(params.background.r)) / 255.0f,
               float(linearToSrgb8(params.background.g)) / 255.0f,
               float(linearToSrgb8(params.background.b)) / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  sky_.draw(camera);
  glEnable(GL_DEPTH_TEST);
  const glm::mat4 viewProjection =
      projectionMatrix(camera, depthRangeFor(world_, camera)) * viewMatrix(camera);
  glUseProgram(program_.id());
  glUniformMatrix4fv(program_.uniform("uViewProjection"), 1, GL_FALSE,
                     glm::value_ptr(viewProjection));
  glUniform3fv(program_.uniform("uEye"), 1, glm::value_ptr(camera.position));
  glUniform3fv(program_.uniform("uAmbient"), 1, glm::value_ptr(params.ambient));
  glUniform1i(program_.uniform("uTexture"), 0);
  glUniform1i(program_.uniform("uNormalMap"), 1);
  glUniform1i(program_.uniform("uEmissiveMap"), 2);
  setLights(params);
  for (const std::unique_ptr<GpuMesh>& g : meshes_) {
    const int last = int(params.materials.size()) - 1;
    setMaterial(params.materials[std::size_t(std::clamp(g->material(), 0, last))]);
    g->draw(copyDraw_);
  }
  glDisable(GL_DEPTH_TEST);
}

}  // namespace kdtrace::ui
