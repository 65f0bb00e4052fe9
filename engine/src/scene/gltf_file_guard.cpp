#include "scene/gltf_file_guard.h"

#include <cctype>
#include <cstdio>

namespace kdtrace {

namespace fs = std::filesystem;

namespace {

/// Whether `p` (relative, lexically normal) climbs above its base.
bool climbs(const fs::path& p) {
  return p.empty() || *p.begin() == "..";
}

/// RFC 3986 scheme: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) followed by ':'.
bool hasUriScheme(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c == ':') return true;
    if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return false;
  }
  return false;
}

}  // namespace

bool GltfFileGuard::allowed(const std::string& path) {
  const std::string prefix = root_.string() + "/";
  if (path.compare(0, prefix.size(), prefix) != 0) return refuse(path, "is outside the folder");
  const std::string rel = path.substr(prefix.size());
  if (rel.empty() || rel[0] == '/' || rel[0] == '\\') return refuse(rel, "is an absolute path");
  if (hasUriScheme(rel)) return refuse(rel, "has a URI scheme (only data: is read)");
  const fs::path normal = (root_ / rel).lexically_normal();
  if (climbs(normal.lexically_relative(root_)))
    return refuse(rel, "escapes the glTF file's folder");
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(normal, ec);
  const fs::path realRoot = fs::weakly_canonical(root_, ec);
  if (ec || climbs(real.lexically_relative(realRoot)))
    return refuse(rel, "leads outside the glTF file's folder (symbolic link)");
  return true;
}

bool GltfFileGuard::read(const std::string& path, std::vector<unsigned char>& out) {
  if (!allowed(path)) return false;
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return refuse(path, "cannot be read");
  if (size > kMaxFileBytes) return refuse(path, "is larger than 512 MiB");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return refuse(path, "cannot be opened");
  out.resize(size);
  const bool ok = std::fread(out.data(), 1, size, f) == size;
  std::fclose(f);
  return ok || refuse(path, "could not be read completely");
}

bool GltfFileGuard::refuse(const std::string& what, const std::string& why) {
  if (refusal_.empty()) refusal_ = "URI \"" + what + "\" " + why + ": refused";
  return false;
}

std::string decodeUri(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uri[i + 1]) &&
        std::isxdigit(uri[i + 2])) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

}  // namespace kdtrace
