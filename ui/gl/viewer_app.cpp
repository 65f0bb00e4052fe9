#include "gl/viewer_app.h"

#include <algorithm>
#include <cstdio>

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "gl/snapshot.h"
#include "kdtrace/error.h"
#include "kdtrace/image_io.h"

namespace kdtrace::ui {
namespace {

ViewerApp& app(GLFWwindow* w) {
  return *static_cast<ViewerApp*>(glfwGetWindowUserPointer(w));
}

void keyCallback(GLFWwindow* w, int key, int, int action, int) {
  app(w).requestRedraw();
  app(w).onKey(key, action);
}
void buttonCallback(GLFWwindow* w, int button, int action, int) {
  app(w).requestRedraw();
  app(w).onMouseButton(button, action);
}
void cursorCallback(GLFWwindow* w, double x, double y) {
  app(w).requestRedraw();
  app(w).onCursor(x, y);
}
void scrollCallback(GLFWwindow* w, double, double dy) {
  app(w).requestRedraw();
  app(w).onScroll(dy);
}
void refreshCallback(GLFWwindow* w) {
  app(w).requestRedraw();
}

std::vector<std::uint32_t> packed(const Image& image) {
  std::vector<std::uint32_t> out(image.rgb.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = packRgba8(image.rgb[i]);
  return out;
}

}  // namespace

ViewerApp::ViewerApp(GLFWwindow* window, Scene& scene, const SceneGeometry& geometry,
                     ViewerOptions options)
    : window_(window),
      scene_(scene),
      geometry_(geometry),
      options_(std::move(options)),
      params_{scene.ambient, scene.background, scene.lights, scene.materials},
      orbit_(scene.camera),
      renderer_(scene),
      compositor_() {
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, keyCallback);
  glfwSetMouseButtonCallback(window_, buttonCallback);
  glfwSetCursorPosCallback(window_, cursorCallback);
  glfwSetScrollCallback(window_, scrollCallback);
  glfwSetWindowRefreshCallback(window_, refreshCallback);
  for (const Material& m : scene.materials) panel_.originalTextures.push_back(m.diffuseTexture);
  panel_.params = &params_;
  panel_.settings = &options_.settings;
  panel_.sceneName = scene.source.filename().string();
  panel_.triangles = scene.drawnTriangleCount();
  panel_.storedTriangles = scene.triangleCount();
  panel_.instances = scene.instances.size();
  panel_.accelerator = geometry.accelerator().name();
  panel_.buildSeconds = geometry.accelerator().buildSeconds();
  panel_.liveMode = options_.live;
  if (options_.live) machine_.handle(ViewEvent::LiveOn);
  if (!options_.frameLog.empty()) {
    frameLog_ = std::fopen(options_.frameLog.c_str(), "w");
    if (!frameLog_) throw InputError(options_.frameLog, "cannot be opened for writing");
    std::fprintf(frameLog_, "# time_s\tfactor\tspp\ttrace_ms\n");
  }
}

ViewerApp::~ViewerApp() {
  job_.reset();  // cancels and joins before the scene it reads goes away
  live_.reset();
  if (frameLog_) std::fclose(frameLog_);
  glfwSetWindowUserPointer(window_, nullptr);
}

void ViewerApp::onKey(int key, int action) {
  if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
  switch (key) {
    case GLFW_KEY_X:
      pending_.push_back(ViewEvent::KeyX);
      break;
    case GLFW_KEY_Y:
      pending_.push_back(ViewEvent::KeyY);
      break;
    case GLFW_KEY_ESCAPE:
      pending_.push_back(ViewEvent::Close);
      break;
    case GLFW_KEY_R:
      orbit_.reset();
      cameraMoved();
      break;
    case GLFW_KEY_P:
      dumpRequested_ = true;
      break;
    case GLFW_KEY_H:
      options_.showPanel = !options_.showPanel;
      break;
    case GLFW_KEY_C:
      panel_.compare = panel_.compare == DisplayMode::OpenGl  ? DisplayMode::Split
                       : panel_.compare == DisplayMode::Split ? DisplayMode::Difference
                                                              : DisplayMode::OpenGl;
      break;
    default:
      break;
  }
}

void ViewerApp::onMouseButton(int button, int action) {
  if (action == GLFW_PRESS && !ImGui::GetIO().WantCaptureMouse && dragButton_ < 0) {
    dragButton_ = button;
    glfwGetCursorPos(window_, &lastX_, &lastY_);
  } else if (action == GLFW_RELEASE && button == dragButton_) {
    dragButton_ = -1;
  }
}

void ViewerApp::onCursor(double x, double y) {
  const float dx = float(x - lastX_), dy = float(y - lastY_);
  lastX_ = x;
  lastY_ = y;
  if (dragButton_ < 0 || (dx == 0.0f && dy == 0.0f)) return;
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  if (dragButton_ == GLFW_MOUSE_BUTTON_LEFT)
    orbit_.orbit(dx, dy, h);
  else
    orbit_.pan(dx, dy, h);
  cameraMoved();
}

void ViewerApp::onScroll(double dy) {
  if (ImGui::GetIO().WantCaptureMouse || dy == 0.0) return;
  orbit_.zoom(float(dy));
  cameraMoved();
}

void ViewerApp::cameraMoved() {
  pending_.push_back(ViewEvent::CameraMoved);
}

void ViewerApp::dispatch(ViewEvent event) {
  const bool wasLive = machine_.state() == ViewState::Live;
  const ViewActions a = machine_.handle(event);
  if (a.cancelTrace && job_) job_->cancel();
  if (a.cancelTrace && wasLive) dropLive();
  if (a.clearImage) {
    job_.reset();
    dropLive();
    compositor_.clearTrace();
  }
  if (a.liveMoved) schedule_.moved();
  if (a.startTrace && machine_.state() == ViewState::Live) {
    job_.reset();
    schedule_.restart();  // the view is still: refine it
  } else if (a.startTrace) {
    startTrace();
  }
  if (a.quit) quit_ = true;
}

void ViewerApp::applyParamsToScene() {
  // Called only while no trace runs, so the tracer's scene may take the panel's edits.
  scene_.ambient = params_.ambient;
  scene_.background = params_.background;
  scene_.lights = params_.lights;
  scene_.materials = params_.materials;
  scene_.camera = orbit_.camera(compositor_.width(), compositor_.height());
}

void ViewerApp::startTrace() {
  job_.reset();
  applyParamsToScene();
  RenderSettings settings = options_.settings;
  settings.width = compositor_.width();
  settings.height = compositor_.height();
  compositor_.clearTrace();
  job_ = std::make_unique<TraceJob>(scene_, geometry_, settings);
}

void ViewerApp::pollTrace() {
  if (!job_ || machine_.state() != ViewState::Tracing) return;
  for (const FinishedTile& tile : job_->takeTiles()) compositor_.uploadTile(tile);
  if (!job_->finished()) return;
  if (job_->completed()) {
    const RenderResult& r = *job_->result();
    compositor_.uploadWhole(packed(r.image));  // also covers a renderer that reports no tiles
    panel_.lastRender = RenderStats{r.image.width, r.image.height, r.rays, r.seconds};
    screenshotDue_ = !options_.screenshotOnTraceDone.empty();
    dispatch(ViewEvent::TraceFinished);
  } else {
    const std::string error = job_->error();
    std::fprintf(stderr, "kdtrace-view: trace failed: %s\n", error.c_str());
    panel_.message = "trace failed: " + error;
    dispatch(ViewEvent::KeyY);
  }
}

void ViewerApp::handleResize() {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  if (w <= 0 || h <= 0 || (w == compositor_.width() && h == compositor_.height())) return;
  if (machine_.showsTrace()) dispatch(ViewEvent::CameraMoved);
  compositor_.resize(w, h);
  requestRedraw();
}

void ViewerApp::drawFrame() {
  DisplayMode mode = DisplayMode::OpenGl;
  if (machine_.showsTrace())
    mode = panel_.compare == DisplayMode::OpenGl ? DisplayMode::Trace : panel_.compare;
  if (machine_.state() != ViewState::Live) liveShown_ = false;
  // A whole live image hides the OpenGL preview, which is then not drawn: under llvmpipe it takes
  // most of a frame's time, time the live frames need (docs/viewer.md, "Live mode"). Elsewhere
  // the preview shows (the OpenGL view, the compare modes, a one-shot trace's untraced tiles).
  if (mode != DisplayMode::Trace || !liveShown_) drawPreview();
  compositor_.present(mode, panel_.split * float(compositor_.width()), panel_.differenceGain);
}

void ViewerApp::drawPreview() {
  compositor_.bindPreviewTarget();
  renderer_.draw(params_, orbit_.camera(compositor_.width(), compositor_.height()));
}

void ViewerApp::dumpWindow(const std::string& path) {
  try {
    writePackedPng(path, compositor_.width(), compositor_.height(),
                   readWindowPixels(compositor_.width(), compositor_.height()));
    std::printf("saved %s\n", path.c_str());
    std::fflush(stdout);
  } catch (const InputError& e) {
    std::fprintf(stderr, "kdtrace-view: %s\n", e.what());
  }
}

void ViewerApp::saveShown() {
  const bool traced = machine_.state() == ViewState::Done && job_ && job_->result();
  try {
    const std::vector<std::uint32_t> pixels =
        traced ? packed(job_->result()->image) : (drawPreview(), compositor_.readPreview());
    saveView(panel_.savePath, compositor_.width(), compositor_.height(), pixels,
             traced ? &job_->result()->image : nullptr);
    panel_.message = "saved " + panel_.savePath;
  } catch (const InputError& e) {
    panel_.message = e.what();
  }
}

void ViewerApp::fillPanelModel() {
  panel_.state = machine_.state();
  panel_.progress.reset();
  if (job_ && machine_.state() == ViewState::Tracing) panel_.progress = job_->progress();
  if (machine_.state() != ViewState::Live) panel_.live.reset();
}

void ViewerApp::applyPanel(const PanelRequests& r) {
  if (r.edited) pending_.push_back(ViewEvent::Edit);
  if (r.liveToggled) pending_.push_back(panel_.liveMode ? ViewEvent::LiveOn : ViewEvent::LiveOff);
  if (r.trace) pending_.push_back(ViewEvent::KeyX);
  if (r.back) pending_.push_back(ViewEvent::KeyY);
  if (r.resetCamera) {
    orbit_.reset();
    cameraMoved();
  }
  if (r.save) saveShown();
}

void ViewerApp::run() {
  while (!quit_) {
    // Tiles are polled 30 times a second while tracing; otherwise the loop sleeps until input
    // arrives, so that it leaves the cores to the tracer and to other programs.
    // In live mode a new image is looked for every 5 ms, so that it shows within a frame.
    const ViewState state = machine_.state();
    glfwWaitEventsTimeout(state == ViewState::Live && live_ ? 0.005
                          : state == ViewState::Tracing     ? 1.0 / 30.0
                                                            : 0.1);
    if (glfwWindowShouldClose(window_)) pending_.push_back(ViewEvent::Close);
    handleResize();
    for (ViewEvent e : std::exchange(pending_, {})) dispatch(e);
    if (quit_) break;
    pollTrace();
    pollLive();
    // Live mode polls every 5 ms; a frame is drawn only when something changed (input, a new
    // image, a dump), so that the OpenGL drawing (on the CPU with llvmpipe) leaves the cores to
    // the tracer.
    if (machine_.state() == ViewState::Live && redrawFrames_ == 0 && !dumpRequested_ &&
        !screenshotDue_)
      continue;
    redrawFrames_ = std::max(redrawFrames_ - 1, 0);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    fillPanelModel();
    if (options_.showPanel) applyPanel(drawPanel(panel_));
    ImGui::Render();

    drawFrame();
    // The dumps are taken before the panel is drawn over the image.
    if (dumpRequested_)
      dumpWindow(options_.dumpPrefix + "-" + std::to_string(dumpCount_++) + ".png");
    if (screenshotDue_) dumpWindow(options_.screenshotOnTraceDone);
    dumpRequested_ = screenshotDue_ = false;
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(window_);
  }
}

}  // namespace kdtrace::ui
