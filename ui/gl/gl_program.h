// A linked GLSL program. Compile and link errors abort with the driver's log: a shader that does
// not build is a bug in the viewer, not bad input.
#pragma once

#include <epoxy/gl.h>

namespace kdtrace::ui {

class GlProgram {
 public:
  GlProgram(const char* vertexSource, const char* fragmentSource);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

}  // namespace kdtrace::ui
