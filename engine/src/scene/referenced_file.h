// Why a file cannot be read, in words: every loader asks here, for the file it is given and for
// each file that file names (glTF buffers and images, OBJ mtllib and map_Kd, JSON meshes,
// textures, height maps and sky faces), so that a missing file is "not found", an escape is an
// escape and a folder is a folder, whichever loader meets it.
#pragma once

#include <filesystem>
#include <string>

namespace kdtrace {

/// What is wrong with reading `path` as a file: "not found", "is a directory, not a regular
/// file", "is a named pipe (FIFO), not a regular file", ...; empty for a regular file (symbolic
/// links followed).
std::string fileProblem(const std::filesystem::path& path);

/// Throws InputError naming `path` unless it is a regular file (a FIFO or a device would block the
/// reader, a folder cannot be read).
void requireRegularFile(const std::filesystem::path& path);

/// Whether a reference must stay inside the folder of the file that makes it. Files from anywhere
/// (glTF, OBJ, MTL) are confined; a JSON scene is the user's own and may point anywhere.
enum class Reach { InsideFolder, Anywhere };

/// `reference` (a path written in a file in `folder`) resolved against `folder`, absolute and
/// lexically normal. Throws InputError naming `file` and `label "reference"` with the reason it
/// cannot be read: not found (with the resolved path), not a regular file (which kind, with the
/// path), or, for Reach::InsideFolder, an absolute path or one that leads outside `folder` (by
/// `..` or a symbolic link).
std::filesystem::path resolveReference(const std::string& file, const std::string& label,
                                       const std::filesystem::path& folder,
                                       const std::string& reference, Reach reach);

/// The reason `reference` would leave `folder` (absolute, `..`, symbolic link), ending in
/// "refused"; empty when it stays inside.
std::string escapeProblem(const std::filesystem::path& folder, const std::string& reference);

}  // namespace kdtrace
