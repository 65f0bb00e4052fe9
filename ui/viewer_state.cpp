#include "viewer_state.h"

namespace kdtrace::ui {

ViewActions ViewerStateMachine::handle(ViewEvent event) {
  if (state_ != ViewState::Closed && (event == ViewEvent::LiveOn || event == ViewEvent::LiveOff)) {
    const bool was = live_;
    live_ = event == ViewEvent::LiveOn;
    if (was == live_ || state_ == ViewState::Preview) return {};
    if (live_) {  // a trace or its image is shown: it becomes live at once
      const bool tracing = state_ == ViewState::Tracing;
      state_ = ViewState::Live;
      return {.cancelTrace = tracing, .startTrace = true};
    }
    if (state_ != ViewState::Live) return {};
    state_ = ViewState::Tracing;  // off: one trace of the view, as without live mode
    return {.cancelTrace = true, .clearImage = true, .startTrace = true};
  }
  switch (state_) {
    case ViewState::Preview:
      return fromPreview(event);
    case ViewState::Tracing:
      return fromTracing(event);
    case ViewState::Done:
      return fromDone(event);
    case ViewState::Live:
      return fromLive(event);
    case ViewState::Closed:
      break;
  }
  return {};  // closed is final: nothing may restart a trace while the window shuts down
}

ViewActions ViewerStateMachine::fromPreview(ViewEvent event) {
  switch (event) {
    case ViewEvent::KeyX:
      state_ = live_ ? ViewState::Live : ViewState::Tracing;
      return {.startTrace = true};
    case ViewEvent::Close:
      state_ = ViewState::Closed;
      return {.quit = true};
    default:
      // Edits and camera moves show at once in the GL view; a late TraceFinished belongs to a
      // trace that was already cancelled.
      return {};
  }
}

ViewActions ViewerStateMachine::fromTracing(ViewEvent event) {
  switch (event) {
    case ViewEvent::KeyX:
      return {};  // already tracing this very view
    case ViewEvent::KeyY:
    case ViewEvent::CameraMoved:
      state_ = ViewState::Preview;
      return {.cancelTrace = true, .clearImage = true};
    case ViewEvent::Edit:
      // Stay in ray-trace mode: the image restarts from scratch with the new parameters.
      return {.cancelTrace = true, .clearImage = true, .startTrace = true};
    case ViewEvent::TraceFinished:
      state_ = ViewState::Done;
      return {};
    case ViewEvent::Close:
      state_ = ViewState::Closed;
      return {.cancelTrace = true, .quit = true};
    case ViewEvent::LiveOn:
    case ViewEvent::LiveOff:
      break;  // handled before the state's switch
  }
  return {};
}

ViewActions ViewerStateMachine::fromDone(ViewEvent event) {
  switch (event) {
    case ViewEvent::KeyX:
    case ViewEvent::Edit:
      state_ = ViewState::Tracing;
      return {.clearImage = true, .startTrace = true};
    case ViewEvent::KeyY:
    case ViewEvent::CameraMoved:
      state_ = ViewState::Preview;
      return {.clearImage = true};
    case ViewEvent::TraceFinished:
      return {};
    case ViewEvent::Close:
      state_ = ViewState::Closed;
      return {.quit = true};
    case ViewEvent::LiveOn:
    case ViewEvent::LiveOff:
      break;  // handled before the state's switch
  }
  return {};
}

ViewActions ViewerStateMachine::fromLive(ViewEvent event) {
  switch (event) {
    case ViewEvent::KeyX:
      return {.cancelTrace = true, .startTrace = true};  // refine the view again from scratch
    case ViewEvent::KeyY:
      state_ = ViewState::Preview;
      return {.cancelTrace = true, .clearImage = true};
    case ViewEvent::Edit:
    case ViewEvent::CameraMoved:
      return {.liveMoved = true};  // the last image stays until the next frame replaces it
    case ViewEvent::Close:
      state_ = ViewState::Closed;
      return {.cancelTrace = true, .quit = true};
    default:
      return {};  // passes and frames are live mode's own business (live_schedule.h)
  }
}

std::string_view toString(ViewState state) {
  switch (state) {
    case ViewState::Preview:
      return "Preview";
    case ViewState::Tracing:
      return "Tracing";
    case ViewState::Done:
      return "Done";
    case ViewState::Live:
      return "Live";
    case ViewState::Closed:
      return "Closed";
  }
  return "?";
}

std::string_view toString(ViewEvent event) {
  switch (event) {
    case ViewEvent::KeyX:
      return "KeyX";
    case ViewEvent::KeyY:
      return "KeyY";
    case ViewEvent::Edit:
      return "Edit";
    case ViewEvent::CameraMoved:
      return "CameraMoved";
    case ViewEvent::TraceFinished:
      return "TraceFinished";
    case ViewEvent::Close:
      return "Close";
    case ViewEvent::LiveOn:
      return "LiveOn";
    case ViewEvent::LiveOff:
      return "LiveOff";
  }
  return "?";
}

}  // namespace kdtrace::ui
