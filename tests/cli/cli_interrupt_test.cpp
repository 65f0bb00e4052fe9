// Ctrl-C during `kdtrace render`: the process stops within a second with exit code 130, writes
// nothing (or, with --save-partial, a valid image of the finished tiles), and never leaves a
// temporary file behind, even when a second SIGINT aborts it mid-write.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_runner.h"
#include "kdtrace/image_io.h"

extern char** environ;

namespace kdtrace::testing {
namespace {

using Clock = std::chrono::steady_clock;

/// The default scene at a size and sample count that takes far longer than the test waits.
std::vector<std::string> slowRender(const std::filesystem::path& out, bool savePartial) {
  std::vector<std::string> args{KDTRACE_CLI, "render", "--width", "1600", "--height",
                                "1200",      "--spp",  "64",      "-o",   out.string()};
  if (savePartial) args.push_back("--save-partial");
  return args;
}

struct Child {
  pid_t pid = -1;
  std::filesystem::path log;
};

/// The environment, with thread-leak reports turned off for a ThreadSanitizer build (other builds
/// ignore TSAN_OPTIONS) where `abortsAtOnce`: a SIGINT that ends kdtrace outright does so with
/// _exit from the signal handler, on purpose without joining threads, and TSan's exit code 66
/// for a thread that had just finished would replace the 130 under test (seen once in CI).
std::vector<std::string> childEnvironment(bool abortsAtOnce) {
  std::vector<std::string> env;
  std::string tsan = "TSAN_OPTIONS=report_thread_leaks=0";
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    if (abortsAtOnce && entry.rfind("TSAN_OPTIONS=", 0) == 0)
      tsan = entry + ":report_thread_leaks=0";
    else
      env.push_back(entry);
  }
  if (abortsAtOnce) env.push_back(tsan);
  return env;
}

Child spawn(const std::vector<std::string>& args, const std::filesystem::path& log,
            bool abortsAtOnce) {
  const std::vector<std::string> env = childEnvironment(abortsAtOnce);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (const std::string& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  Child child{-1, log};
  if (posix_spawn(&child.pid, argv[0], &actions, nullptr, argv.data(), envp.data()) != 0)
    child.pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return child;
}

/// Waits up to `limit`; kills the child (and reports -1) if it is still running then.
int waitFor(const Child& child, std::chrono::milliseconds limit) {
  const auto deadline = Clock::now() + limit;
  int status = 0;
  while (Clock::now() < deadline) {
    if (waitpid(child.pid, &status, WNOHANG) == child.pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(child.pid, SIGKILL);
  waitpid(child.pid, &status, 0);
  return -1;
}

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Names of files in `dir` that look like writeImage's temporaries.
std::string temporaries(const std::filesystem::path& dir) {
  std::string found;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos)
      found += e.path().filename().string() + " ";
  return found;
}

/// Waits until the child's log shows the first finished tile ("render:" progress line), so that
/// a signal is sure to find the render running however slowly the process started.
bool waitForRenderStart(const Child& child, std::chrono::seconds limit) {
  const auto deadline = Clock::now() + limit;
  while (Clock::now() < deadline) {
    if (readAll(child.log).find("render:") != std::string::npos) return true;
    int status = 0;
    if (waitpid(child.pid, &status, WNOHANG) == child.pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// The budget is one second on a normal build. Sanitizers slow the process and
/// ThreadSanitizer delays signal delivery to the next intercepted call, so scripts/sanitizers.sh
/// stretches every limit here by KDTRACE_TEST_TIME_SCALE (default 1).
double timeScale() {
  const char* v = std::getenv("KDTRACE_TEST_TIME_SCALE");
  const double scale = v ? std::atof(v) : 1.0;
  return scale >= 1.0 ? scale : 1.0;
}

std::chrono::milliseconds scaled(int ms) {
  return std::chrono::milliseconds(static_cast<long long>(ms * timeScale()));
}

/// What happens between the first SIGINT and the wait for the exit (e.g. a second SIGINT).
using AfterFirstSignal = std::function<void(const Child&)>;

/// Runs a slow render, sends SIGINT 0.5 s into the render, runs `after`, and returns the exit
/// code, which must come within a second of the first signal.
int interruptRender(const TempDir& dir, bool savePartial, const AfterFirstSignal& after,
                    std::string& log) {
  // Only a second signal (`after`) aborts at once; the first one's stop joins every thread.
  const Child child =
      spawn(slowRender(dir.path() / "out.png", savePartial), dir.path() / "log", after != nullptr);
  EXPECT_GT(child.pid, 0) << "cannot start " << KDTRACE_CLI;
  if (child.pid <= 0) return -1;
  EXPECT_TRUE(waitForRenderStart(child, std::chrono::seconds(60))) << readAll(child.log);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto sent = Clock::now();
  kill(child.pid, SIGINT);
  if (after) after(child);
  const int code = waitFor(child, scaled(3000));
  const double seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  log = readAll(child.log);
  std::filesystem::remove(child.log);
  EXPECT_LT(seconds, 1.0 * timeScale()) << "kdtrace took " << seconds << " s to stop after SIGINT\n"
                                        << log;
  return code;
}

std::string uniqueName(const std::string& name) {
  return name + "-" + std::to_string(getpid());
}

TEST(CliInterrupt, SigintStopsWithinASecondAndWritesNothing) {
  TempDir dir(uniqueName("sigint"));
  std::string log;
  EXPECT_EQ(interruptRender(dir, false, nullptr, log), 130) << log;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out.png")) << log;
  EXPECT_EQ(temporaries(dir.path()), "") << log;
  EXPECT_NE(log.find("interrupted"), std::string::npos) << log;
}

TEST(CliInterrupt, SigintWhileStartingWritesNothing) {
  // Before the render runs (libraries loading, scene loading, kd-tree build) nothing is written
  // yet, so the first SIGINT may end the process outright.
  TempDir dir(uniqueName("sigint-start"));
  const Child child = spawn(slowRender(dir.path() / "out.png", true), dir.path() / "log", true);
  ASSERT_GT(child.pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(child.pid, SIGINT);
  const int code = waitFor(child, scaled(1000));
  const std::string log = readAll(child.log);
  std::filesystem::remove(child.log);
  EXPECT_EQ(code, 130) << "(-1: still running a second after SIGINT)\n" << log;
  EXPECT_EQ(dir.fileCount(), 0u) << log;
}

TEST(CliInterrupt, SavePartialWritesAValidPngOfTheFinishedTiles) {
  TempDir dir(uniqueName("sigint-partial"));
  std::string log;
  EXPECT_EQ(interruptRender(dir, true, nullptr, log), 130) << log;
  const std::filesystem::path out = dir.path() / "out.png";
  ASSERT_TRUE(std::filesystem::exists(out)) << log;
  EXPECT_EQ(temporaries(dir.path()), "") << log;
  const Image image = readImage(out);
  ASSERT_EQ(image.width, 1600);
  ASSERT_EQ(image.height, 1200);
  std::size_t tiles = 0;
  ASSERT_EQ(std::sscanf(log.c_str() + log.find("wrote the "), "wrote the %zu", &tiles), 1) << log;
  std::size_t lit = 0;
  for (const glm::vec3& c : image.rgb) lit += c != glm::vec3(0.0f);
  // Unfinished tiles are black (the default scene has no black pixel: ambient light, blue sky).
  EXPECT_LT(lit, image.rgb.size()) << "an interrupted render should leave black tiles\n" << log;
  EXPECT_LE(lit, tiles * 32 * 32) << "pixels outside the " << tiles << " finished tiles\n" << log;
  EXPECT_GT(tiles, 0u) << log;  // SIGINT came 0.5 s after the first tile
  EXPECT_GT(lit, 0u) << log;
}

void expectAbortLeavesNoTemporary(const std::string& what, const AfterFirstSignal& second) {
  TempDir dir(uniqueName("sigint-twice"));
  std::string log;
  EXPECT_EQ(interruptRender(dir, true, second, log), 130) << what << "\n" << log;
  EXPECT_EQ(temporaries(dir.path()), "") << what << "\n" << log;
  const std::filesystem::path out = dir.path() / "out.png";
  if (std::filesystem::exists(out)) {
    EXPECT_NO_THROW(readImage(out)) << what;  // a file that is there is whole
  }
}

TEST(CliInterrupt, SecondSigintAbortsAtOnceWithoutTemporaryFiles) {
  expectAbortLeavesNoTemporary("second SIGINT 10 ms after the first", [](const Child& child) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    kill(child.pid, SIGINT);
  });
  // Aim the second signal at the partial image's write: as soon as its temporary file appears.
  expectAbortLeavesNoTemporary("second SIGINT while writing", [](const Child& child) {
    const std::filesystem::path dir = child.log.parent_path();
    const auto deadline = Clock::now() + std::chrono::milliseconds(800);
    while (Clock::now() < deadline && temporaries(dir).empty())
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    kill(child.pid, SIGINT);
  });
}

}  // namespace
}  // namespace kdtrace::testing
