// What the window shows: the OpenGL preview (drawn into an offscreen image of the window's size),
// the ray-traced image as its tiles arrive, or both side by side with a split or as a difference.
#pragma once

#include <cstdint>
#include <vector>

#include <epoxy/gl.h>

#include "gl/gl_program.h"
#include "trace_job.h"

namespace kdtrace::ui {

enum class DisplayMode { OpenGl, Trace, Split, Difference };

class ViewCompositor {
 public:
  ViewCompositor();
  ~ViewCompositor();
  ViewCompositor(const ViewCompositor&) = delete;
  ViewCompositor& operator=(const ViewCompositor&) = delete;

  /// (Re)allocates both images at the framebuffer size; a new size clears the trace image.
  void resize(int width, int height);
  /// Binds the offscreen framebuffer the preview is drawn into.
  void bindPreviewTarget() const;
  /// Puts finished tiles into the trace image (texels that no tile covered yet stay transparent,
  /// and the preview shows through them).
  void uploadTile(const FinishedTile& tile);
  void uploadWhole(const std::vector<std::uint32_t>& rgba);
  void clearTrace();
  /// Draws into the default framebuffer. splitX is in pixels from the left; gain scales the
  /// difference image.
  void present(DisplayMode mode, float splitX, float gain) const;
  /// The preview's pixels, row 0 at the top, as packed RGBA8.
  std::vector<std::uint32_t> readPreview() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release();

  GlProgram program_;
  GLuint emptyVao_ = 0;
  GLuint fbo_ = 0, previewColour_ = 0, previewDepth_ = 0, traceTexture_ = 0;
  int width_ = 0, height_ = 0;
};

/// The default framebuffer's pixels, row 0 at the top, as packed RGBA8 (alpha forced to 255).
std::vector<std::uint32_t> readWindowPixels(int width, int height);

}  // namespace kdtrace::ui
