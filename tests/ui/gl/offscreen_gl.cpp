#include "offscreen_gl.h"

#include <cstdlib>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "gl/scene_renderer.h"
#include "gl/view_compositor.h"

namespace kdtrace::ui {
namespace {

std::string glfwMessage() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown GLFW error";
}

GLFWwindow* makeWindow(std::string& why) {
  if (!glfwInit()) {
    why = "glfwInit failed: " + glfwMessage();
    return nullptr;
  }
  std::atexit(glfwTerminate);
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(64, 64, "kdtrace GL test", nullptr, nullptr);
  if (!window) {
    why = "no OpenGL 3.3 core window: " + glfwMessage();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);
  return window;
}

}  // namespace

bool haveGlContext(std::string& why) {
  static std::string reason;
  static GLFWwindow* const window = makeWindow(reason);
  why = reason;
  return window != nullptr;
}

std::string glRendererName() {
  const GLubyte* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "?";
}

std::vector<std::uint32_t> renderPreview(const Scene& scene, CopyDraw mode) {
  const ShadingParams params{scene.ambient, scene.background, scene.lights, scene.materials};
  ViewCompositor compositor;
  compositor.resize(scene.camera.width, scene.camera.height);
  SceneRenderer renderer(scene, mode);
  compositor.bindPreviewTarget();
  renderer.draw(params, scene.camera);
  return compositor.readPreview();
}

}  // namespace kdtrace::ui
