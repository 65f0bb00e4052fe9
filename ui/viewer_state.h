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
  Live,     ///< live mode: the view stays ray traced while it changes (live_schedule.h)
  Closed,   ///< the window was closed; the main loop ends
};

enum class ViewEvent {
  KeyX,           ///< start a ray trace of the current view
  KeyY,           ///< cancel a trace, drop its image, return to OpenGL
  Edit,           ///< a light, material or render setting changed
  CameraMoved,    ///< orbit, pan, zoom or reset
  TraceFinished,  ///< the running trace completed (not cancelled)
  Close,          ///< Esc or the window's close button
  LiveOn,         ///< the panel's "live" toggle turned on: x enters live mode
  LiveOff,        ///< turned off: x traces once, as without live mode
};

/// What the application must do after an event, in this order: cancel, clear, start, quit.
struct ViewActions {
  bool cancelTrace = false;  ///< stop the running trace and wait for its thread
  bool clearImage = false;   ///< drop the ray-traced image (tiles included)
  bool startTrace = false;   ///< start a new trace of the current view and settings
  bool quit = false;         ///< leave the main loop
  /// Live mode: the view changed; trace low-resolution frames of it (a refinement in flight is
  /// cancelled, a frame in flight finishes first: live_schedule.h).
  bool liveMoved = false;

  bool operator==(const ViewActions&) const = default;
};

class ViewerStateMachine {
 public:
  ViewState state() const { return state_; }
  /// True while a ray-traced image (partial or complete) is what the window shows.
  bool showsTrace() const {
    return state_ == ViewState::Tracing || state_ == ViewState::Done || state_ == ViewState::Live;
  }
  /// Whether x enters live mode (startTrace then means: start live mode's schedule).
  bool live() const { return live_; }
  ViewActions handle(ViewEvent event);

 private:
  ViewActions fromPreview(ViewEvent event);
  ViewActions fromTracing(ViewEvent event);
  ViewActions fromDone(ViewEvent event);
  ViewActions fromLive(ViewEvent event);

  ViewState state_ = ViewState::Preview;
  bool live_ = false;
};

std::string_view toString(ViewState state);
std::string_view toString(ViewEvent event);

}  // namespace kdtrace::ui
