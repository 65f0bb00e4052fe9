// An OpenGL 3.3 core context for the GL tests and measurements: a hidden GLFW window (under Xvfb,
// Mesa's llvmpipe), and the viewer's own preview path (SceneRenderer into ViewCompositor's
// offscreen image) to draw a scene with.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gl/gpu_mesh.h"
#include "kdtrace/scene.h"

namespace kdtrace::ui {

/// Makes the context current on first use and keeps it until exit. False, with the reason in
/// `why`, where none can be made (no display).
bool haveGlContext(std::string& why);

/// GL_RENDERER of the current context.
std::string glRendererName();

/// The preview of `scene` from its camera at the camera's size, as the viewer draws it (lights
/// and materials as loaded): packed RGBA8, row 0 at the top.
std::vector<std::uint32_t> renderPreview(const Scene& scene, CopyDraw mode = CopyDraw::Instanced);

}  // namespace kdtrace::ui
