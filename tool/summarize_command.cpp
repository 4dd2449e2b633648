// `aislebench summarize RUN.csv [--metrics m1,m2,...] [--format markdown|csv]`: one row per
// configuration with row counts by status and each metric's mean (path_ratio also its median)
// and how many rows it used; by default the metrics the run measured.
#include <iostream>
#include <memory>

#include "analysis/compare/run_summary.hpp"
#include "robot/api/input_error.hpp"
#include "tool/commands.hpp"

namespace ab::cli {

Command addSummarizeCommand(CLI::App& app, const Context&) {
  struct Args {
    std::string run, format = "markdown";
    std::vector<std::string> metrics;  // empty: defaultSummaryMetrics of the run
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "summarize", "Summarise one run per configuration: row counts and metric means");
  sub->add_option("run", args->run, "Run CSV")->required();
  CLI::Option* metrics =
      sub->add_option("--metrics", args->metrics,
                      "Comma-separated metric columns (default: those the run measured: blocks, "
                      "drift, map, vision, planning)")
          ->delimiter(',');
  sub->add_option("--format", args->format, "markdown | csv")
      ->check(CLI::IsMember({"markdown", "md", "csv"}))
      ->capture_default_str();
  return {sub, [args, metrics] {
            if (*metrics && args->metrics.empty())
              throw InputError("--metrics", 0, "", "name at least one metric");
            const RunTable run = loadRun(args->run);
            const RunSummary summary =
                summarizeRun(run, *metrics ? args->metrics : defaultSummaryMetrics(run));
            std::cout << (args->format == "csv" ? summaryCsv(summary) : summaryMarkdown(summary));
            return kExitOk;
          }};
}

}  // namespace ab::cli
