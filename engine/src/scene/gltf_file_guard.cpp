#include "scene/gltf_file_guard.h"

#include <cctype>
#include <cstdio>

#include "scene/referenced_file.h"

namespace kdtrace {

namespace fs = std::filesystem;

std::string GltfFileGuard::relative(const std::string& path) const {
  const std::string prefix = root_.string() + "/";
  return path.compare(0, prefix.size(), prefix) == 0 ? path.substr(prefix.size()) : path;
}

std::string GltfFileGuard::problem(const std::string& path) const {
  const std::string prefix = root_.string() + "/";
  if (path.compare(0, prefix.size(), prefix) != 0)
    return "is outside the folder " + root_.string() + ": refused";
  const std::string rel = path.substr(prefix.size());
  if (rel.empty() || rel[0] == '\\') return "is not a relative path: refused";
  if (hasUriScheme(rel)) return "has a URI scheme (only data: is read): refused";
  return escapeProblem(root_, rel);
}

bool GltfFileGuard::allowed(const std::string& path) {
  const std::string why = problem(path);
  return why.empty() || refuse(relative(path), why);
}

bool GltfFileGuard::read(const std::string& path, std::vector<unsigned char>& out) {
  if (!allowed(path)) return false;
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return refuse(path, "cannot be read: refused");
  if (size > kMaxFileBytes) return refuse(path, "is larger than 512 MiB: refused");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return refuse(path, "cannot be opened: refused");
  out.resize(size);
  const bool ok = std::fread(out.data(), 1, size, f) == size;
  std::fclose(f);
  return ok || refuse(path, "could not be read completely: refused");
}

bool GltfFileGuard::refuse(const std::string& what, const std::string& why) {
  if (refusal_.empty()) refusal_ = "URI \"" + what + "\" " + why;
  return false;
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
