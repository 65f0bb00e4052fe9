// The only file that includes OpenImageIO.
#include "kdtrace/image_io.h"

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "kdtrace/error.h"

namespace kdtrace {
namespace {

constexpr long long kMaxTextureSide = 16384;
constexpr long long kMaxPartSide = 65536;  ///< the renderer's largest image side

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// sRGB transfer function (IEC 61966-2-1), encoded [0,1] -> linear.
float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

/// "<stem>.tmp-<pid>-<n><ext>" beside the target: same folder (so rename is atomic), same
/// extension (so OpenImageIO picks the same format), unique per process and call.
std::filesystem::path temporaryPath(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  const std::string name = path.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter.fetch_add(1)) + path.extension().string();
  return path.parent_path() / name;
}

std::vector<std::uint8_t> pngPixels(const Image& image) {
  std::vector<std::uint8_t> out(image.rgb.size() * 3);
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = linearToSrgb8(image.rgb[i][c]);
  return out;
}

/// One EXR pixel in OpenImageIO's native layout for the spec's per-channel formats.
struct ExrAovPixel {
  float r, g, b, z, nx, ny, nz;
  std::uint32_t id, instance;
};
static_assert(sizeof(ExrAovPixel) == 36);

/// Where `image` lies in the picture: the EXR data window inside the display window.
struct Frame {
  int x = 0, y = 0, fullWidth = 0, fullHeight = 0;
};

void writeWithOiio(const std::filesystem::path& file, const Image& image, bool png,
                   const Frame& frame) {
  const bool aovs = !png && !image.depth.empty();
  OIIO::ImageSpec spec(image.width, image.height, aovs ? 9 : 3,
                       png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  spec.x = frame.x;
  spec.y = frame.y;
  spec.full_width = frame.fullWidth;
  spec.full_height = frame.fullHeight;
  std::vector<std::uint8_t> bytes;
  std::vector<ExrAovPixel> aovPixels;
  const void* data = image.rgb.data();
  OIIO::TypeDesc format = OIIO::TypeDesc::FLOAT;
  if (png) {
    bytes = pngPixels(image);
    data = bytes.data();
    format = OIIO::TypeDesc::UINT8;
  } else if (aovs) {
    spec.channelnames = {"R", "G", "B", "Z", "N.X", "N.Y", "N.Z", "id", "instance"};
    spec.channelformats.assign(9, OIIO::TypeDesc::FLOAT);
    spec.channelformats[7] = spec.channelformats[8] = OIIO::TypeDesc::UINT32;
    spec.z_channel = 3;
    aovPixels.resize(image.rgb.size());
    for (std::size_t i = 0; i < image.rgb.size(); ++i) {
      const glm::vec3 c = image.rgb[i], n = image.normal[i];
      aovPixels[i] = {
          c.x, c.y, c.z, image.depth[i], n.x, n.y, n.z, image.primId[i], image.instanceId[i]};
    }
    data = aovPixels.data();
    format = OIIO::TypeDesc::UNKNOWN;  // native per-channel formats
  }
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out) throw std::runtime_error("cannot create a writer: " + OIIO::geterror());
  if (!out->open(file.string(), spec) || !out->write_image(format, data) || !out->close())
    throw std::runtime_error("cannot write " + file.string() + ": " + out->geterror());
}

struct RawImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> values;  ///< channels per pixel, linear
  std::vector<std::string> names;
  bool encoded = false;  ///< integer format: values are still sRGB-encoded
};

std::unique_ptr<OIIO::ImageInput> openInput(const std::filesystem::path& path) {
  // Texture colour must not be premultiplied by its (dropped) alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path.string(), &config);
  if (!in) throw InputError(path.string(), "cannot read image: " + OIIO::geterror());
  return in;
}

RawImage readRaw(OIIO::ImageInput& in, const std::filesystem::path& path,
                 long long maxSide = kMaxTextureSide) {
  const OIIO::ImageSpec& spec = in.spec();
  RawImage raw;
  raw.width = spec.width;
  raw.height = spec.height;
  raw.channels = spec.nchannels;
  raw.names = spec.channelnames;
  if (raw.width <= 0 || raw.height <= 0 || raw.channels <= 0)
    throw InputError(path.string(), "image has no pixels");
  if (raw.width > maxSide || raw.height > maxSide)
    throw InputError(path.string(), "image of " + std::to_string(raw.width) + "x" +
                                        std::to_string(raw.height) + " exceeds " +
                                        std::to_string(maxSide) + "x" + std::to_string(maxSide));
  const OIIO::TypeDesc::BASETYPE base = OIIO::TypeDesc::BASETYPE(spec.format.basetype);
  raw.encoded = !(base == OIIO::TypeDesc::HALF || base == OIIO::TypeDesc::FLOAT ||
                  base == OIIO::TypeDesc::DOUBLE);
  raw.values.resize(std::size_t(raw.width) * raw.height * raw.channels);
  if (!in.read_image(0, 0, 0, raw.channels, OIIO::TypeDesc::FLOAT, raw.values.data()))
    throw InputError(path.string(), "cannot read pixels: " + in.geterror());
  return raw;
}

/// RGB from 1-2 channels (grey, grey + alpha), 3 (RGB) or 4+ (RGBA...: the rest dropped).
std::vector<glm::vec3> rgbOf(const RawImage& raw, bool decode = true) {
  std::vector<glm::vec3> rgb(std::size_t(raw.width) * raw.height);
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    const float* p = &raw.values[i * raw.channels];
    glm::vec3 c = raw.channels < 3 ? glm::vec3(p[0]) : glm::vec3(p[0], p[1], p[2]);
    if (raw.encoded && decode) c = {srgbToLinear(c.x), srgbToLinear(c.y), srgbToLinear(c.z)};
    rgb[i] = c;
  }
  return rgb;
}

int channelIndex(const RawImage& raw, const std::string& name) {
  const auto it = std::find(raw.names.begin(), raw.names.end(), name);
  return it == raw.names.end() ? -1 : int(it - raw.names.begin());
}

/// Fills the AOVs when the file has all their channels (as writeImage writes them).
void readAovs(OIIO::ImageInput& in, const RawImage& raw, const std::filesystem::path& path,
              Image& image) {
  const int z = channelIndex(raw, "Z"), nx = channelIndex(raw, "N.X"),
            ny = channelIndex(raw, "N.Y"), nz = channelIndex(raw, "N.Z"),
            id = channelIndex(raw, "id"), instance = channelIndex(raw, "instance");
  if (z < 0 || nx < 0 || ny < 0 || nz < 0 || id < 0 || instance < 0) return;
  const std::size_t n = image.rgb.size();
  image.depth.resize(n);
  image.normal.resize(n);
  image.primId.resize(n);
  image.instanceId.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = &raw.values[i * raw.channels];
    image.depth[i] = p[z];
    image.normal[i] = {p[nx], p[ny], p[nz]};
  }
  // Read as float the id would be normalised by 2^32 - 1; read it in its own type.
  if (!in.read_image(0, 0, id, id + 1, OIIO::TypeDesc::UINT32, image.primId.data()))
    throw InputError(path.string(), "cannot read the id channel: " + in.geterror());
  if (!in.read_image(0, 0, instance, instance + 1, OIIO::TypeDesc::UINT32, image.instanceId.data()))
    throw InputError(path.string(), "cannot read the instance channel: " + in.geterror());
}

}  // namespace

std::uint8_t linearToSrgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // also NaN
  if (linear >= 1.0f) return 255;
  const float s =
      linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  return std::uint8_t(std::lround(s * 255.0f));
}

std::uint32_t packRgba8(glm::vec3 linear) {
  return std::uint32_t(linearToSrgb8(linear.x)) | (std::uint32_t(linearToSrgb8(linear.y)) << 8) |
         (std::uint32_t(linearToSrgb8(linear.z)) << 16) | 0xFF000000u;
}

namespace {

/// Writes through a temporary beside `path`, renamed at the end: no half-written file is left.
void writeAtomically(const std::filesystem::path& path, const Image& image, bool png,
                     const Frame& frame) {
  const std::filesystem::path temp = temporaryPath(path);
  try {
    writeWithOiio(temp, image, png, frame);
    std::filesystem::rename(temp, path);
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw InputError(path.string(), e.what());
  }
}

/// The `window` of `image` as an image of its own, AOVs included.
Image windowOf(const Image& image, const TileRect& w) {
  Image out;
  out.width = w.x1 - w.x0;
  out.height = w.y1 - w.y0;
  const bool aovs = !image.depth.empty();
  for (int y = w.y0; y < w.y1; ++y) {
    const std::size_t row = std::size_t(y) * image.width;
    const auto first = std::ptrdiff_t(row + w.x0), last = std::ptrdiff_t(row + w.x1);
    out.rgb.insert(out.rgb.end(), image.rgb.begin() + first, image.rgb.begin() + last);
    if (!aovs) continue;
    out.depth.insert(out.depth.end(), image.depth.begin() + first, image.depth.begin() + last);
    out.normal.insert(out.normal.end(), image.normal.begin() + first, image.normal.begin() + last);
    out.primId.insert(out.primId.end(), image.primId.begin() + first, image.primId.begin() + last);
    out.instanceId.insert(out.instanceId.end(), image.instanceId.begin() + first,
                          image.instanceId.begin() + last);
  }
  return out;
}

}  // namespace

void writeImage(const std::filesystem::path& path, const Image& image) {
  const std::string ext = lowerExtension(path);
  if (ext != ".png" && ext != ".exr")
    throw InputError(path.string(), "unknown image format '" + ext + "' (use .png or .exr)");
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != std::size_t(image.width) * image.height)
    throw InputError(path.string(), "image has no or inconsistent pixels");
  if (!image.depth.empty() &&
      (image.depth.size() != image.rgb.size() || image.normal.size() != image.rgb.size() ||
       image.primId.size() != image.rgb.size() || image.instanceId.size() != image.rgb.size()))
    throw InputError(path.string(), "image has AOVs of inconsistent sizes");
  writeAtomically(path, image, ext == ".png", {0, 0, image.width, image.height});
}

void writeImagePart(const std::filesystem::path& path, const Image& image, const TileRect& window) {
  if (lowerExtension(path) != ".exr")
    throw InputError(path.string(), "a part of an image must be written as .exr (float, exact)");
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != std::size_t(image.width) * image.height)
    throw InputError(path.string(), "image has no or inconsistent pixels");
  if (window.empty() || window.x0 < 0 || window.y0 < 0 || window.x1 > image.width ||
      window.y1 > image.height)
    throw InputError(path.string(), "the part's window lies outside the image");
  writeAtomically(path, windowOf(image, window), false,
                  {window.x0, window.y0, image.width, image.height});
}

ImagePart readImagePart(const std::filesystem::path& path) {
  auto in = openInput(path);
  const OIIO::ImageSpec& spec = in->spec();
  const RawImage raw = readRaw(*in, path, kMaxPartSide);
  ImagePart part;
  part.fullWidth = spec.full_width;
  part.fullHeight = spec.full_height;
  part.window = {spec.x, spec.y, spec.x + raw.width, spec.y + raw.height};
  if (spec.full_x != 0 || spec.full_y != 0 || part.window.x0 < 0 || part.window.y0 < 0 ||
      part.window.x1 > part.fullWidth || part.window.y1 > part.fullHeight)
    throw InputError(path.string(), "its data window does not lie inside a display window at 0,0");
  part.pixels.width = raw.width;
  part.pixels.height = raw.height;
  part.pixels.rgb = rgbOf(raw);
  readAovs(*in, raw, path, part.pixels);
  return part;
}

Texture readTexture(const std::filesystem::path& path, bool linear) {
  auto in = openInput(path);
  const RawImage raw = readRaw(*in, path);
  Texture tex;
  tex.name = path.string();
  tex.width = raw.width;
  tex.height = raw.height;
  tex.texels = rgbOf(raw, !linear);
  tex.linear = linear;
  return tex;
}

Image readImage(const std::filesystem::path& path) {
  auto in = openInput(path);
  const RawImage raw = readRaw(*in, path);
  Image image;
  image.width = raw.width;
  image.height = raw.height;
  image.rgb = rgbOf(raw);
  readAovs(*in, raw, path, image);
  return image;
}

}  // namespace kdtrace
