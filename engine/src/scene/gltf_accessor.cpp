#include "scene/gltf_accessor.h"

#include <cstring>

#include "kdtrace/error.h"

namespace kdtrace::gltf {

int componentBytes(int componentType) {
  switch (componentType) {
    case kByte:
    case kUnsignedByte:
      return 1;
    case kShort:
    case kUnsignedShort:
      return 2;
    case kUnsignedInt:
    case kFloat:
      return 4;
    default:
      return 0;
  }
}

namespace {

template <class T>
T load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;  // little-endian, as glTF is
}

std::uint32_t unsignedAt(const unsigned char* p, int type) {
  switch (type) {
    case kUnsignedByte:
      return load<std::uint8_t>(p);
    case kUnsignedShort:
      return load<std::uint16_t>(p);
    default:
      return load<std::uint32_t>(p);
  }
}

}  // namespace

float AccessorView::component(std::size_t i, int c) const {
  const unsigned char* p = data + i * stride + std::size_t(c) * componentBytes(componentType);
  switch (componentType) {
    case kFloat:
      return load<float>(p);
    case kUnsignedByte:
      return load<std::uint8_t>(p) / 255.0f;
    case kUnsignedShort:
      return load<std::uint16_t>(p) / 65535.0f;
    default:
      return 0.0f;
  }
}

std::uint32_t AccessorView::index(std::size_t i) const {
  return unsignedAt(data + i * stride, componentType);
}

AccessorView applySparse(const AccessorView& base, const unsigned char* indices, int indexType,
                         const unsigned char* values, std::size_t count, const std::string& where) {
  const std::size_t elem = base.elementBytes();
  constexpr std::size_t kMaxBytes = std::size_t(512) << 20;
  if (elem == 0 || base.count > kMaxBytes / elem)
    throw InputError(where, std::to_string(base.count) +
                                " elements: a dense copy larger than "
                                "512 MiB: refused");
  auto dense = std::make_shared<std::vector<unsigned char>>(base.count * elem, 0);
  if (base.data)
    for (std::size_t i = 0; i < base.count; ++i)
      std::memcpy(dense->data() + i * elem, base.data + i * base.stride, elem);
  const std::size_t indexBytes = std::size_t(componentBytes(indexType));
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t target = unsignedAt(indices + k * indexBytes, indexType);
    if (target >= base.count)
      throw InputError(where, "sparse index " + std::to_string(target) + " out of range (" +
                                  std::to_string(base.count) + " elements)");
    std::memcpy(dense->data() + std::size_t(target) * elem, values + k * elem, elem);
  }
  AccessorView out = base;
  out.owned = dense;
  out.data = dense->data();
  out.stride = elem;
  return out;
}

std::vector<glm::uvec3> primitiveTriangles(const std::vector<std::uint32_t>& idx, int mode) {
  std::vector<glm::uvec3> tris;
  if (mode == 4) {
    for (std::size_t i = 0; i + 2 < idx.size(); i += 3)
      tris.push_back({idx[i], idx[i + 1], idx[i + 2]});
  } else if (mode == 5) {
    for (std::size_t i = 0; i + 2 < idx.size(); ++i)
      tris.push_back(i % 2 ? glm::uvec3(idx[i + 1], idx[i], idx[i + 2])
                           : glm::uvec3(idx[i], idx[i + 1], idx[i + 2]));
  } else if (mode == 6) {
    for (std::size_t i = 1; i + 1 < idx.size(); ++i) tris.push_back({idx[0], idx[i], idx[i + 1]});
  }
  return tris;
}

}  // namespace kdtrace::gltf
