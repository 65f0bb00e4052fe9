#include "scene/scene_json.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>

#include "kdtrace/error.h"
#include "scene/json_parts.h"
#include "scene/json_reader.h"
#include "scene/procedural_texture.h"
#include "scene/referenced_file.h"
#include "scene/scene_assembly.h"

namespace kdtrace {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using jsonscene::find;
using jsonscene::Reader;

json parseFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open file");
  try {
    return json::parse(in, nullptr, true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    // nlohmann's message carries "line L, column C" when it knows them.
    throw InputError(file.string(), std::string("malformed JSON: ") + e.what());
  } catch (const json::exception& e) {  // e.g. out_of_range.406, a number overflowing a double
    throw InputError(file.string(), std::string("bad JSON: ") + e.what());
  }
}

Camera readCamera(const Reader& r, const json& j) {
  const std::string w = "camera";
  r.keys(j, w, {"position", "look_at", "up", "fov_y", "width", "height"});
  Camera c;
  c.position = r.vec<3>(r.required(j, "position", w), w + ".position");
  c.lookAt = r.vec<3>(r.required(j, "look_at", w), w + ".look_at");
  if (const json* up = find(j, "up")) c.up = r.vec<3>(*up, w + ".up");
  c.fovY = r.number(r.required(j, "fov_y", w), w + ".fov_y");
  if (!(c.fovY > 0.0f && c.fovY < 180.0f))
    r.fail(w + ".fov_y", "must be in (0, 180) degrees, got " + std::to_string(c.fovY));
  for (auto [key, out] : {std::pair{"width", &c.width}, std::pair{"height", &c.height}}) {
    const json* v = find(j, key);
    if (!v) continue;
    *out = r.integer(*v, w + "." + key);
    if (*out <= 0 || *out > 65536)
      r.fail(w + "." + key, "must be in [1, 65536], got " + std::to_string(*out));
  }
  const glm::vec3 forward = c.lookAt - c.position;
  if (!(glm::length(forward) > 0.0f)) r.fail(w + ".look_at", "equals camera.position");
  if (!(glm::length(glm::cross(forward, c.up)) > 0.0f))
    r.fail(w + ".up", "is zero or parallel to the viewing direction");
  return c;
}

/// {"checker": {"squares": n, "colours": [rgb, rgb]}}: a procedural texture, made once per scene
/// for each distinct checker.
int readChecker(const Reader& r, Scene& scene, const json& j, const std::string& w) {
  r.keys(j, w, {"checker"});
  const json& c = r.required(j, "checker", w);
  const std::string wc = w + ".checker";
  r.keys(c, wc, {"squares", "colours"});
  int squares = 8;
  if (const json* v = find(c, "squares")) squares = r.integer(*v, wc + ".squares");
  if (squares < 1 || squares > 256) r.fail(wc + ".squares", "must be in [1, 256]");
  glm::vec3 a(0.9f), b(0.1f);
  if (const json* v = find(c, "colours")) {
    if (!v->is_array() || v->size() != 2) r.fail(wc + ".colours", "expected two colours");
    a = r.colour((*v)[0], wc + ".colours[0]");
    b = r.colour((*v)[1], wc + ".colours[1]");
  }
  Texture t = makeCheckerTexture(squares, 16, a, b);
  for (std::size_t i = 0; i < scene.textures.size(); ++i)
    if (scene.textures[i].name == t.name && scene.textures[i].texels == t.texels) return int(i);
  scene.textures.push_back(std::move(t));
  return int(scene.textures.size()) - 1;
}

/// The texture a material's `key` names by path (read as data when `linear`).
int readTextureFile(const Reader& r, Scene& scene, const json& v, const std::string& w,
                    const fs::path& folder, bool linear) {
  const std::string path = r.string(v, w);
  const fs::path file = resolveReference(r.file(), w, folder, path, Reach::Anywhere);
  try {
    return addTextureFile(scene, file, Texture::Wrap::Repeat, Texture::Wrap::Repeat, linear);
  } catch (const InputError& e) {
    r.fail(w, e.what());
  }
}

/// normal_texture (+ normal_scale), ke and emissive_texture (ke defaults to 1 with a texture).
void readMaps(const Reader& r, Scene& scene, const json& j, const std::string& w,
              const fs::path& folder, Material& m) {
  if (const json* v = find(j, "normal_texture"))
    m.normalTexture = readTextureFile(r, scene, *v, w + ".normal_texture", folder, true);
  if (const json* v = find(j, "normal_scale")) {
    if (m.normalTexture < 0) r.fail(w + ".normal_scale", "needs a normal_texture");
    m.normalScale = r.number(*v, w + ".normal_scale");
  }
  if (const json* v = find(j, "emissive_texture")) {
    m.emissiveTexture = readTextureFile(r, scene, *v, w + ".emissive_texture", folder, false);
    m.ke = glm::vec3(1.0f);
  }
  if (const json* v = find(j, "ke")) m.ke = r.colour(*v, w + ".ke");
}

/// `m` starts as the scene's defaults (transmissive_shadows at the top level).
Material readMaterial(const Reader& r, Scene& scene, const json& j, const std::string& w,
                      const fs::path& folder, Material m) {
  r.keys(j, w,
         {"ka", "kd", "ks", "shininess", "kr", "kt", "ior", "diffuse_texture", "normal_texture",
          "normal_scale", "ke", "emissive_texture", "fresnel", "transmissive_shadows"});
  if (const json* v = find(j, "fresnel")) m.fresnel = r.boolean(*v, w + ".fresnel");
  if (const json* v = find(j, "transmissive_shadows"))
    m.transmissiveShadows = r.boolean(*v, w + ".transmissive_shadows");
  if (const json* v = find(j, "ka")) m.ka = r.colour(*v, w + ".ka");
  if (const json* v = find(j, "kd")) m.kd = r.colour(*v, w + ".kd");
  if (const json* v = find(j, "ks")) m.ks = r.colour(*v, w + ".ks");
  if (const json* v = find(j, "kr")) m.kr = r.colour(*v, w + ".kr", 0.0f, 1.0f);
  if (const json* v = find(j, "kt")) m.kt = r.colour(*v, w + ".kt", 0.0f, 1.0f);
  if (const json* v = find(j, "shininess")) {
    m.shininess = r.number(*v, w + ".shininess");
    if (m.shininess < 0.0f) r.fail(w + ".shininess", "must not be negative");
  }
  if (const json* v = find(j, "ior")) {
    m.ior = r.number(*v, w + ".ior");
    if (!(m.ior > 0.0f)) r.fail(w + ".ior", "must be positive");
  }
  if (const json* v = find(j, "diffuse_texture"); v && v->is_object()) {
    m.diffuseTexture = readChecker(r, scene, *v, w + ".diffuse_texture");
  } else if (v) {
    m.diffuseTexture = readTextureFile(r, scene, *v, w + ".diffuse_texture", folder, false);
  }
  readMaps(r, scene, j, w, folder, m);
  return m;
}

void readMaterials(const Reader& r, Scene& scene, const json& j, const fs::path& folder,
                   std::map<std::string, int>& names) {
  if (!j.is_object()) r.fail("materials", "expected an object of named materials");
  names["default"] = 0;
  const Material defaults = scene.materials[0];
  for (const auto& [name, value] : j.items()) {
    Material m = readMaterial(r, scene, value, "materials." + name, folder, defaults);
    m.name = name;
    if (name == "default") {
      scene.materials[0] = m;
    } else {
      names[name] = int(scene.materials.size());
      scene.materials.push_back(std::move(m));
    }
  }
}

}  // namespace

Scene loadJsonScene(const fs::path& file, const LoadOptions& options) {
  const json root = parseFile(file);
  const Reader r(file.string());
  r.keys(root, "scene",
         {"camera", "ambient", "background", "sky", "lights", "materials", "objects", "render",
          "transmissive_shadows"});
  const fs::path folder = file.parent_path();
  Scene scene;
  scene.source = file;

  if (const json* a = find(root, "ambient")) scene.ambient = r.colour(*a, "ambient");
  if (const json* b = find(root, "background")) scene.background = r.colour(*b, "background");
  if (const json* t = find(root, "transmissive_shadows"))
    scene.materials[0].transmissiveShadows = r.boolean(*t, "transmissive_shadows");
  if (const json* sky = find(root, "sky")) scene.sky = jsonscene::readSky(r, *sky, folder);
  if (const json* hints = find(root, "render"))
    scene.render = jsonscene::readRenderHints(r, *hints);
  if (const json* lights = find(root, "lights")) {
    if (!lights->is_array()) r.fail("lights", "expected an array");
    for (std::size_t i = 0; i < lights->size(); ++i)
      scene.lights.push_back(
          jsonscene::readLight(r, (*lights)[i], "lights[" + std::to_string(i) + "]"));
  }
  std::map<std::string, int> materials{{"default", 0}};
  if (const json* m = find(root, "materials")) readMaterials(r, scene, *m, folder, materials);
  jsonscene::readObjects(r, scene, r.required(root, "objects", "scene"), materials, folder,
                         options);
  // Without a camera the scene is framed, as an OBJ or glTF file without one would be.
  const json* camera = find(root, "camera");
  scene.camera = camera ? readCamera(r, *camera) : framingCamera(scene);
  return scene;
}

}  // namespace kdtrace
