// Tests of the batch runner: row order independent of jobs, shards, --episode, error rows.
#include "batch/runner/batch_runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "batch/results/result_csv.hpp"
#include "batch_test_support.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

std::string runCsv(const ScenarioSet& set, int jobs, RowSelection selection = {}) {
  BatchOptions options;
  options.jobs = jobs;
  options.selection = selection;
  return resultCsv(set, runBatch(set, test::syntheticEpisode, options).rows);
}

TEST(BatchRunner, RowsInConfigEpisodeOrder) {
  const ScenarioSet set = test::syntheticSet(5);
  BatchOptions options;
  options.jobs = 4;
  const BatchResult result = runBatch(set, test::syntheticEpisode, options);
  ASSERT_EQ(result.rows.size(), 30u);
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    EXPECT_EQ(result.rows[i].config, static_cast<int>(i / 5));
    EXPECT_EQ(result.rows[i].episode, static_cast<int>(i % 5));
  }
  EXPECT_FALSE(result.anyError());
}

TEST(BatchRunner, CsvIndependentOfJobs) {
  const ScenarioSet set = test::syntheticSet(8);
  const std::string one = runCsv(set, 1);
  EXPECT_EQ(runCsv(set, 2), one);
  EXPECT_EQ(runCsv(set, 8), one);
  EXPECT_EQ(runCsv(set, 0), one);  // default: all cores
  EXPECT_EQ(runCsv(set, 3), one);
}

TEST(BatchRunner, ShardsPartitionTheRowsByGlobalIndex) {
  const ScenarioSet set = test::syntheticSet(4);  // 24 rows
  const std::vector<RowRef> all = allRows(set);
  std::vector<int> seen(all.size(), 0);
  for (int k = 1; k <= 5; ++k) {
    RowSelection selection;
    selection.shard = {k, 5};
    for (const RowRef& ref : selectRows(set, selection)) {
      const std::size_t index = static_cast<std::size_t>(ref.config * 4 + ref.episode);
      EXPECT_EQ(static_cast<int>(index % 5), k - 1);
      ++seen[index];
    }
  }
  for (int n : seen) EXPECT_EQ(n, 1);
}

TEST(BatchRunner, ParseShard) {
  EXPECT_EQ(parseShard("1/1"), (Shard{1, 1}));
  EXPECT_EQ(parseShard("3/4"), (Shard{3, 4}));
  for (const char* bad : {"0/2", "3/2", "1", "1/", "/2", "a/b", "1/2/3", "-1/2", "1 /2", ""})
    EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST(BatchRunner, SingleEpisodeRowsEqualTheBatchRows) {
  const ScenarioSet set = test::syntheticSet(6);
  BatchOptions options;
  options.jobs = 2;
  const BatchResult whole = runBatch(set, test::syntheticEpisode, options);
  options.selection.episode = 4;
  const BatchResult single = runBatch(set, test::syntheticEpisode, options);
  ASSERT_EQ(single.rows.size(), set.configs.size());
  for (const EpisodeRow& row : single.rows) {
    EXPECT_EQ(row.episode, 4);
    const EpisodeRow& same = whole.rows[static_cast<std::size_t>(row.config * 6 + 4)];
    EXPECT_EQ(csvLine(resultCells(row, set.configs[row.config], set.swept_keys)),
              csvLine(resultCells(same, set.configs[row.config], set.swept_keys)));
  }
  options.selection.episode = 6;
  EXPECT_THROW(runBatch(set, test::syntheticEpisode, options), InputError);
}

TEST(BatchRunner, ExceptionBecomesErrorRowAndBatchGoesOn) {
  const ScenarioSet set = test::syntheticSet(3);
  const EpisodeFn throwing = [](const Scenario& s, int c, int e, bool keep, WorkerResources*) {
    if (c == 1 && e == 2) throw std::runtime_error("wheel fell off");
    if (c == 2 && e == 0) throw 7;
    return test::syntheticEpisode(s, c, e, keep);
  };
  BatchOptions options;
  options.jobs = 3;
  const BatchResult result = runBatch(set, throwing, options);
  ASSERT_EQ(result.rows.size(), 18u);
  EXPECT_TRUE(result.anyError());
  const EpisodeRow& bad = result.rows[1 * 3 + 2];
  EXPECT_EQ(bad.status, EpisodeStatus::Error);
  EXPECT_EQ(bad.config, 1);
  EXPECT_EQ(bad.episode, 2);
  EXPECT_EQ(bad.seed, deriveEpisodeSeed(42, 1, 2));
  EXPECT_NE(bad.message.find("wheel fell off"), std::string::npos);
  EXPECT_EQ(bad.metrics.size(), metricRegistry().size());
  EXPECT_TRUE(std::isnan(bad.metrics[0]));
  EXPECT_EQ(result.rows[2 * 3 + 0].status, EpisodeStatus::Error);
  EXPECT_EQ(result.rows[0].status, EpisodeStatus::Ok);
}

TEST(BatchRunner, ShortMetricsArePaddedLongOnesAreAnError) {
  const ScenarioSet set = test::syntheticSet(1);
  const EpisodeFn odd = [](const Scenario& s, int c, int e, bool keep, WorkerResources*) {
    EpisodeOutput out = test::syntheticEpisode(s, c, e, keep);
    out.row.metrics.resize(c == 0 ? 2 : metricRegistry().size() + 1, 1.0);
    return out;
  };
  BatchOptions options;
  options.jobs = 1;
  const BatchResult result = runBatch(set, odd, options);
  EXPECT_EQ(result.rows[0].status, EpisodeStatus::Ok);
  EXPECT_EQ(result.rows[0].metrics.size(), metricRegistry().size());
  EXPECT_TRUE(std::isnan(result.rows[0].metrics.back()));
  EXPECT_EQ(result.rows[1].status, EpisodeStatus::Error);
}

TEST(BatchRunner, TraceSinkAndProgressSeeEveryRow) {
  const ScenarioSet set = test::syntheticSet(4);
  std::atomic<int> traces{0};
  std::atomic<std::size_t> last{0};
  BatchOptions options;
  options.jobs = 4;
  options.trace_sink = [&](const EpisodeRow&, const EpisodeTrace& trace) {
    EXPECT_EQ(trace.truth.size(), 1u);  // keep_trace was passed as true
    ++traces;
  };
  options.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 24u);
    std::size_t seen = last.load();
    while (done > seen && !last.compare_exchange_weak(seen, done)) {
    }
  };
  const BatchResult result = runBatch(set, test::syntheticEpisode, options);
  EXPECT_EQ(traces.load(), 24);
  EXPECT_EQ(last.load(), 24u);
  EXPECT_FALSE(result.anyError());
}

TEST(BatchRunner, FailingTraceSinkMakesAnErrorRow) {
  const ScenarioSet set = test::syntheticSet(1);
  BatchOptions options;
  options.jobs = 1;
  options.trace_sink = [](const EpisodeRow& row, const EpisodeTrace&) {
    if (row.config == 3) throw InputError("/nope/c3_e0_truth.tum", 0, "", "cannot write file");
  };
  const BatchResult result = runBatch(set, test::syntheticEpisode, options);
  EXPECT_EQ(result.rows[3].status, EpisodeStatus::Error);
  EXPECT_NE(result.rows[3].message.find("c3_e0"), std::string::npos);
  EXPECT_EQ(result.rows[2].status, EpisodeStatus::Ok);
}

TEST(BatchRunner, NegativeJobsIsBadInput) {
  const ScenarioSet set = test::syntheticSet(1);
  BatchOptions options;
  options.jobs = -1;
  EXPECT_THROW(runBatch(set, test::syntheticEpisode, options), InputError);
}

}  // namespace
}  // namespace ab
