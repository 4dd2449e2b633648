// `aislebench check RUN.csv --thresholds FILE.yaml [--baseline BASE.csv] [--junit FILE.xml]`:
// the CI gate. Exit 0 when every bound holds, 1 when any fails, 2 on bad input.
#include <iostream>
#include <memory>
#include <optional>

#include "analysis/compare/check.hpp"
#include "analysis/compare/junit.hpp"
#include "batch/results/file_io.hpp"
#include "tool/commands.hpp"

namespace ab::cli {

Command addCheckCommand(CLI::App& app, const Context&) {
  struct Args {
    std::string run, thresholds, baseline, junit;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub =
      app.add_subcommand("check", "Check a run against thresholds (exit 1 on a regression)");
  sub->footer(
      "Absolute bounds, and relative bounds against a baseline that fail only when crossed and "
      "significant.");
  sub->add_option("run", args->run, "Run CSV to check")->required();
  sub->add_option("--thresholds", args->thresholds, "Threshold YAML file")->required();
  sub->add_option("--baseline", args->baseline, "Baseline run CSV for relative bounds");
  sub->add_option("--junit", args->junit, "Write a JUnit XML report here");
  sub->add_flag("--force", args->force,
                "Check against a baseline whose scenario digest or columns differ");
  return {sub, [args] {
            const Thresholds thresholds = loadThresholds(args->thresholds);
            const RunTable run = loadRun(args->run);
            std::optional<RunTable> baseline;
            if (!args->baseline.empty()) {
              baseline = loadRun(args->baseline);
              requireComparable(*baseline, run, args->force);
            }
            const std::vector<CheckResult> results =
                runChecks(run, thresholds, baseline ? &*baseline : nullptr, CompareSettings{});
            if (!args->junit.empty())
              writeFileAtomically(args->junit, junitXml(results, args->run));
            std::cout << checkSummary(results);
            return allPassed(results) ? kExitOk : kExitRegression;
          }};
}

}  // namespace ab::cli
