// Tests of the result CSV writer: number format, RFC 4180 quoting, the header with swept keys.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "batch/results/result_csv.hpp"
#include "batch_test_support.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

TEST(BatchCsvFormat, NumbersUseFixedDecimals) {
  EXPECT_EQ(formatMetric(1.0, 3), "1.000");
  EXPECT_EQ(formatMetric(2.5, 0), "2");  // round-half-even on the exact value
  EXPECT_EQ(formatMetric(3.5, 0), "4");
  EXPECT_EQ(formatMetric(-12.34, 1), "-12.3");
  EXPECT_EQ(formatMetric(1e20, 2), "100000000000000000000.00");
}

TEST(BatchCsvFormat, SpecialValues) {
  EXPECT_EQ(formatMetric(std::numeric_limits<double>::quiet_NaN(), 3), "");
  EXPECT_EQ(formatMetric(std::numeric_limits<double>::infinity(), 3), "inf");
  EXPECT_EQ(formatMetric(-std::numeric_limits<double>::infinity(), 3), "-inf");
  EXPECT_EQ(formatMetric(-0.0, 3), "0.000");
  EXPECT_EQ(formatMetric(-0.0001, 3), "0.000");
  EXPECT_EQ(formatMetric(-0.0006, 3), "-0.001");
}

TEST(BatchCsvFormat, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(csvField("plain text"), "plain text");
  EXPECT_EQ(csvField(""), "");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csvField("cr\r"), "\"cr\r\"");
}

TEST(BatchCsvFormat, HeaderHasSweptKeysThenMetricsInRegistryOrder) {
  const std::vector<std::string> columns = resultColumns({"planner.name", "robot.sway.enabled"});
  std::string expected = "config,planner.name,robot.sway.enabled,episode,seed,status";
  for (const MetricInfo& m : metricRegistry()) expected += "," + std::string(m.name);
  expected += ",message";
  EXPECT_EQ(csvLine(columns), expected);
  EXPECT_EQ(csvLine(resultColumns({})).rfind("config,episode,seed,status,", 0), 0u);
}

TEST(BatchCsvFormat, RowCells) {
  const ScenarioSet set = test::syntheticSet(1);
  EpisodeRow row;
  row.config = 4;  // planner "rrt,star", speed "1"
  row.episode = 7;
  row.seed = 18446744073709551615ull;
  row.status = EpisodeStatus::Timeout;
  row.message = "stopped, at \"t\"";
  row.metrics.assign(metricRegistry().size(), std::numeric_limits<double>::quiet_NaN());
  row.metrics[0] = 12.5;
  const std::string line = csvLine(resultCells(row, set.configs[4], set.swept_keys));
  const std::string start = "4,\"rrt,star\",1,7,18446744073709551615,timeout,12.500,";
  EXPECT_EQ(line.substr(0, start.size()), start);
  EXPECT_EQ(line.substr(line.size() - 20), ",\"stopped, at \"\"t\"\"\"");
}

TEST(BatchCsvFormat, FileIsHeaderPlusOneLinePerRow) {
  const ScenarioSet set = test::syntheticSet(2);
  std::vector<EpisodeRow> rows;
  for (int c = 0; c < 2; ++c)
    rows.push_back(test::syntheticEpisode(set.configs[c], c, 0, false).row);
  const std::string text = resultCsv(set, rows);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
  EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace ab
