// kdtrace: command-line front end of the ray tracer.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "kdtrace/error.h"

int main(int argc, char** argv) {
  CLI::App app{"kdtrace: a Whitted-style ray tracer with an SAH kd-tree"};
  app.require_subcommand(1);
  kdtrace::cli::addRenderCommand(app);
  kdtrace::cli::addInfoCommand(app);
  kdtrace::cli::addRaysCommand(app);
  kdtrace::cli::addMergeCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 reports --help as a "success" error; every real parse error is bad input: exit 2.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const kdtrace::InputError& e) {
    std::fprintf(stderr, "kdtrace: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kdtrace: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
