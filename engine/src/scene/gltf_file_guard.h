// The files a glTF file may make us read. tinygltf 2.7 opens any URI it is given
// (`../../etc/hostname`, `/etc/passwd`) with no size cap, so every file it asks for passes through
// here: only plain relative paths that stay inside the glTF file's folder (symbolic links
// resolved) and are at most 512 MiB are served.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace kdtrace {

class GltfFileGuard {
 public:
  static constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(512) << 20;

  /// `root`: the glTF file's folder, absolute and lexically normal. tinygltf joins it and a URI
  /// with "/", and asks for that path.
  explicit GltfFileGuard(std::filesystem::path root) : root_(std::move(root)) {}

  /// Why `path` may not be opened (escapeProblem's reasons, a URI scheme, not under the root),
  /// or empty.
  std::string problem(const std::string& path) const;
  /// Whether `path` may be opened; records the first refusal otherwise.
  bool allowed(const std::string& path);
  /// Reads an allowed file whole; false (with a refusal recorded) otherwise.
  bool read(const std::string& path, std::vector<unsigned char>& out);

  /// The first refusal ("URI "x" escapes the folder ...: refused"), or empty. A load fails with it
  /// even where tinygltf would only have warned (as it does for images).
  const std::string& refusal() const { return refusal_; }

 private:
  bool refuse(const std::string& what, const std::string& why);
  std::string relative(const std::string& path) const;

  std::filesystem::path root_;
  std::string refusal_;
};

/// Whether `s` starts with an RFC 3986 scheme (`http:`, `file:`).
bool hasUriScheme(const std::string& s);

/// `%20`-style escapes in a relative URI, decoded.
std::string decodeUri(const std::string& uri);

}  // namespace kdtrace
