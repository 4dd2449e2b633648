// aislebench: the command line tool's entry point. Parses with CLI11, dispatches to the
// subcommand and maps every failure to the contract's exit codes (never a crash).
#include <ompl/util/Console.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "batch/results/build_info.hpp"
#include "robot/api/input_error.hpp"
#include "robot/perception/opencv_threads.hpp"
#include "sim/camera/llvmpipe_settings.hpp"
#include "tool/commands.hpp"

int main(int argc, char** argv) {
  using namespace ab::cli;
  // Mesa reads its driver settings once, at the first GL context, and setenv is not
  // thread-safe: set them before any worker thread exists (byte-identical camera frames).
  ab::applyLlvmpipeSettings();
  ab::runOpenCvSerially();  // the batch runner owns the cores
  // OMPL prints an Info line per plan; only its errors belong on a batch's stderr.
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  try {
    const Context context{std::vector<std::string>(argv, argv + argc)};
    CLI::App app{
        "aislebench: deterministic batch benchmark of a mobile manipulator shopping a "
        "grocery store",
        "aislebench"};
    // At most one; "none" is reported below, so that an unknown word is named as such.
    app.require_subcommand(0, 1);
    const ab::BuildInfo build = ab::buildInfo();
    app.set_version_flag("--version",
                         "aislebench " + build.tool_version + " (" + build.git_commit + ")");
    const std::vector<Command> commands = {
        addRunCommand(app, context),       addMergeCommand(app, context),
        addListCommand(app, context),      addCompareCommand(app, context),
        addCheckCommand(app, context),     addReportCommand(app, context),
        addReplayCommand(app, context),    addArmCommand(app, context),
        addImportCommand(app, context),    addRenderCommand(app, context),
        addSummarizeCommand(app, context), addReachCommand(app, context)};
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
      // The command the mistake was made in, so its own help is the one pointed to.
      std::string help = "aislebench --help";
      for (const Command& command : commands)
        if (command.app->parsed()) help = "aislebench " + command.app->get_name() + " --help";
      std::cerr << "aislebench: " << e.what() << "\nRun '" << help << "' for usage.\n";
      return kExitBadInput;
    }
    for (const Command& command : commands)
      if (command.app->parsed()) return command.run();
    // Every command, one line each (CLI11's help lists the subcommands with their descriptions).
    std::cerr << "aislebench: name a command; 'aislebench COMMAND --help' shows its options.\n\n"
              << app.help();
    return kExitBadInput;
  } catch (const ab::InputError& e) {
    std::cerr << "aislebench: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    // Not a known kind of bad input, but still no crash: report and exit like bad input.
    std::cerr << "aislebench: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (...) {
    std::cerr << "aislebench: error of unknown type\n";
    return kExitBadInput;
  }
}
