#include "gl/sky_pass.h"

#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "gl/sky_shader.h"

namespace kdtrace::ui {
namespace {

void linearFiltering(GLenum target, GLint wrapS, GLint wrapT) {
  // Plain bilinear without mipmaps, as the tracer's sampleBilinear.
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, wrapS);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, wrapT);
}

}  // namespace

SkyPass::SkyPass(const Sky& sky) : program_(kSkyVertexShader, kSkyFragmentShader) {
  sky_ = sky;
  sky_.images.clear();
  glGenVertexArrays(1, &vao_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  if (sky.type == Sky::Type::Cube && sky.images.size() == 6) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_CUBE_MAP, texture_);
    // Row 0 of each image is uploaded first, at t = 0: the convention sky.cpp samples with.
    for (unsigned f = 0; f < 6; ++f) {
      const Texture& t = sky.images[f];
      glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB32F, t.width, t.height, 0, GL_RGB,
                   GL_FLOAT, t.texels.data());
    }
    linearFiltering(GL_TEXTURE_CUBE_MAP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  } else if (sky.type == Sky::Type::Equirect && sky.images.size() == 1) {
    const Texture& t = sky.images[0];
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, t.width, t.height, 0, GL_RGB, GL_FLOAT,
                 t.texels.data());
    linearFiltering(GL_TEXTURE_2D, GL_REPEAT, GL_CLAMP_TO_EDGE);
  }
}

SkyPass::~SkyPass() {
  if (texture_) glDeleteTextures(1, &texture_);
  glDeleteVertexArrays(1, &vao_);
}

void SkyPass::draw(const Camera& camera) const {
  if (sky_.type == Sky::Type::None) return;
  // The tracer's camera frame (engine/src/render/camera_rays.cpp).
  const glm::vec3 forward = glm::normalize(camera.lookAt - camera.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::vec3 up = glm::cross(right, forward);
  glUseProgram(program_.id());
  const auto vec3 = [this](const char* name, glm::vec3 v) {
    glUniform3fv(program_.uniform(name), 1, glm::value_ptr(v));
  };
  glUniform2f(program_.uniform("uViewport"), float(camera.width), float(camera.height));
  vec3("uForward", forward);
  vec3("uRight", right);
  vec3("uUp", up);
  glUniform1f(program_.uniform("uTanHalfFovY"), std::tan(glm::radians(camera.fovY) * 0.5f));
  glUniform1f(program_.uniform("uAspect"), float(camera.width) / float(camera.height));
  glUniform1i(program_.uniform("uType"), int(sky_.type));
  glUniform1i(program_.uniform("uLeftHanded"), sky_.leftHanded ? 1 : 0);
  vec3("uZenith", sky_.zenith);
  vec3("uHorizon", sky_.horizon);
  vec3("uGround", sky_.ground);
  vec3("uSunDirection", sky_.sunDirection);
  vec3("uSunColour", sky_.sunColour);
  glUniform1f(program_.uniform("uCosSun"), std::cos(glm::radians(sky_.sunAngularRadius)));
  glUniform1i(program_.uniform("uCube"), 1);
  glUniform1i(program_.uniform("uEquirect"), 2);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_CUBE_MAP, sky_.type == Sky::Type::Cube ? texture_ : 0);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, sky_.type == Sky::Type::Equirect ? texture_ : 0);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
}

}  // namespace kdtrace::ui
