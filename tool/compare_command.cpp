// `aislebench compare BASE.csv CANDIDATE.csv`: per configuration and metric, the paired (or
// unpaired) comparison of two runs as a text, Markdown, CSV or JSON report on stdout.
#include <iostream>
#include <memory>

#include "analysis/compare/compare_report.hpp"
#include "analysis/compare/run_compare.hpp"
#include "tool/commands.hpp"

namespace ab::cli {

Command addCompareCommand(CLI::App& app, const Context&) {
  struct Args {
    std::string base, candidate, format = "text";
    bool force = false;
    CompareSettings settings;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("compare", "Compare two runs per configuration and metric");
  sub->footer(
      "Paired tests where seeds match; a verdict where the change is significant and larger than "
      "the practical band. Rows that timed out or failed count only in status_ok; each metric's "
      "n says how many values it used.");
  sub->add_option("base", args->base, "Base run CSV")->required();
  sub->add_option("candidate", args->candidate, "Candidate run CSV")->required();
  sub->add_option("--format", args->format, "text | md | csv | json")->capture_default_str();
  sub->add_option("--alpha", args->settings.alpha, "Significance level of the two-sided tests")
      ->capture_default_str();
  sub->add_option("--band", args->settings.band_pct,
                  "Practical band in percent: smaller relative changes are never marked")
      ->capture_default_str();
  sub->add_flag("--force", args->force,
                "Compare even when the manifests' scenario digests or the columns differ");
  return {sub, [args] {
            const ReportFormat format = parseReportFormat(args->format);
            requireValidSettings(args->settings);
            const RunTable base = loadRun(args->base);
            const RunTable candidate = loadRun(args->candidate);
            requireComparable(base, candidate, args->force);
            std::cout << compareReport(compareRuns(base, candidate, args->settings), format);
            return kExitOk;
          }};
}

}  // namespace ab::cli
