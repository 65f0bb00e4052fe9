// kdtrace-view: the interactive viewer. OpenGL preview with the tracer's Phong shading and camera;
// 'x' ray traces the view, 'y' returns to OpenGL (see docs/viewer.md).
#include <malloc.h>
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include <epoxy/gl.h>
#include <CLI/CLI.hpp>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "gl/viewer_app.h"
#include "kdtrace/error.h"
#include "kdtrace/render_hints.h"
#include "kdtrace/scene_geometry.h"
#include "kdtrace/scene_loader.h"
#include "kdtrace/setting_names.h"

namespace {

struct Args {
  std::string scene;
  int width = 0, height = 0;
  kdtrace::ui::ViewerOptions viewer;
  kdtrace::GivenSettings given;  ///< what the scene's render hints must not override
};

void addOptions(CLI::App& app, Args& a) {
  kdtrace::RenderSettings& s = a.viewer.settings;
  app.add_option("scene", a.scene,
                 "Scene file (.json, .gltf, .glb, .obj); default: scenes/default.json");
  app.add_option("--width", a.width, "Window width (default: the scene camera's)");
  app.add_option("--height", a.height, "Window height (default: the scene camera's)");
  app.add_option("--spp", s.spp, "Primary samples per pixel")->capture_default_str();
  app.add_option("--aa", s.aa, "Anti-aliasing pattern: grid, jitter, random, sobol or adaptive")
      ->transform(CLI::CheckedTransformer(kdtrace::aaPatternNames(), CLI::ignore_case))
      ->default_str("jitter");
  app.add_option("--depth", s.maxDepth, "Maximum reflection/refraction depth")
      ->capture_default_str();
  app.add_option("--threads", s.threads, "Tracer threads (0: all cores)")->capture_default_str();
  app.add_option("--seed", s.seed, "Seed of the per-pixel sample sequences")->capture_default_str();
  app.add_option("--dump-prefix", a.viewer.dumpPrefix, "Key p saves the view to PREFIX-<n>.png")
      ->capture_default_str();
  app.add_option("--screenshot-on-trace-done", a.viewer.screenshotOnTraceDone,
                 "Save the view (without the panel) to this PNG whenever a trace completes");
  app.add_option("--frame-log", a.viewer.frameLog,
                 "Live mode: write a line per newly displayed ray-traced image (time, "
                 "resolution factor, spp, trace ms) to this file");
  app.add_flag("--live", a.viewer.live, "Start with the panel's live toggle on");
  app.add_option("--aa-threshold", s.aaThreshold, "Adaptive: contrast threshold")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  app.add_flag(
      "--no-panel", [&a](std::int64_t) { a.viewer.showPanel = false; },
      "Start with the panel hidden (key h toggles it)");
}

void glfwError(int code, const char* message) {
  std::fprintf(stderr, "kdtrace-view: GLFW error %d: %s\n", code, message);
}

int runViewer(Args args) {
  kdtrace::Scene scene = kdtrace::loadScene(args.scene.empty() ? kdtrace::defaultScenePath()
                                                               : std::filesystem::path(args.scene));
  kdtrace::applyRenderHints(scene.render, args.given, args.viewer.settings);
  const kdtrace::SceneGeometry geometry(scene);
  const int width = args.width > 0 ? args.width : scene.camera.width;
  const int height = args.height > 0 ? args.height : scene.camera.height;

  glfwSetErrorCallback(glfwError);
  if (!glfwInit()) return 1;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  const std::string title = "kdtrace-view: " + scene.source.filename().string();
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  {
    // Our callbacks first, so that ImGui's backend chains them.
    kdtrace::ui::ViewerApp app(window, scene, geometry, args.viewer);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330");

    app.run();

    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Live mode allocates and frees full-resolution buffers whenever a refinement starts and is
  // cancelled. glibc raises its mmap threshold after each such free, so later ones came from the
  // heap and stayed resident (+34 to +50 MB over a 60 s drag, bench/viewer_soak.sh); a fixed
  // threshold returns every buffer above 1 MiB to the system when it is freed.
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  CLI::App app{"kdtrace-view: OpenGL preview and interactive ray tracing of a scene"};
  Args args;
  addOptions(app, args);
  try {
    app.parse(argc, argv);
    args.given = {app.count("--spp") > 0, app.count("--aa") > 0, app.count("--aa-threshold") > 0,
                  app.count("--depth") > 0};
    return runViewer(args);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const kdtrace::InputError& e) {
    std::fprintf(stderr, "kdtrace-view: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kdtrace-view: internal error: %s\n", e.what());
    return 1;
  }
}
