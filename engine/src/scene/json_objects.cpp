// A JSON scene's "objects": meshes, shapes and terrains, and the objects that place their geometry
// again (instance_of, scatter). A geometry placed once is flattened into world space, as every
// geometry was before instancing; one placed more than once is stored once, in object space, and
// each placement is an Instance (docs/scene-format.md, "Instances").
#include <limits>
#include <unordered_map>

#include "kdtrace/error.h"
#include "scene/instances.h"
#include "scene/json_parts.h"
#include "scene/mesh_file.h"
#include "scene/mesh_utils.h"
#include "scene/referenced_file.h"

namespace kdtrace::jsonscene {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

enum class Kind { Mesh, Shape, Terrain, InstanceOf, Scatter };

struct Object {
  Kind kind = Kind::Mesh;
  std::string where;  ///< "objects[i]"
  const json* value = nullptr;
  std::string name;
  glm::mat4 transform{1.0f};
  int material = -1;   ///< the "material" override, or -1
  fs::path file;       ///< Mesh: the resolved file
  std::string target;  ///< InstanceOf: the name or path it places
  ScatterObject scatter;
  std::size_t source = kNone;  ///< the geometry it places (Scatter: "of")
  bool resolving = false;      ///< InstanceOf: on the chain being followed
  /// What placing it added to the scene, for a scatter "on" it.
  std::size_t firstMesh = 0, endMesh = 0, firstInstance = 0, endInstance = 0;
};

/// A geometry that objects place: a mesh file with a material override, or a shape's or
/// terrain's object.
struct Source {
  std::size_t object = kNone;  ///< Shape or Terrain
  fs::path file;
  int material = -1;
  std::string where;  ///< the key path of its first reference, for errors while reading it
  std::size_t placements = 0;
  bool built = false;
  Prototype prototype;
};

class ObjectReader {
 public:
  ObjectReader(const Reader& r, Scene& scene, const std::map<std::string, int>& materials,
               const fs::path& folder, const LoadOptions& options)
      : r_(r), scene_(scene), materials_(materials), folder_(folder), options_(options) {}

  void run(const json& objects) {
    objects_.reserve(objects.size());
    for (std::size_t i = 0; i < objects.size(); ++i)
      objects_.push_back(parse(objects[i], "objects[" + std::to_string(i) + "]"));
    for (std::size_t i = 0; i < objects_.size(); ++i)
      if (!objects_[i].name.empty()) names_[objects_[i].name].push_back(i);
    resolveSources();
    for (Object& o : objects_) {
      if (o.kind == Kind::Scatter) continue;
      o.firstMesh = scene_.meshes.size();
      o.firstInstance = scene_.instances.size();
      place(o.source, o.transform, o.where, o.kind == Kind::InstanceOf ? ".instance_of" : ".mesh");
      o.endMesh = scene_.meshes.size();
      o.endInstance = scene_.instances.size();
    }
    for (const Object& o : objects_)
      if (o.kind == Kind::Scatter) placeScatter(o);
  }

 private:
  Object parse(const json& j, const std::string& w) {
    if (!j.is_object()) r_.fail(w, "expected an object, got " + std::string(j.type_name()));
    Object o;
    o.where = w;
    o.value = &j;
    int kinds = 0;
    for (auto [key, kind] :
         {std::pair{"mesh", Kind::Mesh}, std::pair{"shape", Kind::Shape},
          std::pair{"terrain", Kind::Terrain}, std::pair{"instance_of", Kind::InstanceOf},
          std::pair{"scatter", Kind::Scatter}})
      if (j.contains(key)) {
        o.kind = kind;
        ++kinds;
      }
    if (kinds != 1)
      r_.fail(w,
              "needs exactly one of \"mesh\", \"shape\", \"terrain\", \"instance_of\" or "
              "\"scatter\"");
    if (o.kind == Kind::Scatter) {
      r_.keys(j, w, {"scatter"});
      o.scatter = readScatter(r_, j["scatter"], w + ".scatter");
      return o;
    }
    // Shapes check their keys with their parameters (readShape).
    if (o.kind == Kind::Mesh) r_.keys(j, w, {"mesh", "name", "material", "transform"});
    if (o.kind == Kind::Terrain) r_.keys(j, w, {"terrain", "name", "material", "transform"});
    if (o.kind == Kind::InstanceOf) r_.keys(j, w, {"instance_of", "name", "transform"});
    if (const json* t = find(j, "transform"))
      o.transform = readCheckedTransform(r_, *t, w + ".transform");
    if (const json* m = find(j, "material")) {
      const std::string name = r_.string(*m, w + ".material");
      const auto it = materials_.find(name);
      if (it == materials_.end()) r_.fail(w + ".material", "unknown material \"" + name + "\"");
      o.material = it->second;
    }
    if (const json* n = find(j, "name")) o.name = r_.string(*n, w + ".name");
    if (o.kind == Kind::Mesh)
      o.file = resolveReference(r_.file(), w + ".mesh", folder_, r_.string(j["mesh"], w + ".mesh"),
                                Reach::Anywhere);
    if (o.kind == Kind::InstanceOf) o.target = r_.string(j["instance_of"], w + ".instance_of");
    return o;
  }

  /// Every object's source: its own for meshes, shapes and terrains, its root's for instance_of
  /// (which may point forward), "of"'s for scatters; then how often each is placed.
  void resolveSources() {
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      Object& o = objects_[i];
      if (o.kind == Kind::Mesh) o.source = fileSource(o.file, o.material, o.where + ".mesh");
      if (o.kind == Kind::Shape || o.kind == Kind::Terrain) {
        o.source = sources_.size();
        Source source;
        source.object = i;
        source.where = o.where;
        sources_.push_back(std::move(source));
      }
    }
    for (std::size_t i = 0; i < objects_.size(); ++i)
      if (objects_[i].kind == Kind::InstanceOf) followChain(i);
    for (Object& o : objects_)
      if (o.kind == Kind::Scatter) o.source = target(o.scatter.of, o.where + ".scatter.of");
    for (const Object& o : objects_)
      sources_[o.source].placements += o.kind == Kind::Scatter ? o.scatter.settings.count : 1;
  }

  std::size_t fileSource(const fs::path& file, int material, const std::string& where) {
    const auto [it, fresh] =
        fileSources_.try_emplace(file.string() + '\n' + std::to_string(material), sources_.size());
    if (!fresh) return it->second;
    Source source;
    source.file = file;
    source.material = material;
    source.where = where;
    sources_.push_back(std::move(source));
    return it->second;
  }

  /// The one object named `name`, or kNone; a name that several objects carry cannot be used.
  std::size_t named(const std::string& name, const std::string& where) const {
    const auto it = names_.find(name);
    if (it == names_.end()) return kNone;
    if (it->second.size() > 1)
      r_.fail(where, "\"" + name + "\" names " + std::to_string(it->second.size()) + " objects (" +
                         objects_[it->second[0]].where + " and " + objects_[it->second[1]].where +
                         "): a reference needs a unique name");
    return it->second[0];
  }

  /// A reference that is not an object's name is a mesh file's path.
  std::size_t fileTarget(const std::string& reference, const std::string& where) {
    const std::string ext = lowerExtension(fs::path(reference));
    if (ext != ".obj" && ext != ".gltf" && ext != ".glb")
      r_.fail(where,
              "no object is named \"" + reference + "\", and it is not a .obj, .gltf or .glb file");
    return fileSource(resolveReference(r_.file(), where, folder_, reference, Reach::Anywhere), -1,
                      where);
  }

  std::size_t target(const std::string& reference, const std::string& where) {
    const std::size_t k = named(reference, where);
    if (k == kNone) return fileTarget(reference, where);
    if (objects_[k].kind == Kind::InstanceOf) followChain(k);
    return objects_[k].source;
  }

  /// Resolves instance_of `start` and every instance_of it leads through to the root geometry,
  /// without recursion (a chain may be thousands long).
  void followChain(std::size_t start) {
    std::vector<std::size_t> chain;
    std::size_t cur = start, source = kNone;
    while (objects_[cur].source == kNone) {
      Object& o = objects_[cur];
      if (o.resolving) r_.fail(o.where + ".instance_of", "is part of a cycle: " + cycle(cur));
      o.resolving = true;
      chain.push_back(cur);
      const std::size_t next = named(o.target, o.where + ".instance_of");
      if (next == kNone) {
        source = fileTarget(o.target, o.where + ".instance_of");
        break;
      }
      cur = next;
    }
    if (source == kNone) source = objects_[cur].source;
    for (std::size_t c : chain) {
      objects_[c].source = source;
      objects_[c].resolving = false;
    }
  }

  /// "a" -> "b" -> "a", from instance_of `from` round to it.
  std::string cycle(std::size_t from) const {
    std::string text = "\"" + objects_[from].name + "\"";
    std::size_t cur = from;
    do {
      cur = names_.at(objects_[cur].target).front();
      text += " -> \"" + objects_[cur].name + "\"";
    } while (cur != from && text.size() < 400);
    return text;
  }

  /// One placement of source `s` by `m`: flattened when it is the source's only placement.
  void place(std::size_t s, const glm::mat4& m, const std::string& where, const std::string& key) {
    Source& source = sources_[s];
    if (source.placements == 1) return appendFlat(source, m, where + key);
    if (!source.built) build(source);
    placePrototype(scene_, source.prototype, m, r_.file() + ": " + where);
  }

  void readMeshFile(const Source& source, const glm::mat4& m, const std::string& where) {
    MeshImport import;
    import.transform = m;
    import.materialOverride = source.material;
    import.load = options_;
    try {
      appendMeshFile(scene_, source.file, import);
    } catch (const InputError& e) {
      r_.fail(where, e.what());
    }
  }

  Mesh objectMesh(const Object& o) const {
    const json& j = *o.value;
    Mesh mesh = o.kind == Kind::Terrain
                    ? readTerrain(r_, j["terrain"], o.where + ".terrain", folder_)
                    : readShape(r_, j, o.where);
    if (!o.name.empty()) mesh.name = o.name;
    mesh.material = std::max(0, o.material);
    return mesh;
  }

  void appendFlat(const Source& source, const glm::mat4& m, const std::string& where) {
    if (source.object == kNone) return readMeshFile(source, m, where);
    Mesh mesh = objectMesh(objects_[source.object]);
    transformMesh(mesh, m, r_.file());
    finishMesh(mesh, options_, scene_.loadStats, r_.file());
    scene_.meshes.push_back(std::move(mesh));
  }

  /// The source's geometry, once, in object space.
  void build(Source& source) {
    const std::size_t firstMesh = scene_.meshes.size(), firstInstance = scene_.instances.size();
    if (source.object == kNone) {
      readMeshFile(source, glm::mat4(1.0f), source.where);
    } else {
      Mesh mesh = objectMesh(objects_[source.object]);
      finishMesh(mesh, options_, scene_.loadStats, r_.file());
      scene_.meshes.push_back(std::move(mesh));
    }
    source.prototype = takePrototype(scene_, firstMesh, firstInstance);
    source.built = true;
  }

  void placeScatter(const Object& o) {
    const std::string w = o.where + ".scatter";
    const std::size_t on = named(o.scatter.on, w + ".on");
    if (on == kNone) r_.fail(w + ".on", "no object is named \"" + o.scatter.on + "\"");
    const std::vector<glm::mat4> placements =
        scatterOnSurface(surface(objects_[on]), o.scatter.settings);
    const std::size_t count = o.scatter.settings.count;
    if (placements.size() < count && !o.scatter.settings.maxSlopeDegrees)
      r_.fail(w + ".on", "\"" + o.scatter.on + "\" has no surface area to scatter on");
    if (placements.empty())
      r_.fail(w + ".max_slope", "no triangle of \"" + o.scatter.on + "\" is within it");
    if (placements.size() < count)
      r_.fail(w, "placed " + std::to_string(placements.size()) + " of " + std::to_string(count) +
                     " instances in " +
                     std::to_string(count * o.scatter.settings.attemptsPerPlacement) +
                     " attempts: too little of \"" + o.scatter.on + "\" is within max_slope");
    for (const glm::mat4& m : placements) place(o.source, m, o.where, ".scatter.of");
  }

  /// The world-space triangles that placing `o` added.
  ScatterSurface surface(const Object& o) const {
    ScatterSurface s;
    for (std::size_t i = o.firstMesh; i < o.endMesh; ++i)
      if (!scene_.meshes[i].instanced) s.add(scene_.meshes[i], glm::mat4(1.0f));
    for (std::size_t k = o.firstInstance; k < o.endInstance; ++k) {
      const Instance& inst = scene_.instances[k];
      for (std::uint32_t m = 0; m < inst.meshCount; ++m)
        s.add(scene_.meshes[inst.firstMesh + m], inst.objectToWorld);
    }
    return s;
  }

  const Reader& r_;
  Scene& scene_;
  const std::map<std::string, int>& materials_;
  const fs::path& folder_;
  const LoadOptions& options_;
  std::vector<Object> objects_;
  std::vector<Source> sources_;
  std::unordered_map<std::string, std::vector<std::size_t>> names_;
  std::unordered_map<std::string, std::size_t> fileSources_;  ///< by path and material
};

}  // namespace

void readObjects(const Reader& r, Scene& scene, const json& objects,
                 const std::map<std::string, int>& materials, const fs::path& folder,
                 const LoadOptions& options) {
  if (!objects.is_array()) r.fail("objects", "expected an array");
  ObjectReader(r, scene, materials, folder, options).run(objects);
}

}  // namespace kdtrace::jsonscene
