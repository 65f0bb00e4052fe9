// Helpers for the loader tests: scratch files that show their content when a test fails.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "kdtrace/error.h"
#include "kdtrace/scene_loader.h"

namespace kdtrace::testing {

/// A folder of its own per test (the test name and the process id), removed at the end.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("kdtrace_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

  std::filesystem::path write(const std::string& name, const std::string& content) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }

 private:
  std::filesystem::path path_;
};

inline std::filesystem::path dataDir() {
  return std::filesystem::path(KDTRACE_TEST_DATA_DIR) / "loaders";
}
inline std::filesystem::path assetsDir() {
  return std::filesystem::path(KDTRACE_ASSETS_DIR);
}

/// Loads `file` and expects an InputError whose message names the file and contains every one of
/// `fragments`; returns the message (empty when nothing was thrown).
inline std::string expectInputError(const std::filesystem::path& file,
                                    const std::vector<std::string>& fragments,
                                    const LoadOptions& options = {}) {
  try {
    loadScene(file, options);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << "message: " << msg;
    for (const std::string& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << "expected \"" << f << "\" in: " << msg;
    return msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << file << ": expected InputError, got std::exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << file << ": loaded without an error";
  return {};
}

/// The message of the InputError that loading `file` throws, or "(loaded)" / "(other exception)
/// ...": for tests that check a message whole.
inline std::string loadErrorMessage(const std::filesystem::path& file,
                                    const LoadOptions& options = {}) {
  try {
    loadScene(file, options);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("(other exception) ") + e.what();
  }
  return "(loaded)";
}

/// Standard base64 (RFC 4648), for glTF data URIs built in a test.
inline std::string base64(const std::vector<unsigned char>& in) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const unsigned v = unsigned(in[i]) << 16 | (i + 1 < in.size() ? unsigned(in[i + 1]) << 8 : 0) |
                       (i + 2 < in.size() ? unsigned(in[i + 2]) : 0);
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += i + 1 < in.size() ? abc[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? abc[v & 63] : '=';
  }
  return out;
}

}  // namespace kdtrace::testing
