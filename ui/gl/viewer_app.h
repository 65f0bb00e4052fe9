// The viewer's window and main loop (after Dear ImGui's example_glfw_opengl3: linear set-up, the
// loop, tear-down in reverse). Input goes through GLFW callbacks chained with ImGui's, so that a
// key pressed and released within one frame (as xdotool sends them) still counts.
#pragma once

#include <chrono>
#include <cstdio>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "gl/panel.h"
#include "gl/scene_renderer.h"
#include "gl/view_compositor.h"
#include "kdtrace/scene.h"
#include "kdtrace/scene_geometry.h"
#include "live_job.h"
#include "live_schedule.h"
#include "orbit_camera.h"
#include "trace_job.h"
#include "viewer_state.h"

struct GLFWwindow;

namespace kdtrace::ui {

struct ViewerOptions {
  std::string dumpPrefix = "kdtrace-view";  ///< key p writes <prefix>-<n>.png
  std::string screenshotOnTraceDone;        ///< written whenever a trace completes
  std::string frameLog;  ///< one line per newly displayed live image: time, factor, spp
  bool showPanel = true;
  bool live = false;  ///< start with the "live" toggle on
  RenderSettings settings;
};

class ViewerApp {
 public:
  /// Needs a current GL context on `window`; installs its callbacks before ImGui chains them.
  ViewerApp(GLFWwindow* window, Scene& scene, const SceneGeometry& geometry, ViewerOptions options);
  ~ViewerApp();
  void run();

  // GLFW callbacks (public for the C trampolines).
  void onKey(int key, int action);
  void onMouseButton(int button, int action);
  void onCursor(double x, double y);
  void onScroll(double dy);
  /// Something on screen may change: the next loop iterations draw frames (three: ImGui settles
  /// hover and focus a frame or two after the input).
  void requestRedraw() { redrawFrames_ = 3; }

 private:
  void dispatch(ViewEvent event);
  void startTrace();
  void applyParamsToScene();
  void startLiveTask();
  void pollLive();
  void showLiveImage(const LiveImage& image);
  void dropLive();
  void pollTrace();
  void handleResize();
  void drawFrame();
  void drawPreview();  ///< the OpenGL view into the compositor's preview target
  void dumpWindow(const std::string& path);
  void saveShown();
  void cameraMoved();
  void applyPanel(const PanelRequests& requests);
  void fillPanelModel();

  GLFWwindow* window_;
  Scene& scene_;  ///< what the tracer reads: updated from params_ only while no trace runs
  const SceneGeometry& geometry_;
  ViewerOptions options_;
  ShadingParams params_;  ///< what the panel edits and the GL view draws
  PanelModel panel_;
  OrbitCamera orbit_;
  ViewerStateMachine machine_;
  SceneRenderer renderer_;
  ViewCompositor compositor_;
  std::unique_ptr<TraceJob> job_;
  LiveSchedule schedule_;
  std::unique_ptr<LiveJob> live_;
  std::FILE* frameLog_ = nullptr;
  bool liveShown_ = false;  ///< a whole live image is on screen (the preview is hidden)
  int redrawFrames_ = 3;    ///< live mode: frames still to draw after the last change
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::deque<double> shownAt_;      ///< seconds since start_ of the last live images displayed
  std::vector<ViewEvent> pending_;  ///< from callbacks, handled once per frame
  bool quit_ = false;
  bool dumpRequested_ = false;
  bool screenshotDue_ = false;
  int dumpCount_ = 0;
  int dragButton_ = -1;
  double lastX_ = 0.0, lastY_ = 0.0;
  float splitPixels_ = 0.0f;
};

}  // namespace kdtrace::ui
