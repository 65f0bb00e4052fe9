#include "viewer_state.h"

namespace kdtrace::ui {

ViewActions ViewerStateMachine::handle(ViewEvent event) {
  switch (state_) {
    case ViewState::Preview:
      return fromPreview(event);
    case ViewState::Tracing:
      return fromTracing(event);
    case ViewState::Done:
      return fromDone(event);
    case ViewState::Closed:
      break;
  }
  return {};  // closed is final: nothing may restart a trace while the window shuts down
}

ViewActions ViewerStateMachine::fromPreview(ViewEvent event) {
  switch (event) {
    case ViewEvent::KeyX:
      state_ = ViewState::Tracing;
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
  }
  return {};
}

std::string_view toString(ViewState state) {
  switch (state) {
    case ViewState::Preview:
      return "Preview";
    case ViewState::Tracing:
      return "Tracing";
    case ViewState::Done:
      return "Done";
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
  }
  return "?";
}

}  // namespace kdtrace::ui
