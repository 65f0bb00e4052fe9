#include "scene/gltf_json_text.h"

#include <array>
#include <cstdint>
#include <fstream>
#include <iterator>

#include "kdtrace/error.h"

namespace kdtrace {

namespace {

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

/// The 12-byte header then the JSON chunk's 8-byte header and text; the BIN chunk, if any,
/// follows the JSON chunk.
GltfJsonText readGlb(const std::filesystem::path& file) {
  const std::string where = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(where, "cannot open file");
  std::array<unsigned char, 20> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  const std::uintmax_t size = std::filesystem::file_size(file);
  if (in.gcount() < 12 || le32(head.data()) != kMagic)
    throw InputError(where, "GLB header: not a binary glTF file (no \"glTF\" magic)");
  if (le32(head.data() + 4) != 2)
    throw InputError(
        where, "GLB header: version " + std::to_string(le32(head.data() + 4)) + ", expected 2");
  const std::uint32_t length = le32(head.data() + 8);
  if (length > size || in.gcount() < 20)
    throw InputError(where, "GLB header: length " + std::to_string(length) + " but the file has " +
                                std::to_string(size) + " bytes");
  const std::uint32_t jsonLength = le32(head.data() + 12);
  if (le32(head.data() + 16) != kJsonChunk)
    throw InputError(where, "GLB: the first chunk is not JSON");
  if (jsonLength > length - 20)
    throw InputError(where, "GLB: the JSON chunk runs past the end of the file");
  GltfJsonText out;
  out.json.resize(jsonLength);
  in.read(out.json.data(), jsonLength);
  if (std::uint32_t(in.gcount()) != jsonLength)
    throw InputError(where, "GLB: the JSON chunk could not be read");
  // Chunks are 4-byte aligned; the next one starts after the JSON chunk's padding.
  const std::uint64_t next = 20 + ((std::uint64_t(jsonLength) + 3) & ~std::uint64_t(3));
  if (next + 8 <= length) {
    std::array<unsigned char, 8> chunk{};
    in.seekg(std::streamoff(next));
    in.read(reinterpret_cast<char*>(chunk.data()), chunk.size());
    out.hasBinaryChunk = in.gcount() == 8 && le32(chunk.data() + 4) == kBinChunk;
  }
  return out;
}

}  // namespace

GltfJsonText readGltfJsonText(const std::filesystem::path& file, bool binary) {
  // As GltfFileGuard caps every file a glTF file names.
  if (std::filesystem::file_size(file) > (std::uintmax_t(512) << 20))
    throw InputError(file.string(), "is larger than 512 MiB: refused");
  if (binary) return readGlb(file);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open file");
  GltfJsonText out;
  out.json.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return out;
}

}  // namespace kdtrace
