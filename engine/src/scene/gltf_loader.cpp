#include "scene/gltf_loader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "kdtrace/error.h"
#include "kdtrace/image_io.h"
#include "scene/gltf_accessor.h"
#include "scene/gltf_convert.h"
#include "scene/gltf_file_guard.h"
#include "scene/gltf_instances.h"
#include "scene/gltf_validate.h"
#include "scene/mesh_file.h"
#include "scene/referenced_file.h"
#include "scene/scene_assembly.h"

namespace kdtrace {
namespace {

namespace fs = std::filesystem;

/// Quiet: tinygltf also looks for each file under ".", which the guard would refuse; the file's
/// own folder has been checked by validateGltf already.
bool fileExists(const std::string& path, void* guard) {
  return static_cast<GltfFileGuard*>(guard)->problem(path).empty() && fs::is_regular_file(path);
}

std::string expandFilePath(const std::string& path, void*) {
  return path;  // no `~` or environment expansion
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
  GltfFileGuard& guard = *static_cast<GltfFileGuard*>(user);
  if (guard.read(path, *out)) return true;
  if (err) *err += guard.refusal() + "\n";
  return false;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
  if (err) *err += "writing is not allowed\n";
  return false;
}

/// Nothing is decoded while the file loads: external images are read by readTexture from their
/// files, and embedded ones (data URIs, bufferViews) keep their encoded bytes (marked by bits = 0)
/// until a material uses them, since a PBR file's normal/occlusion/metal maps are never shown.
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (!image->uri.empty()) return true;
  image->image.assign(bytes, bytes + size);
  image->width = image->height = image->component = image->bits = 0;
  return true;
}

/// Decodes an embedded image kept by keepEncodedImage through tinygltf's own stb_image loader.
tinygltf::Image decodeImage(const tinygltf::Image& encoded, int index, const std::string& where) {
  // 2^28 texels (16384²) is already 3 GiB of linear RGB.
  if (encodedImagePixels(encoded.image) > (std::uint64_t(1) << 28))
    throw InputError(where, "images[" + std::to_string(index) + "] is larger than 2^28 pixels");
  tinygltf::Image image = encoded;
  std::string err, warn;
  const std::vector<unsigned char> bytes = encoded.image;
  if (bytes.empty() || bytes.size() > std::size_t(std::numeric_limits<int>::max()) ||
      !tinygltf::LoadImageData(&image, index, &err, &warn, 0, 0, bytes.data(), int(bytes.size()),
                               nullptr))
    throw InputError(where, "images[" + std::to_string(index) + "] cannot be decoded: " + err);
  return image;
}

tinygltf::Model loadModel(const fs::path& file, bool binary, std::vector<std::string>& warnings) {
  validateGltf(file, binary, warnings);
  const fs::path absolute = fs::absolute(file).lexically_normal();
  GltfFileGuard guard(absolute.parent_path());
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &guard});
  loader.SetImageLoader(&keepEncodedImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, absolute.string())
                         : loader.LoadASCIIFromFile(&model, &err, &warn, absolute.string());
  if (!guard.refusal().empty()) throw InputError(file.string(), guard.refusal());
  if (!ok) {
    // tinygltf ends each message with a newline: a refusal is one line.
    std::string why = err.empty() ? warn : err;
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    std::replace(why.begin(), why.end(), '\n', ';');
    throw InputError(file.string(), "cannot load glTF: " + why);
  }
  return model;
}

Texture::Wrap toWrap(int mode) {
  switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return Texture::Wrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return Texture::Wrap::MirroredRepeat;
    default:
      return Texture::Wrap::Repeat;
  }
}

glm::mat4 nodeMatrix(const tinygltf::Node& node) {
  return nodeTransform(node.matrix, node.translation, node.rotation, node.scale);
}

using gltf::AccessorView;

/// Walks the default scene's node tree into `scene`.
class Importer {
 public:
  Importer(Scene& scene, const fs::path& file, const tinygltf::Model& model,
           const MeshImport& import, bool withCameraAndLights)
      : scene_(scene),
        file_(file),
        where_(file.string()),
        model_(model),
        import_(import),
        cameraAndLights_(withCameraAndLights),
        visited_(model.nodes.size(), false) {}

  /// Returns whether the file set the scene's camera.
  bool run() {
    std::vector<int> roots;
    if (!model_.scenes.empty()) {
      const int s = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (std::size_t(s) >= model_.scenes.size()) fail("defaultScene out of range");
      roots = model_.scenes[std::size_t(s)].nodes;
    } else {  // no scenes: every node without a parent is a root
      std::vector<bool> child(model_.nodes.size(), false);
      for (const tinygltf::Node& n : model_.nodes)
        for (int c : n.children)
          if (c >= 0 && std::size_t(c) < child.size()) child[std::size_t(c)] = true;
      for (std::size_t i = 0; i < child.size(); ++i)
        if (!child[i]) roots.push_back(int(i));
    }
    for (int r : roots) visit(r, import_.transform);
    placeGltfMeshes(
        scene_, meshUses_, [this](int mesh, const glm::mat4& m) { addMesh(mesh, m); }, where_);
    if (skippedPrimitives_ > 0)
      warn(std::to_string(skippedPrimitives_) +
           " primitive(s) of points or lines skipped: they have no surface to trace");
    return cameraFound_;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_, what); }
  void warn(const std::string& what) { scene_.loadStats.warnings.push_back(where_ + ": " + what); }

  void visit(int index, const glm::mat4& parent) {
    if (index < 0 || std::size_t(index) >= model_.nodes.size())
      fail("node index " + std::to_string(index) + " out of range");
    if (visited_[std::size_t(index)])
      fail("node " + std::to_string(index) + " has two parents or is in a cycle");
    visited_[std::size_t(index)] = true;
    const tinygltf::Node& node = model_.nodes[std::size_t(index)];
    const glm::mat4 world = parent * nodeMatrix(node);
    if (node.mesh >= 0) meshUses_.push_back({node.mesh, world});
    if (cameraAndLights_ && node.camera >= 0 && !cameraFound_) addCamera(node.camera, world);
    if (cameraAndLights_) addLight(node, world);
    for (int c : node.children) visit(c, world);
  }

  void addMesh(int index, const glm::mat4& world) {
    if (std::size_t(index) >= model_.meshes.size())
      fail("mesh index " + std::to_string(index) + " out of range");
    const tinygltf::Mesh& mesh = model_.meshes[std::size_t(index)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string name = (mesh.name.empty() ? "mesh" + std::to_string(index) : mesh.name) +
                               "/" + std::to_string(p);
      addPrimitive(mesh.primitives[p], world, name);
    }
  }

  /// `bytes` bytes at `offset` into bufferView `index`, all inside its buffer.
  const unsigned char* range(int index, std::size_t offset, std::size_t bytes,
                             const std::string& w) const {
    if (index < 0 || std::size_t(index) >= model_.bufferViews.size())
      fail(w + ": bufferView " + std::to_string(index) + " out of range");
    const tinygltf::BufferView& bv = model_.bufferViews[std::size_t(index)];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= model_.buffers.size())
      fail(w + ": buffer " + std::to_string(bv.buffer) + " out of range");
    const std::vector<unsigned char>& data = model_.buffers[std::size_t(bv.buffer)].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
      fail(w + ": bufferView runs past the end of its buffer");
    if (offset > bv.byteLength || bytes > bv.byteLength - offset)
      fail(w + ": " + std::to_string(bytes) + " bytes run past the end of the bufferView");
    return data.data() + bv.byteOffset + offset;
  }

  AccessorView view(int index, const std::string& what, std::initializer_list<int> types,
                    int tinygltfType) const {
    if (index < 0 || std::size_t(index) >= model_.accessors.size())
      fail(what + ": accessor " + std::to_string(index) + " out of range");
    const tinygltf::Accessor& a = model_.accessors[std::size_t(index)];
    const std::string w = what + " (accessor " + std::to_string(index) + ")";
    if (std::find(types.begin(), types.end(), a.componentType) == types.end())
      fail(w + ": unsupported component type " + std::to_string(a.componentType));
    if (a.type != tinygltfType) fail(w + ": wrong element type " + std::to_string(a.type));
    AccessorView v;
    v.componentType = a.componentType;
    v.components = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
    v.normalized = a.normalized;
    v.count = a.count;
    const std::size_t elem = v.elementBytes();
    if (a.bufferView >= 0) {
      const tinygltf::BufferView& bv = model_.bufferViews.at(std::size_t(a.bufferView));
      v.stride = bv.byteStride ? bv.byteStride : elem;
      if (v.stride < elem) fail(w + ": byteStride smaller than an element");
      if (v.count > 0 &&
          (v.count - 1) > (std::numeric_limits<std::size_t>::max() - elem) / v.stride)
        fail(w + ": " + std::to_string(v.count) + " elements overflow");
      const std::size_t bytes = v.count == 0 ? 0 : (v.count - 1) * v.stride + elem;
      v.data = range(a.bufferView, a.byteOffset, bytes, w);
    }
    if (!a.sparse.isSparse && a.bufferView >= 0) return v;
    // glTF 2.0, "Sparse Accessors": no bufferView means zeros; sparse values replace elements.
    const std::size_t n = a.sparse.isSparse ? std::size_t(std::max(a.sparse.count, 0)) : 0;
    const int indexType = a.sparse.indices.componentType;
    if (n > 0 && gltf::componentBytes(indexType) == 0)
      fail(w + ": sparse index component type " + std::to_string(indexType));
    if (n > v.count) fail(w + ": more sparse values than elements");
    const unsigned char* indices =
        n ? range(a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset),
                  n * std::size_t(gltf::componentBytes(indexType)), w + " sparse indices")
          : nullptr;
    const unsigned char* values =
        n ? range(a.sparse.values.bufferView, std::size_t(a.sparse.values.byteOffset), n * elem,
                  w + " sparse values")
          : nullptr;
    return gltf::applySparse(v, indices, indexType, values, n, where_ + ": " + w);
  }

  int attribute(const tinygltf::Primitive& p, const char* name) const {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  }

  void addPrimitive(const tinygltf::Primitive& p, const glm::mat4& world, const std::string& name) {
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode <= TINYGLTF_MODE_LINE_STRIP) {  // points and lines have no surface
      ++skippedPrimitives_;
      return;
    }
    const std::string w = "mesh \"" + name + "\"";
    const int pos = attribute(p, "POSITION");
    if (pos < 0) fail(w + ": no POSITION attribute");
    Mesh mesh;
    mesh.name = name;
    const AccessorView vp =
        view(pos, w + " POSITION", {TINYGLTF_COMPONENT_TYPE_FLOAT}, TINYGLTF_TYPE_VEC3);
    for (std::size_t i = 0; i < vp.count; ++i)
      mesh.positions.push_back({vp.component(i, 0), vp.component(i, 1), vp.component(i, 2)});
    if (const int n = attribute(p, "NORMAL"); n >= 0) {
      const AccessorView vn =
          view(n, w + " NORMAL", {TINYGLTF_COMPONENT_TYPE_FLOAT}, TINYGLTF_TYPE_VEC3);
      if (vn.count != vp.count) fail(w + ": NORMAL count differs from POSITION count");
      for (std::size_t i = 0; i < vn.count; ++i)
        mesh.normals.push_back({vn.component(i, 0), vn.component(i, 1), vn.component(i, 2)});
    }
    if (const int t = attribute(p, "TANGENT"); t >= 0) {
      const AccessorView vt =
          view(t, w + " TANGENT", {TINYGLTF_COMPONENT_TYPE_FLOAT}, TINYGLTF_TYPE_VEC4);
      if (vt.count != vp.count) fail(w + ": TANGENT count differs from POSITION count");
      for (std::size_t i = 0; i < vt.count; ++i)
        mesh.tangents.push_back({vt.component(i, 0), vt.component(i, 1), vt.component(i, 2),
                                 vt.component(i, 3) < 0.0f ? -1.0f : 1.0f});
      const auto unusable = [](glm::vec4 t) {
        const float len = glm::length(glm::vec3(t));
        return !(len > 0.0f) || !std::isfinite(len);
      };
      if (std::any_of(mesh.tangents.begin(), mesh.tangents.end(), unusable)) {
        warn(w + ": TANGENT has zero or non-finite vectors: tangents computed from uvs instead");
        mesh.tangents.clear();
      }
    }
    const int set = texCoordSet(p);
    const std::string uvSet = "TEXCOORD_" + std::to_string(set);
    if (set > 0 && attribute(p, uvSet.c_str()) < 0)
      fail(w + ": its material's textures read " + uvSet + ", which the primitive lacks");
    if (const int t = attribute(p, uvSet.c_str()); t >= 0) {
      const AccessorView vt =
          view(t, w + " " + uvSet,
               {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
               TINYGLTF_TYPE_VEC2);
      if (vt.count != vp.count) fail(w + ": " + uvSet + " count differs from POSITION count");
      // glTF puts v = 0 at the top row of the image; Texture puts v = 1 there.
      for (std::size_t i = 0; i < vt.count; ++i)
        mesh.uvs.push_back({vt.component(i, 0), 1.0f - vt.component(i, 1)});
    }
    mesh.triangles = triangles(p, mode, vp.count, w);
    mesh.material = import_.materialOverride >= 0 ? import_.materialOverride : material(p.material);
    transformMesh(mesh, world, where_);
    finishMesh(mesh, import_.load, scene_.loadStats, where_);
    scene_.meshes.push_back(std::move(mesh));
  }

  /// The UV set the primitive's material's textures read (texCoord, or KHR_texture_transform's),
  /// else 0. One set per material: the tracer and the viewer carry one uv per vertex.
  int texCoordSet(const tinygltf::Primitive& p) const {
    if (import_.materialOverride >= 0 || p.material < 0 ||
        std::size_t(p.material) >= model_.materials.size())
      return 0;
    const tinygltf::Material& g = model_.materials[std::size_t(p.material)];
    const std::string w = "materials[" + std::to_string(p.material) + "]";
    int set = -1;
    const auto use = [&](int index, int texCoord, const tinygltf::ExtensionMap& ext,
                         const char* what) {
      if (index < 0) return;
      const int s = texCoordOf(texCoord, ext);
      if (set >= 0 && s != set)
        fail(w + "." + what + " reads TEXCOORD_" + std::to_string(s) + ", another of its " +
             "textures TEXCOORD_" + std::to_string(set) + ": one uv set per material is read");
      set = s;
    };
    const auto& base = g.pbrMetallicRoughness.baseColorTexture;
    use(base.index, base.texCoord, base.extensions, "baseColorTexture");
    use(g.normalTexture.index, g.normalTexture.texCoord, g.normalTexture.extensions,
        "normalTexture");
    use(g.emissiveTexture.index, g.emissiveTexture.texCoord, g.emissiveTexture.extensions,
        "emissiveTexture");
    return std::max(set, 0);
  }

  /// KHR_texture_transform's texCoord replaces the textureInfo's own.
  static int texCoordOf(int texCoord, const tinygltf::ExtensionMap& ext) {
    const auto x = ext.find("KHR_texture_transform");
    if (x != ext.end() && x->second.Has("texCoord"))
      return x->second.Get("texCoord").GetNumberAsInt();
    return std::max(texCoord, 0);
  }

  /// A textureInfo's KHR_texture_transform as a uv matrix (identity without one).
  static glm::mat3 uvTransform(const tinygltf::ExtensionMap& ext) {
    const auto x = ext.find("KHR_texture_transform");
    if (x == ext.end()) return glm::mat3(1.0f);
    const tinygltf::Value& v = x->second;
    const auto pair = [&](const char* key, float fallback) {
      const tinygltf::Value& a = v.Get(key);
      if (!a.IsArray() || a.ArrayLen() != 2) return glm::vec2(fallback);
      return glm::vec2(a.Get(0).GetNumberAsDouble(), a.Get(1).GetNumberAsDouble());
    };
    const float rotation = v.Has("rotation") ? float(v.Get("rotation").GetNumberAsDouble()) : 0.0f;
    return uvTransformFromGltf(pair("offset", 0.0f), rotation, pair("scale", 1.0f));
  }

  /// Scales the metallic and roughness factors by the means of the metallicRoughnessTexture's
  /// blue and green channels (docs/scene-format.md explains why a mean).
  void applyMetallicRoughnessTexture(const tinygltf::Material& g, PbrMaterial& pbr) const {
    const int index = g.pbrMetallicRoughness.metallicRoughnessTexture.index;
    if (index < 0) return;
    if (std::size_t(index) >= model_.textures.size())
      fail("texture index " + std::to_string(index) + " out of range");
    const int source = model_.textures[std::size_t(index)].source;
    if (source < 0 || std::size_t(source) >= model_.images.size())
      fail("textures[" + std::to_string(index) + "]: image index out of range");
    const tinygltf::Image& image = model_.images[std::size_t(source)];
    glm::vec2 mean;
    if (!image.uri.empty()) {
      const std::string label = "images[" + std::to_string(source) + "].uri";
      const fs::path path = resolveReference(where_, label, file_.parent_path(),
                                             decodeUri(image.uri), Reach::InsideFolder);
      try {
        mean = meanMetallicRoughness(readTexture(path));
      } catch (const InputError& e) {
        fail("images[" + std::to_string(source) + "]: " + e.what());
      }
    } else {
      const tinygltf::Image d = decodeImage(image, source, where_);
      mean = meanMetallicRoughness(d.image, d.width, d.height, d.component, d.bits,
                                   where_ + ": images[" + std::to_string(source) + "]");
    }
    pbr.metallic *= mean.x;
    pbr.roughness *= mean.y;
  }

  std::vector<glm::uvec3> triangles(const tinygltf::Primitive& p, int mode, std::size_t vertices,
                                    const std::string& w) const {
    std::vector<std::uint32_t> idx;
    if (p.indices >= 0) {
      const AccessorView vi =
          view(p.indices, w + " indices",
               {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
               TINYGLTF_TYPE_SCALAR);
      for (std::size_t i = 0; i < vi.count; ++i) idx.push_back(vi.index(i));
    } else {
      for (std::size_t i = 0; i < vertices; ++i) idx.push_back(std::uint32_t(i));
    }
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN)
      fail(w + ": unknown primitive mode " + std::to_string(mode));
    return gltf::primitiveTriangles(idx, mode);  // indices are range-checked by validateMesh
  }

  int material(int index) {
    if (index < 0) return 0;  // glTF's default material would be black metal: use ours
    if (std::size_t(index) >= model_.materials.size())
      fail("material index " + std::to_string(index) + " out of range");
    materialMap_.resize(model_.materials.size(), -1);
    int& slot = materialMap_[std::size_t(index)];
    if (slot >= 0) return slot;
    const tinygltf::Material& g = model_.materials[std::size_t(index)];
    const std::string w = "materials[" + std::to_string(index) + "]";
    PbrMaterial pbr;
    const auto& f = g.pbrMetallicRoughness.baseColorFactor;
    if (f.size() >= 3) pbr.baseColor = glm::vec3(f[0], f[1], f[2]);
    pbr.metallic = float(g.pbrMetallicRoughness.metallicFactor);
    pbr.roughness = float(g.pbrMetallicRoughness.roughnessFactor);
    if (const auto t = g.extensions.find("KHR_materials_transmission"); t != g.extensions.end())
      pbr.transmission = float(t->second.Get("transmissionFactor").GetNumberAsDouble());
    if (const auto i = g.extensions.find("KHR_materials_ior"); i != g.extensions.end())
      if (i->second.Has("ior")) pbr.ior = float(i->second.Get("ior").GetNumberAsDouble());
    applyMetallicRoughnessTexture(g, pbr);
    Material m = phongFromPbr(pbr);
    m.name = g.name.empty() ? w : g.name;
    applyExtras(m, g.extras, w + ".extras");
    if (const auto& t = g.pbrMetallicRoughness.baseColorTexture; t.index >= 0) {
      m.diffuseTexture = texture(t.index);
      m.diffuseUvTransform = uvTransform(t.extensions);
    }
    applyNormalAndEmission(g, m);
    slot = int(scene_.materials.size());
    scene_.materials.push_back(std::move(m));
    return slot;
  }

  /// normalTexture (read as data, with its scale), emissiveFactor × KHR_materials_emissive_strength
  /// and emissiveTexture, each texture with its KHR_texture_transform.
  void applyNormalAndEmission(const tinygltf::Material& g, Material& m) {
    if (g.normalTexture.index >= 0) {
      m.normalTexture = texture(g.normalTexture.index, true);
      m.normalScale = float(g.normalTexture.scale);
      m.normalUvTransform = uvTransform(g.normalTexture.extensions);
    }
    if (g.emissiveFactor.size() == 3)
      m.ke = glm::vec3(g.emissiveFactor[0], g.emissiveFactor[1], g.emissiveFactor[2]);
    const auto s = g.extensions.find("KHR_materials_emissive_strength");
    if (s != g.extensions.end() && s->second.Has("emissiveStrength"))
      m.ke *= float(s->second.Get("emissiveStrength").GetNumberAsDouble());
    if (g.emissiveTexture.index >= 0 && m.ke != glm::vec3(0.0f)) {
      m.emissiveTexture = texture(g.emissiveTexture.index);
      m.emissiveUvTransform = uvTransform(g.emissiveTexture.extensions);
    }
  }

  /// Material `extras` written by hand override the PBR mapping (keys as in the JSON format).
  void applyExtras(Material& m, const tinygltf::Value& extras, const std::string& w) const {
    if (!extras.IsObject()) return;
    const auto number = [&](const tinygltf::Value& v, const std::string& key) {
      const float x = v.IsNumber() ? float(v.GetNumberAsDouble()) : NAN;
      if (!std::isfinite(x)) fail(w + "." + key + ": expected a finite number");
      return x;
    };
    const auto colour = [&](const std::string& key) {
      const tinygltf::Value& v = extras.Get(key);
      if (v.IsArray() && v.ArrayLen() == 3)
        return glm::vec3(number(v.Get(0), key), number(v.Get(1), key), number(v.Get(2), key));
      return glm::vec3(number(v, key));
    };
    for (const std::string& key : extras.Keys()) {
      if (key == "ka") m.ka = colour(key);
      if (key == "kd") m.kd = colour(key);
      if (key == "ks") m.ks = colour(key);
      if (key == "kr") m.kr = colour(key);
      if (key == "kt") m.kt = colour(key);
      if (key == "shininess") m.shininess = std::max(0.0f, number(extras.Get(key), key));
      if (key == "ior" && !((m.ior = number(extras.Get(key), key)) > 0.0f))
        fail(w + ".ior: must be positive");
      if (key == "fresnel" || key == "transmissive_shadows") {
        const tinygltf::Value& v = extras.Get(key);
        if (!v.IsBool()) fail(w + "." + key + ": expected true or false");
        (key == "fresnel" ? m.fresnel : m.transmissiveShadows) = v.Get<bool>();
      }
    }
  }

  /// Scene::textures' index for glTF texture `index`, as data (Texture::linear) or sRGB colour.
  int texture(int index, bool linear = false) {
    if (std::size_t(index) >= model_.textures.size())
      fail("texture index " + std::to_string(index) + " out of range");
    const tinygltf::Texture& t = model_.textures[std::size_t(index)];
    Texture::Wrap s = Texture::Wrap::Repeat, u = Texture::Wrap::Repeat;
    if (t.sampler >= 0 && std::size_t(t.sampler) < model_.samplers.size()) {
      s = toWrap(model_.samplers[std::size_t(t.sampler)].wrapS);
      u = toWrap(model_.samplers[std::size_t(t.sampler)].wrapT);
    }
    if (t.source < 0 || std::size_t(t.source) >= model_.images.size())
      fail("textures[" + std::to_string(index) + "]: image index out of range");
    const tinygltf::Image& image = model_.images[std::size_t(t.source)];
    if (!image.uri.empty()) {
      const std::string label = "images[" + std::to_string(t.source) + "].uri";
      const fs::path path = resolveReference(where_, label, file_.parent_path(),
                                             decodeUri(image.uri), Reach::InsideFolder);
      try {
        return addTextureFile(scene_, path, s, u, linear);
      } catch (const InputError& e) {
        fail("images[" + std::to_string(t.source) + "]: " + e.what());
      }
    }
    const std::string name = where_ + "#images[" + std::to_string(t.source) + "]";
    for (std::size_t i = 0; i < scene_.textures.size(); ++i)
      if (scene_.textures[i].name == name && scene_.textures[i].wrapS == s &&
          scene_.textures[i].wrapT == u && scene_.textures[i].linear == linear)
        return int(i);
    const tinygltf::Image decoded = decodeImage(image, t.source, where_);
    Texture tex = textureFromPixels(decoded.image, decoded.width, decoded.height, decoded.component,
                                    decoded.bits, where_ + ": " + name, linear);
    tex.name = name;
    tex.wrapS = s;
    tex.wrapT = u;
    scene_.textures.push_back(std::move(tex));
    return int(scene_.textures.size()) - 1;
  }

  void addCamera(int index, const glm::mat4& world) {
    if (std::size_t(index) >= model_.cameras.size())
      fail("camera index " + std::to_string(index) + " out of range");
    const tinygltf::Camera& c = model_.cameras[std::size_t(index)];
    if (c.type != "perspective") return;  // orthographic: keep looking
    const Camera cam = cameraAtNode(c.perspective.yfov, c.perspective.aspectRatio, world);
    if (!(cam.fovY > 0.0f && cam.fovY < 180.0f))
      fail("cameras[" + std::to_string(index) + "]: yfov must be in (0, pi)");
    scene_.camera = cam;
    cameraFound_ = true;
  }

  void addLight(const tinygltf::Node& node, const glm::mat4& world) {
    const auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext == node.extensions.end() || !ext->second.Has("light")) return;
    const int index = ext->second.Get("light").GetNumberAsInt();
    if (index < 0 || std::size_t(index) >= model_.lights.size())
      fail("KHR_lights_punctual light " + std::to_string(index) + " out of range");
    const tinygltf::Light& g = model_.lights[std::size_t(index)];
    const glm::vec3 colour =
        g.color.size() == 3 ? glm::vec3(g.color[0], g.color[1], g.color[2]) : glm::vec3(1.0f);
    const Light l = punctualLightAtNode(g.type, colour, float(g.intensity), world,
                                        g.spot.innerConeAngle, g.spot.outerConeAngle);
    for (int c = 0; c < 3; ++c)
      if (!(l.intensity[c] >= 0.0f && std::isfinite(l.intensity[c])))
        fail("KHR_lights_punctual light " + std::to_string(index) + ": negative or non-finite");
    scene_.lights.push_back(l);
  }

  Scene& scene_;
  fs::path file_;
  std::string where_;
  const tinygltf::Model& model_;
  MeshImport import_;
  bool cameraAndLights_;
  bool cameraFound_ = false;
  std::vector<bool> visited_;
  std::vector<GltfMeshUse> meshUses_;  // in node order, added once the walk is done
  std::vector<int> materialMap_;
  std::size_t skippedPrimitives_ = 0;
};

bool importGltf(Scene& scene, const fs::path& file, const MeshImport& import, bool withCamera) {
  const tinygltf::Model model =
      loadModel(file, lowerExtension(file) == ".glb", scene.loadStats.warnings);
  return Importer(scene, file, model, import, withCamera).run();
}

}  // namespace

void appendGltf(Scene& scene, const fs::path& file, const MeshImport& import,
                bool withCameraAndLights) {
  importGltf(scene, file, import, withCameraAndLights);
}

Scene loadGltfScene(const fs::path& file, const LoadOptions& options) {
  Scene scene;
  scene.source = file;
  MeshImport import;
  import.load = options;
  if (!importGltf(scene, file, import, true)) scene.camera = framingCamera(scene);
  if (scene.lights.empty()) scene.lights.push_back(defaultLight(scene.camera));
  return scene;
}

}  // namespace kdtrace
