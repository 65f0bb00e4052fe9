#include "gl/view_compositor.h"

#include <algorithm>

namespace kdtrace::ui {
namespace {

// A full-window triangle; texels are fetched 1:1 so that the shown bytes are the images' bytes.
constexpr const char* kVertexShader = R"(#version 330 core
void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
uniform sampler2D uPreview;  // GL rows: row 0 at the bottom, like the window
uniform sampler2D uTrace;    // the tracer's rows: row 0 at the top
uniform int uMode;           // 0 preview, 1 trace, 2 split, 3 difference
uniform float uSplitX;
uniform float uGain;
out vec4 fragColour;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uPreview, 0);
  vec4 gl = texelFetch(uPreview, p, 0);
  vec4 rt = texelFetch(uTrace, ivec2(p.x, size.y - 1 - p.y), 0);
  vec4 traced = rt.a > 0.0 ? rt : gl;  // tiles not finished yet show the preview
  if (uMode == 0) fragColour = gl;
  else if (uMode == 1) fragColour = traced;
  else if (uMode == 2) {
    float d = gl_FragCoord.x - uSplitX;
    fragColour = abs(d) < 0.5 ? vec4(1.0) : (d < 0.0 ? gl : traced);
  } else {
    fragColour = rt.a > 0.0 ? vec4(min(abs(gl.rgb - rt.rgb) * uGain, 1.0), 1.0) : vec4(0, 0, 0, 1);
  }
}
)";

}  // namespace

ViewCompositor::ViewCompositor() : program_(kVertexShader, kFragmentShader) {
  glGenVertexArrays(1, &emptyVao_);
}

ViewCompositor::~ViewCompositor() {
  release();
  glDeleteVertexArrays(1, &emptyVao_);
}

void ViewCompositor::release() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (previewDepth_) glDeleteRenderbuffers(1, &previewDepth_);
  const GLuint textures[] = {previewColour_, traceTexture_};
  glDeleteTextures(2, textures);
  fbo_ = previewColour_ = previewDepth_ = traceTexture_ = 0;
}

void ViewCompositor::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  release();
  width_ = std::max(width, 1);
  height_ = std::max(height, 1);
  const auto texture = [this]() {
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return id;
  };
  previewColour_ = texture();
  traceTexture_ = texture();
  clearTrace();
  glGenRenderbuffers(1, &previewDepth_);
  glBindRenderbuffer(GL_RENDERBUFFER, previewDepth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, previewColour_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, previewDepth_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ViewCompositor::bindPreviewTarget() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

void ViewCompositor::uploadTile(const FinishedTile& tile) {
  const TileRect& r = tile.rect;
  if (r.x1 > width_ || r.y1 > height_) return;  // a tile of an image from before a resize
  glBindTexture(GL_TEXTURE_2D, traceTexture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexSubImage2D(GL_TEXTURE_2D, 0, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_RGBA, GL_UNSIGNED_BYTE,
                  tile.rgba.data());
}

void ViewCompositor::uploadWhole(const std::vector<std::uint32_t>& rgba) {
  if (rgba.size() != std::size_t(width_) * std::size_t(height_)) return;
  uploadTile({{0, 0, width_, height_}, rgba});
}

void ViewCompositor::clearTrace() {
  const std::vector<std::uint32_t> transparent(std::size_t(width_) * std::size_t(height_), 0u);
  glBindTexture(GL_TEXTURE_2D, traceTexture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE,
                  transparent.data());
}

void ViewCompositor::present(DisplayMode mode, float splitX, float gain) const {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width_, height_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glUseProgram(program_.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, previewColour_);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, traceTexture_);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(program_.uniform("uPreview"), 0);
  glUniform1i(program_.uniform("uTrace"), 1);
  glUniform1i(program_.uniform("uMode"), int(mode));
  glUniform1f(program_.uniform("uSplitX"), splitX);
  glUniform1f(program_.uniform("uGain"), gain);
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

namespace {

std::vector<std::uint32_t> readBound(int width, int height) {
  std::vector<std::uint32_t> bottomUp(std::size_t(width) * std::size_t(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  std::vector<std::uint32_t> topDown(bottomUp.size());
  for (int y = 0; y < height; ++y)
    std::copy_n(bottomUp.begin() + std::ptrdiff_t(height - 1 - y) * width, width,
                topDown.begin() + std::ptrdiff_t(y) * width);
  for (std::uint32_t& p : topDown) p |= 0xFF000000u;
  return topDown;
}

}  // namespace

std::vector<std::uint32_t> ViewCompositor::readPreview() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  std::vector<std::uint32_t> pixels = readBound(width_, height_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return pixels;
}

std::vector<std::uint32_t> readWindowPixels(int width, int height) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  return readBound(width, height);
}

}  // namespace kdtrace::ui
