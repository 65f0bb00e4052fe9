#include "scene/gltf_validate.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <numbers>

#include "kdtrace/error.h"
#include "scene/gltf_file_guard.h"
#include "scene/gltf_json_checks.h"
#include "scene/gltf_json_text.h"
#include "scene/referenced_file.h"

namespace kdtrace {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using gltfjson::at;
using gltfjson::item;
using gltfjson::typeName;

/// JSON types and index ranges of one glTF file.
class Checker : public gltfjson::Checks {
 public:
  Checker(const fs::path& file, const json& root, bool binChunk, std::vector<std::string>& warnings)
      : Checks(file.string(), warnings),
        folder_(file.parent_path()),
        root_(root),
        binChunk_(binChunk) {}
  void run() {
    if (!root_.is_object()) fail("top level", "expected an object, got " + typeName(root_));
    checkAsset();
    checkExtensions();
    for (const char* key : {"scenes", "nodes", "meshes", "accessors", "bufferViews", "buffers",
                            "materials", "textures", "images", "samplers", "cameras"})
      count_[key] = length(root_, key, "");
    count_["lights"] = 0;
    if (const json* e = objectMember(root_, "extensions", ""))
      if (const json* l = objectMember(*e, "KHR_lights_punctual", "extensions"))
        count_["lights"] = length(*l, "lights", "extensions.KHR_lights_punctual");
    optIndex(root_, "scene", "", "scenes");
    each(root_, "scenes", "", [&](const json& s, const std::string& w) {
      object(s, w);
      each(s, "nodes", w, [&](const json& n, const std::string& wn) { index(n, wn, "nodes"); });
    });
    each(root_, "nodes", "", [&](const json& n, const std::string& w) { checkNode(n, w); });
    each(root_, "meshes", "", [&](const json& m, const std::string& w) { checkMesh(m, w); });
    each(root_, "accessors", "", [&](const json& a, const std::string& w) { checkAccessor(a, w); });
    each(root_, "bufferViews", "", [&](const json& v, const std::string& w) { checkView(v, w); });
    std::size_t buffer = 0;
    each(root_, "buffers", "",
         [&](const json& b, const std::string& w) { checkBuffer(b, w, buffer++); });
    each(root_, "materials", "", [&](const json& m, const std::string& w) { checkMaterial(m, w); });
    each(root_, "textures", "", [&](const json& t, const std::string& w) {
      object(t, w);
      optIndex(t, "sampler", w, "samplers");
      optIndex(t, "source", w, "images");
    });
    each(root_, "images", "", [&](const json& i, const std::string& w) { checkImage(i, w); });
    each(root_, "samplers", "", [&](const json& s, const std::string& w) { checkSampler(s, w); });
    each(root_, "cameras", "", [&](const json& c, const std::string& w) { checkCamera(c, w); });
    if (count_["lights"] > 0)
      each(root_["extensions"]["KHR_lights_punctual"], "lights", "extensions.KHR_lights_punctual",
           [&](const json& l, const std::string& w) { checkLight(l, w); });
  }

 private:
  void checkAsset();
  void checkExtensions();
  void checkNode(const json& n, const std::string& w);
  void checkMesh(const json& m, const std::string& w);
  void checkAccessor(const json& a, const std::string& w);
  void checkView(const json& v, const std::string& w);
  void checkBuffer(const json& b, const std::string& w, std::size_t i);
  void checkMaterial(const json& m, const std::string& w);
  void checkTextureInfo(const json& obj, const char* key, const std::string& where);
  void checkImage(const json& i, const std::string& w);
  void checkUri(const json& obj, const std::string& where);
  void checkSampler(const json& s, const std::string& w);
  void checkCamera(const json& c, const std::string& w);
  void checkLight(const json& l, const std::string& w);

  fs::path folder_;
  const json& root_;
  bool binChunk_;
};

void Checker::checkAsset() {
  const json& asset = object(required(root_, "asset", "top level"), "asset");
  const std::string version = string(required(asset, "version", "asset"), "asset.version");
  // "2.0", "2.1", ...: the major version is what a reader must match (glTF 2.0, "Versioning").
  if (version.size() < 3 || version.compare(0, 2, "2.") != 0 ||
      version.find_first_not_of("0123456789", 2) != std::string::npos)
    fail("asset.version", "\"" + version + "\": only glTF 2.x is read");
  if (const json* min = member(asset, "minVersion"))
    if (string(*min, "asset.minVersion") != "2.0")
      fail("asset.minVersion", "\"" + min->get<std::string>() + "\": only glTF 2.0 is read");
}

void Checker::checkExtensions() {
  const auto& ours = implementedGltfExtensions();
  const auto implemented = [&](const std::string& name) {
    return std::find(ours.begin(), ours.end(), name) != ours.end();
  };
  std::vector<std::string> requiredNames;
  each(root_, "extensionsRequired", "", [&](const json& e, const std::string& w) {
    const std::string name = string(e, w);
    std::string list;
    for (const std::string& n : ours) list += (list.empty() ? "" : ", ") + n;
    if (!implemented(name))
      fail(w, "\"" + name + "\" is required by the file and not implemented (kdtrace reads " +
                  list + ")");
    requiredNames.push_back(name);
  });
  each(root_, "extensionsUsed", "", [&](const json& e, const std::string& w) {
    const std::string name = string(e, w);
    if (!implemented(name)) warn(w, "\"" + name + "\" is not implemented: ignored");
  });
}

void Checker::checkNode(const json& n, const std::string& w) {
  object(n, w);
  each(n, "children", w, [&](const json& c, const std::string& wc) { index(c, wc, "nodes"); });
  optIndex(n, "mesh", w, "meshes");
  optIndex(n, "camera", w, "cameras");
  numbers(n, "matrix", w, 16);
  numbers(n, "translation", w, 3);
  numbers(n, "rotation", w, 4);
  numbers(n, "scale", w, 3);
  if (const json* e = objectMember(n, "extensions", w))
    if (const json* l = objectMember(*e, "KHR_lights_punctual", at(w, "extensions")))
      index(required(*l, "light", at(w, "extensions.KHR_lights_punctual")),
            at(w, "extensions.KHR_lights_punctual.light"), "lights");
}

void Checker::checkMesh(const json& m, const std::string& w) {
  object(m, w);
  required(m, "primitives", w);
  if (length(m, "primitives", w) == 0) fail(at(w, "primitives"), "expected at least 1 primitive");
  each(m, "primitives", w, [&](const json& p, const std::string& wp) {
    object(p, wp);
    const json& attributes = object(required(p, "attributes", wp), at(wp, "attributes"));
    for (const auto& [name, value] : attributes.items())
      index(value, at(wp, "attributes") + "." + name, "accessors");
    optIndex(p, "indices", wp, "accessors");
    optIndex(p, "material", wp, "materials");
    oneOf(p, "mode", wp, false, {0, 1, 2, 3, 4, 5, 6});
    each(p, "targets", wp, [&](const json& t, const std::string& wt) {
      for (const auto& [name, value] : object(t, wt).items())
        index(value, wt + "." + name, "accessors");
    });
  });
}

void Checker::checkAccessor(const json& a, const std::string& w) {
  object(a, w);
  optIndex(a, "bufferView", w, "bufferViews");
  optInteger(a, "byteOffset", w, 0);
  oneOf(a, "componentType", w, true, {5120, 5121, 5122, 5123, 5125, 5126});
  integer(required(a, "count", w), at(w, "count"), 1);
  const std::string type = string(required(a, "type", w), at(w, "type"));
  const auto& types = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
  if (std::find(types.begin(), types.end(), type) == types.end())
    fail(at(w, "type"), "unknown element type \"" + type + "\"");
  if (const json* n = member(a, "normalized"); n && !n->is_boolean())
    fail(at(w, "normalized"), "expected a boolean, got " + typeName(*n));
  const json* sparse = objectMember(a, "sparse", w);
  if (!sparse) return;
  const std::string ws = at(w, "sparse");
  integer(required(*sparse, "count", ws), at(ws, "count"), 1);
  const json& indices = object(required(*sparse, "indices", ws), at(ws, "indices"));
  index(required(indices, "bufferView", at(ws, "indices")), at(ws, "indices.bufferView"),
        "bufferViews");
  optInteger(indices, "byteOffset", at(ws, "indices"), 0);
  oneOf(indices, "componentType", at(ws, "indices"), true, {5121, 5123, 5125});
  const json& values = object(required(*sparse, "values", ws), at(ws, "values"));
  index(required(values, "bufferView", at(ws, "values")), at(ws, "values.bufferView"),
        "bufferViews");
  optInteger(values, "byteOffset", at(ws, "values"), 0);
}

void Checker::checkView(const json& v, const std::string& w) {
  object(v, w);
  index(required(v, "buffer", w), at(w, "buffer"), "buffers");
  optInteger(v, "byteOffset", w, 0);
  integer(required(v, "byteLength", w), at(w, "byteLength"), 1);
  if (const json* s = member(v, "byteStride")) {
    const std::int64_t stride = integer(*s, at(w, "byteStride"), 4);
    if (stride > 252 || stride % 4 != 0)
      fail(at(w, "byteStride"), "must be a multiple of 4 in [4, 252], got " + s->dump());
  }
}

void Checker::checkBuffer(const json& b, const std::string& w, std::size_t i) {
  object(b, w);
  integer(required(b, "byteLength", w), at(w, "byteLength"), 1);
  if (member(b, "uri")) return checkUri(b, w);
  if (i != 0 || !binChunk_)
    fail(w, "has no uri (only a .glb file's first buffer may use the file's binary chunk)");
}

void Checker::checkTextureInfo(const json& obj, const char* key, const std::string& where) {
  const json* t = objectMember(obj, key, where);
  if (!t) return;
  const std::string w = at(where, key);
  const json& i = required(*t, "index", w);
  if (i.is_number_integer() && !i.is_number_unsigned() && i.get<std::int64_t>() == -1)
    warn(at(w, "index"), "-1 names no texture: the reference is ignored");
  else
    index(i, at(w, "index"), "textures");
  optInteger(*t, "texCoord", w, 0);
  optNumber(*t, "scale", w);  // normalTexture's (occlusionTexture's strength is not read)
  const json* e = objectMember(*t, "extensions", w);
  const std::string wx = at(w, "extensions.KHR_texture_transform");
  if (const json* x =
          e ? objectMember(*e, "KHR_texture_transform", at(w, "extensions")) : nullptr) {
    numbers(*x, "offset", wx, 2);
    optNumber(*x, "rotation", wx);
    numbers(*x, "scale", wx, 2);
    optInteger(*x, "texCoord", wx, 0);
  }
}

void Checker::checkMaterial(const json& m, const std::string& w) {
  object(m, w);
  if (const json* pbr = objectMember(m, "pbrMetallicRoughness", w)) {
    const std::string wp = at(w, "pbrMetallicRoughness");
    numbers(*pbr, "baseColorFactor", wp, 4);
    optNumber(*pbr, "metallicFactor", wp);
    optNumber(*pbr, "roughnessFactor", wp);
    checkTextureInfo(*pbr, "baseColorTexture", wp);
    checkTextureInfo(*pbr, "metallicRoughnessTexture", wp);
  }
  for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"})
    checkTextureInfo(m, key, w);
  numbers(m, "emissiveFactor", w, 3);
  const json* e = objectMember(m, "extensions", w);
  if (!e) return;
  const std::string we = at(w, "extensions");
  if (const json* t = objectMember(*e, "KHR_materials_transmission", we))
    optNumber(*t, "transmissionFactor", at(we, "KHR_materials_transmission"));
  if (const json* i = objectMember(*e, "KHR_materials_ior", we))
    optNumber(*i, "ior", at(we, "KHR_materials_ior"));
  if (const json* s = objectMember(*e, "KHR_materials_emissive_strength", we))
    optNumber(*s, "emissiveStrength", at(we, "KHR_materials_emissive_strength"), 0.0);
}

void Checker::checkImage(const json& i, const std::string& w) {
  object(i, w);
  optIndex(i, "bufferView", w, "bufferViews");
  if (member(i, "uri")) return checkUri(i, w);
  if (!member(i, "bufferView")) fail(w, "needs a uri or a bufferView");
}

/// A data: URI is decoded by tinygltf; any other URI must be a readable file in the folder.
void Checker::checkUri(const json& obj, const std::string& where) {
  const std::string w = at(where, "uri");
  const std::string uri = string(obj["uri"], w);
  if (uri.compare(0, 5, "data:") == 0) return;
  const std::string path = decodeUri(uri);
  if (hasUriScheme(path))
    fail(w,
         "\"" + uri + "\" has a URI scheme; only data: URIs and relative paths are read: refused");
  resolveReference(file_, w, folder_, path, Reach::InsideFolder);
}

void Checker::checkSampler(const json& s, const std::string& w) {
  object(s, w);
  oneOf(s, "wrapS", w, false, {33071, 33648, 10497});
  oneOf(s, "wrapT", w, false, {33071, 33648, 10497});
  oneOf(s, "magFilter", w, false, {9728, 9729});
  oneOf(s, "minFilter", w, false, {9728, 9729, 9984, 9985, 9986, 9987});
}

void Checker::checkCamera(const json& c, const std::string& w) {
  object(c, w);
  const std::string type = string(required(c, "type", w), at(w, "type"));
  if (type != "perspective" && type != "orthographic")
    fail(at(w, "type"), "unknown camera type \"" + type + "\"");
  const json& p = object(required(c, type.c_str(), w), at(w, type.c_str()));
  const std::string wp = at(w, type.c_str());
  if (type == "perspective") {
    optNumber(p, "yfov", wp, 0.0, true);
    optNumber(p, "aspectRatio", wp, 0.0);
    optNumber(p, "znear", wp, 0.0, true);
    optNumber(p, "zfar", wp, 0.0);
  } else {
    for (const char* key : {"xmag", "ymag", "znear", "zfar"})
      optNumber(p, key, wp, -HUGE_VAL, true);
  }
}

void Checker::checkLight(const json& l, const std::string& w) {
  object(l, w);
  const std::string type = string(required(l, "type", w), at(w, "type"));
  if (type != "directional" && type != "point" && type != "spot")
    fail(at(w, "type"), "unknown light type \"" + type + "\"");
  numbers(l, "color", w, 3);
  optNumber(l, "intensity", w, 0.0);
  optNumber(l, "range", w, 0.0);
  if (type != "spot") return;
  const json& s = object(required(l, "spot", w), at(w, "spot"));
  const std::string ws = at(w, "spot");
  optNumber(s, "innerConeAngle", ws, 0.0);
  optNumber(s, "outerConeAngle", ws, 0.0);
  // KHR_lights_punctual: 0 <= innerConeAngle < outerConeAngle <= pi/2 (equal angles, a hard
  // edge, are accepted).
  const double inner = s.value("innerConeAngle", 0.0),
               outer = s.value("outerConeAngle", std::numbers::pi / 4);
  for (auto [key, angle] : {std::pair{"innerConeAngle", inner}, std::pair{"outerConeAngle", outer}})
    if (angle > std::numbers::pi / 2)
      fail(at(ws, key), "must be at most pi/2, got " + std::to_string(angle));
  if (outer < inner)
    fail(at(ws, "outerConeAngle"), "must not be less than innerConeAngle (" +
                                       std::to_string(outer) + " < " + std::to_string(inner) + ")");
}

}  // namespace

const std::vector<std::string>& implementedGltfExtensions() {
  static const std::vector<std::string> names = {
      "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_ior",
      "KHR_materials_transmission", "KHR_texture_transform"};
  return names;
}

void validateGltf(const fs::path& file, bool binary, std::vector<std::string>& warnings) {
  const GltfJsonText text = readGltfJsonText(file, binary);
  json root;
  try {
    root = json::parse(text.json, nullptr, true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    throw InputError(file.string(), std::string("malformed JSON: ") + e.what());
  } catch (const json::exception& e) {
    throw InputError(file.string(), std::string("bad JSON: ") + e.what());
  }
  Checker(file, root, text.hasBinaryChunk, warnings).run();
}

}  // namespace kdtrace
