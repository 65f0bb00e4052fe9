#include "gl/panel.h"

#include <algorithm>
#include <cstdio>
#include <thread>

#include <imgui.h>

namespace kdtrace::ui {
namespace {

constexpr ImGuiColorEditFlags kColourFlags = ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR;

bool colour(const char* label, glm::vec3& c) {
  return ImGui::ColorEdit3(label, &c.x, kColourFlags);
}

void drawStatus(PanelModel& m, PanelRequests& r) {
  ImGui::Text("%s: %zu triangles%s", m.sceneName.c_str(), m.triangles,
              m.instances > 0 ? " drawn" : "");
  // Only scenes with instances get the second line: the layout below stays where
  // scripts/viewer-e2e.sh clicks on a scene without.
  if (m.instances > 0)
    ImGui::Text("%zu instances, %zu triangles stored", m.instances, m.storedTriangles);
  ImGui::Text("accelerator: %s (built in %.3f s)", m.accelerator.c_str(), m.buildSeconds);
  ImGui::Text("mode: %s", std::string(toString(m.state)).c_str());
  r.trace = ImGui::Button("Ray trace (x)");
  ImGui::SameLine();
  r.back = ImGui::Button("OpenGL (y)");
  ImGui::SameLine();
  r.resetCamera = ImGui::Button("Reset camera (r)");
  if (m.live) {
    const LiveStats& l = *m.live;
    ImGui::Text("live %s: %.1f ms/frame, %.1f fps, resolution 1/%d, %d spp, %.2f Mrays/s",
                l.phase.c_str(), l.frameMs, l.fps, l.divisor, l.spp, l.mraysPerSecond);
  }
  if (m.progress) {
    const TraceProgress& p = *m.progress;
    const float fraction = p.tilesTotal > 0 ? float(p.tilesDone) / float(p.tilesTotal) : 0.0f;
    char text[64];
    std::snprintf(text, sizeof text, "%d / %d tiles", p.tilesDone, p.tilesTotal);
    ImGui::ProgressBar(fraction, ImVec2(-1, 0), text);
    const double eta = p.etaSeconds();
    ImGui::Text("%.2f Mrays/s, %.1f s, ETA %s", p.mraysPerSecond(), p.seconds,
                eta < 0 ? "?" : (std::to_string(int(eta + 0.5)) + " s").c_str());
  }
  if (m.lastRender) {
    const RenderStats& s = *m.lastRender;
    ImGui::Text("last render: %dx%d in %.3f s, %.2f Mrays/s", s.width, s.height, s.seconds,
                s.seconds > 0 ? double(s.rays.total()) / s.seconds * 1e-6 : 0.0);
    ImGui::Text("rays: %llu primary, %llu shadow,", static_cast<unsigned long long>(s.rays.primary),
                static_cast<unsigned long long>(s.rays.shadow));
    ImGui::Text("      %llu reflection, %llu refraction",
                static_cast<unsigned long long>(s.rays.reflection),
                static_cast<unsigned long long>(s.rays.refraction));
  }
}

bool drawRenderSettings(RenderSettings& s) {
  bool edited = false;
  if (!ImGui::CollapsingHeader("Ray tracer", ImGuiTreeNodeFlags_DefaultOpen)) return false;
  edited |= ImGui::SliderInt("recursion depth", &s.maxDepth, 0, 16);
  int aa = int(s.aa);
  if (ImGui::Combo("AA pattern", &aa, "grid\0jitter\0random\0sobol\0adaptive\0")) {
    s.aa = AaPattern(aa);
    edited = true;
  }
  if (s.aa == AaPattern::Adaptive)
    edited |= ImGui::SliderFloat("adaptive threshold", &s.aaThreshold, 0.0f, 1.0f, "%.3f");
  edited |= ImGui::SliderInt("samples / pixel", &s.spp, 1, 64);
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  edited |= ImGui::SliderInt("threads (0: all)", &s.threads, 0, cores);
  s.spp = std::max(s.spp, 1);
  s.maxDepth = std::max(s.maxDepth, 0);
  s.threads = std::clamp(s.threads, 0, cores);
  s.aaThreshold = std::clamp(s.aaThreshold, 0.0f, 1.0f);
  return edited;
}

bool drawLight(Light& l) {
  bool edited = false;
  int type = int(l.type);
  if (ImGui::Combo("type", &type, "point\0directional\0spot\0")) {
    l.type = Light::Type(type);
    edited = true;
  }
  if (l.type != Light::Type::Directional) {
    edited |= ImGui::DragFloat3("position", &l.position.x, 0.05f);
    edited |= ImGui::Checkbox("inverse-square falloff", &l.inverseSquare);
  }
  if (l.type != Light::Type::Point) {
    edited |= ImGui::DragFloat3("direction", &l.direction.x, 0.01f);
    if (!(glm::length(l.direction) > 0.0f)) l.direction = {0.0f, -1.0f, 0.0f};
  }
  if (l.type == Light::Type::Spot) {
    // Degrees from the axis, kept to 0 <= inner <= outer <= 90 as the loader demands.
    edited |= ImGui::SliderFloat("inner angle", &l.innerAngle, 0.0f, 90.0f, "%.1f deg");
    edited |= ImGui::SliderFloat("outer angle", &l.outerAngle, 0.0f, 90.0f, "%.1f deg");
    l.innerAngle = std::clamp(l.innerAngle, 0.0f, 90.0f);
    l.outerAngle = std::clamp(l.outerAngle, l.innerAngle, 90.0f);
  }
  // Intensity is shown as a colour (its largest channel 1) times a scalar.
  float scale = std::max({l.intensity.r, l.intensity.g, l.intensity.b});
  glm::vec3 tint = scale > 0.0f ? l.intensity / scale : glm::vec3(1.0f);
  const bool tinted = ImGui::ColorEdit3("colour", &tint.x, ImGuiColorEditFlags_Float);
  const bool scaled = ImGui::DragFloat("intensity", &scale, 0.01f, 0.0f, 1e6f);
  if (tinted || scaled) {
    l.intensity = tint * std::max(scale, 0.0f);
    edited = true;
  }
  return edited;
}

bool drawLights(ShadingParams& p) {
  bool edited = false;
  if (!ImGui::CollapsingHeader("Lights")) return false;
  edited |= colour("ambient", p.ambient);
  for (std::size_t i = 0; i < p.lights.size(); ++i) {
    ImGui::PushID(int(i));
    const bool open = ImGui::TreeNodeEx("light", 0, "light %zu", i);
    ImGui::SameLine();
    const bool remove = ImGui::SmallButton("remove");
    if (open) {
      edited |= drawLight(p.lights[i]);
      ImGui::TreePop();
    }
    ImGui::PopID();
    if (remove) {
      p.lights.erase(p.lights.begin() + std::ptrdiff_t(i));
      edited = true;
      break;
    }
  }
  if (ImGui::Button("add light")) {
    Light l;
    l.position = {2.0f, 4.0f, 3.0f};
    p.lights.push_back(l);
    edited = true;
  }
  return edited;
}

bool drawMaterials(PanelModel& m) {
  ShadingParams& p = *m.params;
  if (!ImGui::CollapsingHeader("Materials") || p.materials.empty()) return false;
  m.selectedMaterial = std::clamp(m.selectedMaterial, 0, int(p.materials.size()) - 1);
  if (ImGui::BeginCombo("material", p.materials[std::size_t(m.selectedMaterial)].name.c_str())) {
    for (std::size_t i = 0; i < p.materials.size(); ++i) {
      ImGui::PushID(int(i));
      if (ImGui::Selectable(p.materials[i].name.c_str(), int(i) == m.selectedMaterial))
        m.selectedMaterial = int(i);
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  Material& mat = p.materials[std::size_t(m.selectedMaterial)];
  bool edited = colour("ka", mat.ka) | colour("kd", mat.kd) | colour("ks", mat.ks);
  edited |= ImGui::DragFloat("shininess", &mat.shininess, 0.5f, 0.0f, 10000.0f);
  edited |= colour("kr", mat.kr) | colour("kt", mat.kt);
  edited |= ImGui::DragFloat("ior", &mat.ior, 0.005f, 0.05f, 5.0f);
  edited |= colour("ke (emission)", mat.ke);
  // Scale 0 flattens the map (the normal as without it); negative values invert the bumps.
  if (mat.normalTexture >= 0)
    edited |= ImGui::DragFloat("normal map scale", &mat.normalScale, 0.01f, -4.0f, 4.0f);
  mat.ke = glm::max(mat.ke, 0.0f);
  // Traced only: the preview has no reflections, refractions or shadows.
  edited |= ImGui::Checkbox("Fresnel (traced)", &mat.fresnel);
  ImGui::SameLine();
  edited |= ImGui::Checkbox("light through (traced)", &mat.transmissiveShadows);
  mat.shininess = std::max(mat.shininess, 0.0f);
  mat.ior = std::max(mat.ior, 0.05f);
  mat.kr = glm::clamp(mat.kr, 0.0f, 1.0f);
  mat.kt = glm::clamp(mat.kt, 0.0f, 1.0f);
  const int original = m.originalTextures[std::size_t(m.selectedMaterial)];
  if (original >= 0) {
    bool on = mat.diffuseTexture >= 0;
    if (ImGui::Checkbox("diffuse texture", &on)) {
      mat.diffuseTexture = on ? original : -1;
      edited = true;
    }
  }
  return edited;
}

void drawCompareAndSave(PanelModel& m, PanelRequests& r) {
  if (ImGui::CollapsingHeader("Compare", ImGuiTreeNodeFlags_DefaultOpen)) {
    int mode = m.compare == DisplayMode::Split ? 1 : (m.compare == DisplayMode::Difference ? 2 : 0);
    ImGui::RadioButton("off", &mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("split", &mode, 1);
    ImGui::SameLine();
    ImGui::RadioButton("difference (c)", &mode, 2);
    m.compare = mode == 1 ? DisplayMode::Split
                          : (mode == 2 ? DisplayMode::Difference : DisplayMode::OpenGl);
    ImGui::SliderFloat("split", &m.split, 0.0f, 1.0f);
    ImGui::SliderFloat("difference gain", &m.differenceGain, 1.0f, 64.0f, "%.0f");
  }
  if (ImGui::CollapsingHeader("Save", ImGuiTreeNodeFlags_DefaultOpen)) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, "%s", m.savePath.c_str());
    if (ImGui::InputText("file (.png/.exr)", buffer, sizeof buffer)) m.savePath = buffer;
    r.save = ImGui::Button("save shown image");
    if (!m.message.empty()) ImGui::TextWrapped("%s", m.message.c_str());
  }
}

}  // namespace

PanelRequests drawPanel(PanelModel& m) {
  PanelRequests r;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  // Fits its contents, but never taller than the window (it scrolls then).
  const float maxHeight = std::max(ImGui::GetIO().DisplaySize.y - 16.0f, 100.0f);
  ImGui::SetNextWindowSizeConstraints(ImVec2(420, 0), ImVec2(420, maxHeight));
  ImGui::Begin("kdtrace", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushItemWidth(-150.0f);  // room for the labels
  drawStatus(m, r);
  r.edited |= drawRenderSettings(*m.settings);
  // Below the sliders, so that the panel's fixed layout above them stays (scripts/viewer-e2e.sh).
  r.liveToggled = ImGui::Checkbox("live: stay ray traced while the view changes", &m.liveMode);
  r.edited |= drawLights(*m.params);
  r.edited |= drawMaterials(m);
  drawCompareAndSave(m, r);
  ImGui::PopItemWidth();
  ImGui::End();
  return r;
}

}  // namespace kdtrace::ui
