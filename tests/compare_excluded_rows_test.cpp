// `compare`'s report says which rows its metrics left out: a configuration's header line names
// the timeout and error rows of each run, every metric line has the n it used, and the JSON
// carries the same counts; a run where every row ended ok says nothing of exclusions.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "analysis/compare/compare_report.hpp"
#include "analysis/compare/run_compare.hpp"
#include "tests/compare_test_support.hpp"

namespace ab {
namespace {

using testing_support::CsvBuilder;

// 8 seeds; the candidate's first two time out and its third fails: drift then has 5 pairs.
RunComparison comparison(bool with_failures) {
  CsvBuilder base({}, {"drift_final_m"}), candidate({}, {"drift_final_m"});
  for (int i = 0; i < 8; ++i) {
    const std::string seed = testing_support::seedName("s", i);
    base.row({}, seed, {1.0 + 0.01 * i});
    const char* status = !with_failures ? "ok" : i < 2 ? "timeout" : i == 2 ? "error" : "ok";
    candidate.row({}, seed, {1.0 + 0.01 * i}, status);
  }
  return compareRuns(base.table("b.csv"), candidate.table("c.csv"), {});
}

TEST(CompareExcludedRows, HeaderNamesTimeoutAndErrorRowsAndEachMetricItsN) {
  const RunComparison c = comparison(true);
  const GroupComparison& g = c.groups.at(0);
  EXPECT_EQ(g.candidate_timeout, 2u);
  EXPECT_EQ(g.candidate_error, 1u);
  EXPECT_EQ(g.base_timeout + g.base_error, 0u);
  const std::string text = compareReport(c, ReportFormat::Text);
  EXPECT_NE(text.find("all rows: 8 base rows, 8 candidate rows, 8 paired by seed; left out of "
                      "the metrics (counted in status_ok): candidate 2 timeout + 1 error\n"),
            std::string::npos)
      << text;
  // drift_final_m over the 5 pairs where both ended ok; status_ok over all 8.
  EXPECT_NE(text.find("drift_final_m"), std::string::npos);
  const std::string md = compareReport(c, ReportFormat::Markdown);
  EXPECT_NE(md.find("| drift_final_m | m | wilcoxon | 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| status_ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 8 |"), std::string::npos) << md;
  EXPECT_NE(md.find("over the rows that ended ok and measured the metric"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(compareReport(c, ReportFormat::Json));
  EXPECT_EQ(j["configs"][0]["candidate_excluded"]["timeout"], 2);
  EXPECT_EQ(j["configs"][0]["candidate_excluded"]["error"], 1);
  EXPECT_EQ(j["configs"][0]["base_excluded"]["timeout"], 0);
}

TEST(CompareExcludedRows, AllOkRunsMentionNoExclusions) {
  const std::string text = compareReport(comparison(false), ReportFormat::Text);
  EXPECT_EQ(text.find("left out of the metrics"), std::string::npos) << text;
}

}  // namespace
}  // namespace ab
