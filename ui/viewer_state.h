// The viewer's modes and what each input does to them, kept free of GL and GLFW so that it can be
// unit-tested. The framework of the assignment this viewer follows: 'x' starts the ray tracer,
// 'y' clears its image and returns to the OpenGL view.
#pragma once

#include <string_view>

namespace kdtrace::ui {

enum class ViewState {
  Preview,  ///< the OpenGL rasteriser draws the scene
  Tracing,  ///< a ray trace of the current view is running; its finished tiles are shown
  Done,     ///< the finished ray-traced image is shown
  Closed,   ///< the window was closed; the main loop ends
};

enum class ViewEvent {
  KeyX,           ///< start a ray trace of the current view
  KeyY,           ///< cancel a trace, drop its image, return to OpenGL
  Edit,           ///< a light, material or render setting changed
  CameraMoved,    ///< orbit, pan, zoom or reset
  TraceFinished,  ///< the running trace completed (not cancelled)
  Close,          ///< Esc or the window's close button
};

/// What the application must do after an event, in this order: cancel, clear, start, quit.
struct ViewActions {
  bool cancelTrace = false;  ///< stop the running trace and wait for its thread
  bool clearImage = false;   ///< drop the ray-traced image (tiles included)
  bool startTrace = false;   ///< start a new trace of the current view and settings
  bool quit = false;         ///< leave the main loop

  bool operator==(const ViewActions&) const = default;
};

class ViewerStateMachine {
 public:
  ViewState state() const { return state_; }
  /// True while a ray-traced image (partial or complete) is what the window shows.
  bool showsTrace() const { return state_ == ViewState::Tracing || state_ == ViewState::Done; }
  ViewActions handle(ViewEvent event);

 private:
  ViewActions fromPreview(ViewEvent event);
  ViewActions fromTracing(ViewEvent event);
  ViewActions fromDone(ViewEvent event);

  ViewState state_ = ViewState::Preview;
};

std::string_view toString(ViewState state);
std::string_view toString(ViewEvent event);

}  // namespace kdtrace::ui
