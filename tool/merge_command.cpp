// `aislebench merge SHARD.csv... -o ALL.csv`: joins shard CSVs into the unsharded run's bytes.
#include <memory>

#include "batch/results/merge.hpp"
#include "tool/commands.hpp"

namespace ab::cli {

Command addMergeCommand(CLI::App& app, const Context& context) {
  struct Args {
    std::vector<std::string> inputs;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "merge", "Merge the CSVs of a sharded run (--shard K/N) into the unsharded run's CSV");
  sub->add_option("SHARD.csv", args->inputs,
                  "Shard CSV files (their .json manifests are checked "
                  "when present)")
      ->required();
  sub->add_option("-o,--output", args->output, "Merged CSV to write")->required();
  return {sub, [args, &context] {
            mergeResultFiles(args->inputs, args->output, context.command_line);
            return kExitOk;
          }};
}

}  // namespace ab::cli
