// The ImGui side panel: it edits lights, materials and render settings in place and reports what
// the user asked for; the application decides what each request means in the current state.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gl/scene_renderer.h"
#include "gl/view_compositor.h"
#include "kdtrace/render.h"
#include "trace_job.h"
#include "viewer_state.h"

namespace kdtrace::ui {

/// The figures of the last finished render.
struct RenderStats {
  int width = 0, height = 0;
  RayCounts rays;
  double seconds = 0.0;
};

/// Live mode's figures, from the images displayed last.
struct LiveStats {
  double frameMs = 0.0;  ///< tracing time of the image shown
  double fps = 0.0;      ///< new ray-traced images displayed per second, over the last ones
  int divisor = 1;       ///< resolution factor 1/divisor per side
  int spp = 0;           ///< samples per pixel accumulated in the image shown
  double mraysPerSecond = 0.0;
  std::string phase;
};

/// Everything the panel shows or edits.
struct PanelModel {
  ShadingParams* params = nullptr;
  RenderSettings* settings = nullptr;
  std::vector<int> originalTextures;  ///< per material, the texture it had at load (-1: none)
  int selectedMaterial = 0;
  DisplayMode compare = DisplayMode::OpenGl;  ///< OpenGl here means: no compare mode
  float split = 0.5f;                         ///< fraction of the window width
  float differenceGain = 8.0f;
  std::string savePath = "kdtrace-view.png";
  std::string message;  ///< last save result or error
  // Shown only:
  std::string sceneName, accelerator;
  std::size_t triangles = 0;        ///< drawn: each instance's copy counts
  std::size_t storedTriangles = 0;  ///< each mesh once
  std::size_t instances = 0;
  double buildSeconds = 0.0;
  ViewState state = ViewState::Preview;
  std::optional<TraceProgress> progress;
  std::optional<RenderStats> lastRender;
  std::optional<LiveStats> live;
  bool liveMode = false;  ///< edited: the "live" toggle
};

struct PanelRequests {
  bool edited = false;  ///< shading or render settings changed
  bool trace = false, back = false, resetCamera = false, save = false;
  bool liveToggled = false;
};

PanelRequests drawPanel(PanelModel& model);

}  // namespace kdtrace::ui
