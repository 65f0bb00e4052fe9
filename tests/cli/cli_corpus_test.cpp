// Debian's assimp-testmodels (glTF 2.0, glTF 1.0 and OBJ files made to test importers, broken ones
// included), each rendered at 32x32 through the CLI: every file renders (exit 0, an image) or is
// refused (exit 2, one line "kdtrace: error: FILE: ...", no image); a crash, a hang past the
// per-file limit or any other exit code fails. Skipped where the package is not installed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>

#include "cli_runner.h"

namespace kdtrace {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::TempDir;

const fs::path kCorpus = "/usr/share/assimp/models";

std::vector<fs::path> corpusFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(kCorpus)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return c | 0x20; });
    if (e.is_regular_file() && (ext == ".gltf" || ext == ".glb" || ext == ".obj"))
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Sanitizer builds run slower: KDTRACE_TEST_TIME_SCALE stretches the per-file limit.
int perFileSeconds() {
  const char* scale = std::getenv("KDTRACE_TEST_TIME_SCALE");
  return 20 * std::max(1, scale ? std::atoi(scale) : 1);
}

/// The CLI under coreutils `timeout`: exit 124 (or 137 after the KILL) when it runs too long.
CliResult renderWithin(const fs::path& file, const fs::path& out, int seconds) {
  CliResult result;
  const std::string command = "timeout -k 5 " + std::to_string(seconds) + " " + KDTRACE_CLI +
                              " render '" + file.string() + "' --width 32 --height 32 -o '" +
                              out.string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) result.output += buffer;
  const int status = pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

std::vector<std::string> errorLines(const std::string& output) {
  std::vector<std::string> lines;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("kdtrace: warning: ", 0) != 0) lines.push_back(line);
  return lines;
}

/// The reason of a refusal, for the table: the message without the file name.
std::string reasonOf(const std::string& line, const fs::path& file) {
  const std::string head = "kdtrace: error: " + file.string() + ": ";
  return line.rfind(head, 0) == 0 ? line.substr(head.size()) : line;
}

TEST(CliCorpus, EveryAssimpTestModelRendersOrIsRefusedWithOneLine) {
  if (!fs::is_directory(kCorpus)) GTEST_SKIP() << kCorpus << " absent (assimp-testmodels)";
  const std::vector<fs::path> files = corpusFiles();
  ASSERT_FALSE(files.empty());
  TempDir dir("corpus");
  const fs::path out = dir.path() / "out.png";
  const int limit = perFileSeconds();
  int rendered = 0, refused = 0;
  for (const fs::path& file : files) {
    fs::remove(out);
    const CliResult r = renderWithin(file, out, limit);
    const std::vector<std::string> lines = errorLines(r.output);
    if (r.exitCode == 0) {
      ++rendered;
      EXPECT_TRUE(fs::exists(out)) << file << ": exit 0 without an image\n" << r.output;
      std::printf("rendered  %s\n", file.c_str());
    } else if (r.exitCode == 2) {
      ++refused;
      EXPECT_FALSE(fs::exists(out)) << file << ": refused, yet wrote an image";
      ASSERT_EQ(lines.size(), 1u) << file << ": a refusal is one line\n" << r.output;
      EXPECT_EQ(lines[0].rfind("kdtrace: error: " + file.string() + ": ", 0), 0u)
          << file << ": the refusal does not name the file\n"
          << r.output;
      std::printf("refused   %s: %s\n", file.c_str(), reasonOf(lines[0], file).c_str());
    } else {
      ADD_FAILURE() << file << ": exit " << r.exitCode
                    << (r.exitCode == 124 || r.exitCode == 137 ? " (ran past the limit)" : "")
                    << "\n"
                    << r.output;
    }
  }
  std::printf("corpus: %zu files, %d rendered, %d refused, limit %d s per file\n", files.size(),
              rendered, refused, limit);
}

}  // namespace
}  // namespace kdtrace
