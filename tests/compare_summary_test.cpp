// `aislebench summarize`'s table on a hand-written run: groups by the swept columns, status
// counts, means over the rows that measured a metric and how many, path_ratio's median, bad
// metric names, and the default columns chosen from what the run measured.
#include <gtest/gtest.h>

#include "analysis/compare/run_summary.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

// Two configurations (rrt / fmt); an error row and an empty cell that the means must skip.
RunTable handRun() {
  const char* text =
      "config,planner.name,episode,seed,status,path_ratio,plan_failures,message\n"
      "0,rrt,0,11,ok,1.2,1,\n"
      "0,rrt,1,12,ok,1.1,0,\n"
      "0,rrt,2,13,error,,,boom\n"
      "0,rrt,3,14,ok,1.6,3,\n"
      "1,fmt,0,21,ok,1.05,0,\n"
      "1,fmt,1,22,timeout,1.01,0,\n"
      "1,fmt,2,23,ok,,2,\n"
      "1,fmt,3,24,ok,1.15,0,\n";
  return runFromCsv(parseCsv(text, "hand.csv"), std::nullopt);
}

TEST(CompareSummary, MeansMediansAndCountsPerConfiguration) {
  const RunSummary s = summarizeRun(handRun(), {"path_ratio", "plan_failures"});
  ASSERT_EQ(s.configs.size(), 2u);
  const ConfigSummary& rrt = s.configs[0];
  EXPECT_EQ(rrt.key, std::vector<std::string>{"rrt"});
  EXPECT_EQ(rrt.ok, 3u);
  EXPECT_EQ(rrt.error, 1u);
  EXPECT_EQ(rrt.timeout, 0u);
  // path_ratio over the three ok rows: (1.2 + 1.1 + 1.6) / 3 = 1.3, median 1.2.
  EXPECT_NEAR(rrt.metrics[0].mean, 1.3, 1e-12);
  EXPECT_NEAR(rrt.metrics[0].median, 1.2, 1e-12);
  EXPECT_EQ(rrt.metrics[0].measured, 3u);
  EXPECT_NEAR(rrt.metrics[1].mean, 4.0 / 3.0, 1e-12);
  // fmt: the timeout row counts only in the status counts (compare's rule); path_ratio from
  // the two ok rows that measured it: mean (1.05 + 1.15) / 2 = 1.1, median of two = 1.1.
  const ConfigSummary& fmt = s.configs[1];
  EXPECT_EQ(fmt.ok, 3u);
  EXPECT_EQ(fmt.timeout, 1u);
  EXPECT_NEAR(fmt.metrics[0].mean, 1.1, 1e-12);
  EXPECT_NEAR(fmt.metrics[0].median, 1.1, 1e-12);
  EXPECT_EQ(fmt.metrics[0].measured, 2u);
  EXPECT_NEAR(fmt.metrics[1].mean, 2.0 / 3.0, 1e-12);
}

TEST(CompareSummary, MarkdownAndCsvText) {
  const RunSummary s = summarizeRun(handRun(), {"path_ratio", "plan_failures"});
  EXPECT_EQ(summaryMarkdown(s),
            "| planner.name | ok | timeout | error | path_ratio mean | path_ratio median | "
            "plan_failures mean |\n"
            "| --- | --- | --- | --- | --- | --- | --- |\n"
            "| rrt | 3 | 0 | 1 | 1.3 (n=3) | 1.2 | 1.3333 (n=3) |\n"
            "| fmt | 3 | 1 | 0 | 1.1 (n=2) | 1.1 | 0.66667 (n=3) |\n"
            "\n(n=K): the mean of the K rows that measured the metric; timeout and error rows "
            "measure nothing (they are counted in their own columns) and some metrics exist only "
            "in some episodes.\n");
  EXPECT_EQ(summaryCsv(s),
            "planner.name,ok,timeout,error,path_ratio mean,path_ratio median,path_ratio n,"
            "plan_failures mean,plan_failures n\n"
            "rrt,3,0,1,1.3,1.2,3,1.3333,3\n"
            "fmt,3,1,0,1.1,1.1,2,0.66667,3\n");
}

TEST(CompareSummary, UnmeasuredMetricIsEmptyAndUnknownMetricIsAnInputError) {
  const RunTable run = runFromCsv(
      parseCsv("config,episode,seed,status,path_ratio\n0,0,1,ok,\n", "one.csv"), std::nullopt);
  const RunSummary s = summarizeRun(run, {"path_ratio"});
  EXPECT_EQ(summaryCsv(s),
            "ok,timeout,error,path_ratio mean,path_ratio median,path_ratio n\n1,0,0,,,0\n");
  const std::string md = summaryMarkdown(s);
  EXPECT_EQ(md.substr(md.rfind("| 1 "), md.find('\n', md.rfind("| 1 ")) + 1 - md.rfind("| 1 ")),
            "| 1 | 0 | 0 | - | - |\n");
  try {
    summarizeRun(handRun(), {"path_ratio", "path_ration"});
    FAIL() << "no error for an unknown metric";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "hand.csv");
    EXPECT_EQ(e.key(), "--metrics");
    EXPECT_NE(std::string(e.what()).find("path_ration"), std::string::npos);
  }
}

// A mission run: blocks, drift and vision measured, planning and mapping not (empty columns).
TEST(CompareSummary, DefaultColumnsAreWhatTheRunMeasuredWithBlocksFirst) {
  const RunTable mission = runFromCsv(
      parseCsv("config,episode,seed,status,sim_time_s,blocks_collected,blocks_total,drift_final_m,"
               "map_accuracy,detections_tp,path_ratio,plan_failures,message\n"
               "0,0,1,ok,100,3,12,0.5,,40,,,\n"
               "0,1,2,timeout,600,1,12,0.9,,10,,,\n",
               "mission.csv"),
      std::nullopt);
  EXPECT_EQ(defaultSummaryMetrics(mission),
            (std::vector<std::string>{"blocks_collected", "blocks_total", "sim_time_s",
                                      "drift_final_m", "detections_tp"}));
  // A planner sweep measures planning; its blocks columns are empty, so they are left out.
  EXPECT_EQ(defaultSummaryMetrics(handRun()),
            (std::vector<std::string>{"path_ratio", "plan_failures"}));
  // A run where nothing ended ok summarises its status counts only.
  const RunTable failed = runFromCsv(
      parseCsv("config,episode,seed,status,blocks_collected,message\n0,0,1,error,,boom\n",
               "failed.csv"),
      std::nullopt);
  EXPECT_TRUE(defaultSummaryMetrics(failed).empty());
  EXPECT_EQ(summaryCsv(summarizeRun(failed, {})), "ok,timeout,error\n0,0,1\n");
}

}  // namespace
}  // namespace ab
