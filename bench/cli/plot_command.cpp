// `aislebench plot RUN.csv [OTHER.csv...] -o DIR`: per-metric box-and-strip plots per
// configuration and, with several runs, the paired differences against the first, as PNG.
#include <iostream>
#include <memory>

#include "bench/cli/commands.hpp"
#include "core/compare/run_plots.hpp"

namespace ab::cli {

Command addPlotCommand(CLI::App& app, const Context&) {
  struct Args {
    std::vector<std::string> runs;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub =
      app.add_subcommand("plot",
                         "Draw per-metric distributions per configuration, and paired differences "
                         "against the first run, as PNG files");
  sub->add_option("runs", args->runs, "Run CSVs (the first is the reference)")->required();
  sub->add_option("-o,--output", args->output, "Folder for the PNG files")->required();
  return {sub, [args] {
            std::vector<RunTable> runs;
            for (const std::string& path : args->runs) runs.push_back(loadRun(path));
            for (const std::string& file : writeRunPlots(runs, args->output))
              std::cout << file << "\n";
            return kExitOk;
          }};
}

}  // namespace ab::cli
