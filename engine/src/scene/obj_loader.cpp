#include "scene/obj_loader.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "kdtrace/error.h"
#include "scene/referenced_file.h"
#include "scene/scene_assembly.h"

namespace kdtrace {
namespace {

namespace fs = std::filesystem;

/// An OBJ may only name MTL files inside its folder, and only regular ones (tinyobjloader would
/// open any path, and block on a FIFO); a missing one is an error, not a silently grey model.
void checkMtllib(const fs::path& file, std::istringstream& words, std::size_t lineNo) {
  std::string name;
  while (words >> name)
    resolveReference(file.string(), "line " + std::to_string(lineNo) + ": mtllib",
                     file.parent_path(), name, Reach::InsideFolder);
}

/// tinyobjloader reads "nan", "inf" and garbage as 0 without a word, so vertex lines are checked
/// here first: every coordinate must parse completely as a finite number. mtllib lines are checked
/// by checkMtllib.
void checkLines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open file");
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    std::istringstream words(line);
    std::string tag, word;
    words >> tag;
    if (tag == "mtllib") checkMtllib(file, words, lineNo);
    if (tag != "v" && tag != "vn" && tag != "vt") continue;
    int count = 0;
    while (words >> word) {
      if (word[0] == '#') break;
      float value = 0.0f;
      const char* end = word.data() + word.size();
      const auto [ptr, ec] = std::from_chars(word.data() + (word[0] == '+'), end, value);
      if (ec != std::errc() || ptr != end || !std::isfinite(value))
        throw InputError(file.string(), "line " + std::to_string(lineNo) + ": `" + tag +
                                            "` has a coordinate that is not a finite number: \"" +
                                            word + "\"");
      ++count;
    }
    if (count < (tag == "vt" ? 1 : 3))
      throw InputError(file.string(), "line " + std::to_string(lineNo) + ": `" + tag +
                                          "` has too few coordinates");
  }
}

/// tinyobjloader ends each message with a newline: a refusal is one line.
std::string oneLine(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ';');
  return text;
}

glm::vec3 rgb(const tinyobj::real_t c[3]) {
  return {float(c[0]), float(c[1]), float(c[2])};
}

/// MTL's Phong terms map one to one; d/Tr (dissolve) < 1 becomes grey transmission, and the
/// illumination models with ray-traced reflection (3, 5, 7) mirror with weight Ks.
Material toMaterial(Scene& scene, const tinyobj::material_t& m, const fs::path& folder,
                    const std::string& where) {
  Material out;
  out.name = m.name;
  out.ka = rgb(m.ambient);
  out.kd = rgb(m.diffuse);
  out.ks = rgb(m.specular);
  out.shininess = std::max(0.0f, float(m.shininess));
  if (m.ior > 0.0f) out.ior = float(m.ior);
  if (m.dissolve < 1.0f) out.kt = glm::vec3(1.0f - std::clamp(float(m.dissolve), 0.0f, 1.0f));
  if (m.illum == 3 || m.illum == 5 || m.illum == 7) out.kr = out.ks;
  if (!m.diffuse_texname.empty()) {
    // MTL files written on Windows separate folders with a backslash (".\\wall.jpg").
    std::string name = m.diffuse_texname;
    std::replace(name.begin(), name.end(), '\\', '/');
    const fs::path texture = resolveReference(where, "material \"" + m.name + "\" map_Kd", folder,
                                              name, Reach::InsideFolder);
    try {
      out.diffuseTexture = addTextureFile(scene, texture);
    } catch (const InputError& e) {
      throw InputError(where, "material \"" + m.name + "\" map_Kd: " + e.what());
    }
  }
  return out;
}

struct CornerKey {
  int v, t, n;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  std::size_t operator()(const CornerKey& k) const {
    return (std::size_t(unsigned(k.v)) * 73856093u) ^ (std::size_t(unsigned(k.t)) * 19349663u) ^
           (std::size_t(unsigned(k.n)) * 83492791u);
  }
};

/// Builds one Mesh from consecutive faces, sharing a vertex wherever a v/vt/vn triple repeats.
class MeshBuilder {
 public:
  MeshBuilder(const tinyobj::attrib_t& attrib, std::string file)
      : a_(attrib), file_(std::move(file)) {}

  void begin(const std::string& name, int material) {
    mesh_ = Mesh{};
    mesh_.name = name;
    mesh_.material = material;
    corners_.clear();
    allUv_ = allNormal_ = true;
  }

  unsigned corner(const tinyobj::index_t& idx, std::size_t face) {
    check(idx.vertex_index, a_.vertices.size() / 3, "vertex", face, false);
    check(idx.texcoord_index, a_.texcoords.size() / 2, "texture", face, true);
    check(idx.normal_index, a_.normals.size() / 3, "normal", face, true);
    const CornerKey key{idx.vertex_index, idx.texcoord_index, idx.normal_index};
    const auto [it, fresh] = corners_.try_emplace(key, unsigned(mesh_.positions.size()));
    if (!fresh) return it->second;
    const auto& v = a_.vertices;
    mesh_.positions.push_back({v[3 * key.v], v[3 * key.v + 1], v[3 * key.v + 2]});
    allUv_ = allUv_ && key.t >= 0;
    allNormal_ = allNormal_ && key.n >= 0;
    const auto& t = a_.texcoords;
    mesh_.uvs.push_back(key.t >= 0 ? glm::vec2(t[2 * key.t], t[2 * key.t + 1]) : glm::vec2(0.0f));
    const auto& n = a_.normals;
    mesh_.normals.push_back(key.n >= 0 ? glm::vec3(n[3 * key.n], n[3 * key.n + 1], n[3 * key.n + 2])
                                       : glm::vec3(0.0f));
    return it->second;
  }

  void triangle(unsigned a, unsigned b, unsigned c) { mesh_.triangles.push_back({a, b, c}); }
  bool empty() const { return mesh_.triangles.empty(); }

  /// The finished mesh; attributes that some corner lacked are dropped (normals then get computed).
  Mesh take() {
    if (!allUv_) mesh_.uvs.clear();
    if (!allNormal_) mesh_.normals.clear();
    return std::move(mesh_);
  }

 private:
  void check(int index, std::size_t count, const char* what, std::size_t face,
             bool optional) const {
    if ((optional && index == -1) || (index >= 0 && std::size_t(index) < count)) return;
    throw InputError(file_, "face " + std::to_string(face + 1) + ": " + what + " index " +
                                std::to_string(index + 1) + " out of range (" +
                                std::to_string(count) + " defined)");
  }

  const tinyobj::attrib_t& a_;
  std::string file_;
  Mesh mesh_;
  std::unordered_map<CornerKey, unsigned, CornerHash> corners_;
  bool allUv_ = true, allNormal_ = true;
};

}  // namespace

void appendObj(Scene& scene, const fs::path& file, const MeshImport& import) {
  requireRegularFile(file);
  checkLines(file);
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // fan-triangulated below, so that ids follow the faces
  config.vertex_color = false;
  config.mtl_search_path = file.parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file.string(), config))
    throw InputError(file.string(), "cannot parse OBJ: " + oneLine(reader.Error()));

  std::vector<int> materialIndex;
  if (import.materialOverride < 0)
    for (const tinyobj::material_t& m : reader.GetMaterials()) {
      materialIndex.push_back(int(scene.materials.size()));
      scene.materials.push_back(toMaterial(scene, m, file.parent_path(), file.string()));
    }
  const auto sceneMaterial = [&](int id) {
    if (import.materialOverride >= 0) return import.materialOverride;
    return id >= 0 && std::size_t(id) < materialIndex.size() ? materialIndex[id] : 0;
  };

  MeshBuilder builder(reader.GetAttrib(), file.string());
  const auto flush = [&] {
    if (builder.empty()) return;
    Mesh mesh = builder.take();
    transformMesh(mesh, import.transform, file.string());
    finishMesh(mesh, import.load, scene.loadStats, file.string());
    scene.meshes.push_back(std::move(mesh));
  };
  std::size_t face = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const tinyobj::mesh_t& m = shape.mesh;
    int current = -2;  // no run open yet
    std::size_t offset = 0;
    for (std::size_t f = 0; f < m.num_face_vertices.size(); ++f, ++face) {
      const int material = sceneMaterial(m.material_ids[f]);
      if (material != current) {
        flush();
        builder.begin(shape.name, material);
        current = material;
      }
      const std::size_t n = m.num_face_vertices[f];
      std::vector<unsigned> corners;
      for (std::size_t k = 0; k < n; ++k)
        corners.push_back(builder.corner(m.indices[offset + k], face));
      for (std::size_t k = 1; k + 1 < n; ++k)
        builder.triangle(corners[0], corners[k], corners[k + 1]);
      offset += n;
    }
    flush();
  }
}

Scene loadObjScene(const fs::path& file, const LoadOptions& options) {
  Scene scene;
  scene.source = file;
  MeshImport import;
  import.load = options;
  appendObj(scene, file, import);
  scene.camera = framingCamera(scene);
  scene.lights.push_back(defaultLight(scene.camera));
  return scene;
}

}  // namespace kdtrace
