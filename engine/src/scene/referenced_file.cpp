#include "scene/referenced_file.h"

#include "kdtrace/error.h"

namespace kdtrace {

namespace fs = std::filesystem;

namespace {

const char* kindName(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::fifo:
      return "a named pipe (FIFO)";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a file of a known kind";
  }
}

/// Whether `p` (relative, lexically normal) climbs above its base.
bool climbs(const fs::path& p) {
  return p.empty() || *p.begin() == "..";
}

/// `folder` made absolute; the empty folder (of a file named without one) is the working folder,
/// which fs::absolute refuses to say.
fs::path absoluteFolder(const fs::path& folder) {
  return folder.empty() ? fs::current_path() : fs::absolute(folder);
}

}  // namespace

std::string fileProblem(const fs::path& path) {
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);  // follows symbolic links
  if (s.type() == fs::file_type::regular) return {};
  if (s.type() == fs::file_type::not_found) {
    std::error_code lec;
    return fs::is_symlink(fs::symlink_status(path, lec)) ? "not found (a dangling symbolic link)"
                                                         : "not found";
  }
  if (ec) return "cannot be examined: " + ec.message();
  return std::string("is ") + kindName(s.type()) + ", not a regular file";
}

void requireRegularFile(const fs::path& path) {
  if (const std::string why = fileProblem(path); !why.empty()) throw InputError(path.string(), why);
}

std::string escapeProblem(const fs::path& folder, const std::string& reference) {
  const fs::path ref(reference);
  const fs::path root = absoluteFolder(folder).lexically_normal();
  if (ref.is_absolute())
    return "is an absolute path; only paths inside the folder " + root.string() +
           " are read: refused";
  const fs::path target = (root / ref).lexically_normal();
  if (climbs(target.lexically_relative(root)))
    return "escapes the folder " + root.string() + ": refused";
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(target, ec), realRoot = fs::weakly_canonical(root, ec);
  if (ec || climbs(real.lexically_relative(realRoot)))
    return "escapes the folder " + root.string() + " through a symbolic link: refused";
  return {};
}

fs::path resolveReference(const std::string& file, const std::string& label, const fs::path& folder,
                          const std::string& reference, Reach reach) {
  const std::string what = label + " \"" + reference + "\"";
  if (reference.empty()) throw InputError(file, what + ": empty path");
  if (reach == Reach::InsideFolder)
    if (const std::string why = escapeProblem(folder, reference); !why.empty())
      throw InputError(file, what + " " + why);
  const fs::path resolved = (absoluteFolder(folder) / reference).lexically_normal();
  if (const std::string why = fileProblem(resolved); !why.empty())
    throw InputError(file, what + ": " + why + ": " + resolved.string());
  return resolved;
}

}  // namespace kdtrace
