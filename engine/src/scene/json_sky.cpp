#include <array>

#include "kdtrace/image_io.h"
#include "scene/json_parts.h"
#include "scene/referenced_file.h"

namespace kdtrace::jsonscene {
namespace {

namespace fs = std::filesystem;

Texture readSkyImage(const Reader& r, const json& j, const std::string& w, const fs::path& folder,
                     Texture::Wrap wrapS, Texture::Wrap wrapT) {
  const fs::path file = resolveReference(r.file(), w, folder, r.string(j, w), Reach::Anywhere);
  try {
    Texture t = readTexture(file);
    t.wrapS = wrapS;
    t.wrapT = wrapT;
    return t;
  } catch (const InputError& e) {
    r.fail(w, e.what());
  }
}

/// The face turned clockwise by `quarters` quarter turns (faces are square).
Texture rotateClockwise(const Texture& t, int quarters) {
  Texture out = t;
  for (int q = 0; q < quarters; ++q) {
    const Texture in = out;
    const int n = in.width;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        out.texels[std::size_t(y) * std::size_t(n) + std::size_t(x)] =
            in.texels[std::size_t(n - 1 - x) * std::size_t(n) + std::size_t(y)];
  }
  return out;
}

/// "rotate": {"py": 90, ...}: clockwise turns of faces whose maker put their top elsewhere.
void rotateFaces(const Reader& r, const json& j, Sky& sky) {
  const std::string w = "sky.rotate";
  r.keys(j, w, {"px", "nx", "py", "ny", "pz", "nz"});
  static constexpr std::array<const char*, 6> names{"px", "nx", "py", "ny", "pz", "nz"};
  for (std::size_t f = 0; f < 6; ++f) {
    const json* v = find(j, names[f]);
    if (!v) continue;
    const int degrees = r.integer(*v, w + "." + names[f]);
    if (degrees % 90 != 0 || degrees < 0 || degrees >= 360)
      r.fail(w + "." + names[f], "must be 0, 90, 180 or 270");
    sky.images[f] = rotateClockwise(sky.images[f], degrees / 90);
  }
}

void readCubeFaces(const Reader& r, const json& j, const fs::path& folder, Sky& sky) {
  const std::string w = "sky.faces";
  static constexpr std::array<const char*, 6> names{"px", "nx", "py", "ny", "pz", "nz"};
  r.keys(j, w, {"px", "nx", "py", "ny", "pz", "nz"});
  for (const char* name : names) {
    const std::string at = w + "." + name;
    sky.images.push_back(readSkyImage(r, r.required(j, name, w), at, folder,
                                      Texture::Wrap::ClampToEdge, Texture::Wrap::ClampToEdge));
    const Texture& t = sky.images.back();
    // An OpenGL cube map needs square faces of one size; the tracer keeps to the same rule.
    if (t.width != t.height || t.width != sky.images.front().width)
      r.fail(at, "cube faces must be square and all of one size (face " + std::to_string(t.width) +
                     "x" + std::to_string(t.height) + ", first face " +
                     std::to_string(sky.images.front().width) + ")");
  }
}

void readProcedural(const Reader& r, const json& j, Sky& sky) {
  const std::string w = "sky";
  if (const json* v = find(j, "zenith")) sky.zenith = r.colour(*v, w + ".zenith");
  if (const json* v = find(j, "horizon")) sky.horizon = r.colour(*v, w + ".horizon");
  if (const json* v = find(j, "ground")) sky.ground = r.colour(*v, w + ".ground");
  if (const json* v = find(j, "sun_colour")) sky.sunColour = r.colour(*v, w + ".sun_colour");
  if (const json* v = find(j, "sun_direction")) {
    const glm::vec3 d = r.vec<3>(*v, w + ".sun_direction");
    if (!(glm::length(d) > 0.0f)) r.fail(w + ".sun_direction", "must not be zero");
    sky.sunDirection = glm::normalize(d);
  }
  if (const json* v = find(j, "sun_size")) {
    sky.sunAngularRadius = r.number(*v, w + ".sun_size");
    if (!(sky.sunAngularRadius >= 0.0f && sky.sunAngularRadius <= 90.0f))
      r.fail(w + ".sun_size", "must be in [0, 90] degrees");
  }
}

}  // namespace

Sky readSky(const Reader& r, const json& j, const fs::path& folder) {
  if (!j.is_object()) r.fail("sky", "expected an object, got " + std::string(j.type_name()));
  const std::string type = r.string(r.required(j, "type", "sky"), "sky.type");
  Sky sky;
  if (type == "cube") {
    r.keys(j, "sky", {"type", "faces", "left_handed", "rotate"});
    sky.type = Sky::Type::Cube;
    if (const json* v = find(j, "left_handed")) {
      if (!v->is_boolean()) r.fail("sky.left_handed", "expected true or false");
      sky.leftHanded = v->get<bool>();
    }
    readCubeFaces(r, r.required(j, "faces", "sky"), folder, sky);
    if (const json* v = find(j, "rotate")) rotateFaces(r, *v, sky);
  } else if (type == "equirect") {
    r.keys(j, "sky", {"type", "image"});
    sky.type = Sky::Type::Equirect;
    sky.images.push_back(readSkyImage(r, r.required(j, "image", "sky"), "sky.image", folder,
                                      Texture::Wrap::Repeat, Texture::Wrap::ClampToEdge));
  } else if (type == "procedural") {
    r.keys(j, "sky",
           {"type", "zenith", "horizon", "ground", "sun_direction", "sun_colour", "sun_size"});
    sky.type = Sky::Type::Procedural;
    readProcedural(r, j, sky);
  } else {
    r.fail("sky.type", "unknown sky type \"" + type + "\" (cube, equirect, procedural)");
  }
  return sky;
}

}  // namespace kdtrace::jsonscene
