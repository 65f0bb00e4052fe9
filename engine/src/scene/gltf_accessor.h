// glTF accessor data read through checked views (glTF 2.0 specification, "Accessors" and
// "Sparse Accessors"), without tinygltf: the loader checks each range against its buffer and
// hands the bytes here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace kdtrace::gltf {

enum ComponentType : int {
  kByte = 5120,
  kUnsignedByte = 5121,
  kShort = 5122,
  kUnsignedShort = 5123,
  kUnsignedInt = 5125,
  kFloat = 5126,
};

/// Bytes of one component (1, 2 or 4), 0 for an unknown type.
int componentBytes(int componentType);

/// A checked view of an accessor's elements: every offset it can produce lies inside its data.
struct AccessorView {
  const unsigned char* data = nullptr;
  std::size_t stride = 0, count = 0;
  int componentType = 0, components = 0;
  bool normalized = false;
  /// The dense copy that `data` points into, for an accessor with sparse values or no bufferView.
  std::shared_ptr<const std::vector<unsigned char>> owned;

  std::size_t elementBytes() const {
    return std::size_t(components) * componentBytes(componentType);
  }
  /// Component `c` of element `i`: floats as they are, unsigned byte/short normalised to [0, 1].
  float component(std::size_t i, int c) const;
  /// Element `i` of an index accessor (unsigned byte, short or int).
  std::uint32_t index(std::size_t i) const;
};

/// A dense, owned copy of `base` (zeros where base.data is null: an accessor without a bufferView)
/// in which the elements named by `count` tightly packed `indices` of type `indexType` are replaced
/// by the `count` tightly packed elements at `values`. Throws InputError naming `where` for an
/// index out of range or a copy larger than 512 MiB.
AccessorView applySparse(const AccessorView& base, const unsigned char* indices, int indexType,
                         const unsigned char* values, std::size_t count, const std::string& where);

/// The triangles of a primitive's vertex indices in glTF mode 4 (triangles), 5 (strip) or 6 (fan);
/// strip triangles keep the first one's winding. Indices are not range-checked here.
std::vector<glm::uvec3> primitiveTriangles(const std::vector<std::uint32_t>& idx, int mode);

}  // namespace kdtrace::gltf
