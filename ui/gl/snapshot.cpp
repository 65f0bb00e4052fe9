#include "gl/snapshot.h"

#include <cmath>

#include <stb_image_write.h>

#include "kdtrace/error.h"
#include "kdtrace/image_io.h"

namespace kdtrace::ui {

void writePackedPng(const std::filesystem::path& path, int width, int height,
                    const std::vector<std::uint32_t>& rgba) {
  std::vector<unsigned char> rgb(std::size_t(width) * std::size_t(height) * 3);
  for (std::size_t i = 0; i < rgba.size() && 3 * i + 2 < rgb.size(); ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + std::size_t(c)] = (rgba[i] >> (8 * c)) & 0xFFu;
  if (!stbi_write_png(path.string().c_str(), width, height, 3, rgb.data(), width * 3))
    throw InputError(path.string(), "cannot write PNG");
}

Image decodePacked(int width, int height, const std::vector<std::uint32_t>& rgba) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(rgba.size());
  const auto decode = [](std::uint32_t byte) {
    const float s = float(byte) / 255.0f;
    return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
  };
  for (std::size_t i = 0; i < rgba.size(); ++i)
    image.rgb[i] = {decode(rgba[i] & 0xFFu), decode((rgba[i] >> 8) & 0xFFu),
                    decode((rgba[i] >> 16) & 0xFFu)};
  return image;
}

void saveView(const std::filesystem::path& path, int width, int height,
              const std::vector<std::uint32_t>& rgba, const Image* linear) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") {
    writePackedPng(path, width, height, rgba);
  } else if (linear) {
    writeImage(path, *linear);
  } else {
    writeImage(path, decodePacked(width, height, rgba));
  }
}

}  // namespace kdtrace::ui
