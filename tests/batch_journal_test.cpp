// The resume journal and the runner's resume/stop/finite-check paths: exact record round trips,
// torn and corrupt tails, batch keys, done rows not re-run, a stop flag, infinite metrics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "batch/results/result_csv.hpp"
#include "batch/results/row_journal.hpp"
#include "robot/api/input_error.hpp"
#include "sim/score/metrics.hpp"
#include "tests/batch_test_support.hpp"

namespace ab {
namespace {

namespace fs = std::filesystem;

EpisodeRow sampleRow() {
  EpisodeRow row;
  row.config = 3;
  row.episode = 17;
  row.seed = 18446744073709551615ull;
  row.status = EpisodeStatus::Timeout;
  row.message = "tab\there, newline\nthere, back\\slash, \"quote\", comma,";
  row.metrics = {0.1,
                 -0.0,
                 std::numeric_limits<double>::quiet_NaN(),
                 std::numeric_limits<double>::infinity(),
                 -1e-310,
                 123456789.123456789};
  return row;
}

std::string fileText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class JournalFile : public ::testing::Test {
 protected:
  fs::path path_ =
      fs::temp_directory_path() / ("ab_journal_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void TearDown() override { fs::remove(path_); }
};

TEST(JournalRecord, RoundTripsEveryBitAndTheMessage) {
  const EpisodeRow row = sampleRow();
  const std::string record = journalRecord(row);
  ASSERT_EQ(record.back(), '\n');
  EXPECT_EQ(std::count(record.begin(), record.end(), '\n'), 1);  // one line, whatever the message
  EpisodeRow back;
  ASSERT_TRUE(parseJournalRecord(std::string_view(record).substr(0, record.size() - 1), back));
  EXPECT_EQ(back.config, 3);
  EXPECT_EQ(back.episode, 17);
  EXPECT_EQ(back.seed, row.seed);
  EXPECT_EQ(back.status, EpisodeStatus::Timeout);
  EXPECT_EQ(back.message, row.message);
  ASSERT_EQ(back.metrics.size(), row.metrics.size());
  for (std::size_t i = 0; i < row.metrics.size(); ++i) {
    if (std::isnan(row.metrics[i])) {
      EXPECT_TRUE(std::isnan(back.metrics[i]));
    } else {
      EXPECT_EQ(back.metrics[i], row.metrics[i]) << i;
      EXPECT_EQ(std::signbit(back.metrics[i]), std::signbit(row.metrics[i])) << i;
    }
  }
}

TEST(JournalRecord, RejectsTornAndCorruptRecords) {
  const std::string record = journalRecord(sampleRow());
  const std::string line = record.substr(0, record.size() - 1);
  EpisodeRow row;
  for (std::size_t cut = 0; cut < line.size(); ++cut)
    EXPECT_FALSE(parseJournalRecord(std::string_view(line).substr(0, cut), row)) << cut;
  std::string flipped = line;
  flipped[2] = flipped[2] == '7' ? '8' : '7';  // episode digit changed, checksum kept
  EXPECT_FALSE(parseJournalRecord(flipped, row));
}

TEST(BatchKey, ChangesWithRobotSettingsSelectionAndBuild) {
  const ScenarioSet set = test::syntheticSet(3);
  const std::string key = batchKey(set, {}, "v1");
  EXPECT_EQ(key.size(), 16u);
  EXPECT_EQ(key, batchKey(set, {}, "v1"));
  EXPECT_NE(key, batchKey(set, {}, "v2"));
  RowSelection shard;
  shard.shard = {2, 3};
  EXPECT_NE(key, batchKey(set, shard, "v1"));
  ScenarioSet robot = set;
  robot.configs[1].robot.wheels.tau_left_s += 0.1;  // not in the scenario digest
  EXPECT_NE(key, batchKey(robot, {}, "v1"));
}

TEST_F(JournalFile, KeepsWholeRecordsDropsATornTailAndAppendsAfterIt) {
  const std::string key = "00112233aabbccdd";
  {
    RowJournal journal = RowJournal::create(path_.string(), key);
    EpisodeRow a = sampleRow();
    journal.append(a);
    a.episode = 18;
    journal.append(a);
  }
  const std::string whole = fileText(path_);
  std::ofstream(path_, std::ios::binary | std::ios::app) << "3\t19\t5\tok\t0x1p+0\tcut";
  JournalContents c = readJournal(path_.string(), key);
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(c.rows[1].episode, 18);
  EXPECT_EQ(c.valid_bytes, whole.size());
  EXPECT_EQ(c.dropped_bytes, 20u);
  {
    RowJournal journal = RowJournal::reopen(path_.string(), c.valid_bytes);
    EpisodeRow b = sampleRow();
    b.episode = 19;
    journal.append(b);
  }
  c = readJournal(path_.string(), key);
  ASSERT_EQ(c.rows.size(), 3u);
  EXPECT_EQ(c.rows[2].episode, 19);
  EXPECT_EQ(c.dropped_bytes, 0u);
  EXPECT_THROW(readJournal(path_.string(), "ffffffffffffffff"), InputError);
}

TEST_F(JournalFile, RejectsAFileThatIsNoJournal) {
  std::ofstream(path_) << "config,episode\n";
  EXPECT_THROW(readJournal(path_.string(), "00112233aabbccdd"), InputError);
}

TEST(RunnerResume, DoneRowsAreNotRunAgainAndTheCsvMatches) {
  const ScenarioSet set = test::syntheticSet(4);
  const BatchResult full = runBatch(set, test::syntheticEpisode, {});
  BatchOptions options;
  options.jobs = 3;
  std::atomic<int> calls{0};
  for (std::size_t i = 0; i < full.rows.size(); i += 3) options.done_rows.push_back(full.rows[i]);
  const auto counting = [&calls](const Scenario& s, int c, int e, bool t, WorkerResources*) {
    ++calls;
    return test::syntheticEpisode(s, c, e, t);
  };
  const BatchResult resumed = runBatch(set, counting, options);
  EXPECT_EQ(calls.load(), static_cast<int>(full.rows.size() - options.done_rows.size()));
  EXPECT_EQ(resultCsv(set, resumed.rows), resultCsv(set, full.rows));

  options.done_rows.push_back(full.rows[0]);  // twice
  EXPECT_THROW(runBatch(set, counting, options), InputError);
}

TEST(RunnerResume, AStopFlagSkipsEveryRowNotYetStarted) {
  const ScenarioSet set = test::syntheticSet(4);  // 24 rows
  std::atomic<bool> stop{false};
  BatchOptions options;
  options.jobs = 1;
  options.stop = &stop;
  std::vector<int> sunk;
  options.row_sink = [&](const EpisodeRow& row) {
    sunk.push_back(row.episode);
    if (sunk.size() == 5) stop = true;
  };
  const BatchResult r = runBatch(set, test::syntheticEpisode, options);
  EXPECT_EQ(r.rows.size(), 5u);
  EXPECT_EQ(r.not_run, 19u);
  EXPECT_TRUE(r.interrupted());
  EXPECT_EQ(sunk.size(), 5u);
}

TEST(RunnerFinite, AnInfiniteMetricBecomesAnErrorRowOnlyWhenRequired) {
  const ScenarioSet set = test::syntheticSet(4);
  const auto episode = test::syntheticEpisode;  // episode 3 has metric 2 = +inf
  const EpisodeRow relaxed = runRow(set, {0, 3}, episode, {});
  EXPECT_EQ(relaxed.status, EpisodeStatus::Ok);
  const EpisodeRow strict = runRow(set, {0, 3}, episode, {}, true);
  EXPECT_EQ(strict.status, EpisodeStatus::Error);
  EXPECT_EQ(strict.message, "non-finite result " + std::string(metricRegistry()[2].name) + "=inf");
  EXPECT_TRUE(std::isinf(strict.metrics[2]));  // measured values kept
  EXPECT_EQ(runRow(set, {0, 2}, episode, {}, true).status, EpisodeStatus::Ok);  // NaN is fine
}

}  // namespace
}  // namespace ab
