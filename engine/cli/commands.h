// The subcommands of `kdtrace`. Each registers itself on the app and runs from CLI11's callback;
// bad input escapes as kdtrace::InputError, which main() turns into exit code 2.
#pragma once

#include <CLI/CLI.hpp>

namespace kdtrace::cli {

void addRenderCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addRaysCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);

}  // namespace kdtrace::cli
