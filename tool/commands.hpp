// The subcommands of the aislebench tool: each file adds one to the CLI11 app and returns the
// function main() calls when that subcommand was given.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace ab::cli {

struct Context {
  std::vector<std::string> command_line;  // argv, for the manifest
};

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns the exit code; may throw InputError (exit 2)
};

// Exit codes of the command-line contract (scripts and CI rely on them).
inline constexpr int kExitOk = 0;
inline constexpr int kExitRegression = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitEpisodeErrors = 3;

Command addRunCommand(CLI::App& app, const Context& context);
Command addMergeCommand(CLI::App& app, const Context& context);
Command addListCommand(CLI::App& app, const Context& context);
Command addCompareCommand(CLI::App& app, const Context& context);
Command addCheckCommand(CLI::App& app, const Context& context);
Command addReportCommand(CLI::App& app, const Context& context);
Command addReplayCommand(CLI::App& app, const Context& context);
Command addArmCommand(CLI::App& app, const Context& context);
Command addImportCommand(CLI::App& app, const Context& context);
Command addRenderCommand(CLI::App& app, const Context& context);
Command addSummarizeCommand(CLI::App& app, const Context& context);
Command addReachCommand(CLI::App& app, const Context& context);

}  // namespace ab::cli
