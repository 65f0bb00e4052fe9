#include "gl/gl_program.h"

#include <stdexcept>
#include <string>

#include "gl/srgb_shader.h"

namespace kdtrace::ui {
namespace {

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::logic_error(std::string("GLSL compile error: ") + log);
  }
  return shader;
}

}  // namespace

GlProgram::GlProgram(const char* vertexSource, const char* fragmentSource) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertexSource);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragmentSource);
  const GLuint srgb = compile(GL_FRAGMENT_SHADER, kSrgbFragmentLibrary);
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glAttachShader(id_, srgb);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  glDeleteShader(srgb);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    throw std::logic_error(std::string("GLSL link error: ") + log);
  }
}

GlProgram::~GlProgram() {
  glDeleteProgram(id_);
}

}  // namespace kdtrace::ui
