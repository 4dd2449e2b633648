// Tests of merge: shards of a run merge to the unsharded bytes; headers, duplicates, missing
// rows and foreign shards are InputErrors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "batch/results/file_io.hpp"
#include "batch/results/manifest.hpp"
#include "batch/results/merge.hpp"
#include "batch/results/result_csv.hpp"
#include "batch_test_support.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

namespace fs = std::filesystem;

class BatchMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ab_batch_merge_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs shard k/n of `set` and writes its CSV and manifest; returns the CSV path.
  std::string writeShard(const ScenarioSet& set, int k, int n, const std::string& name) {
    BatchOptions options;
    options.jobs = 2;
    options.selection.shard = {k, n};
    const BatchResult result = runBatch(set, test::syntheticEpisode, options);
    const std::string path = (dir_ / name).string();
    writeFileAtomically(path, resultCsv(set, result.rows));
    RunManifest manifest;
    manifest.selection = options.selection;
    manifest.rows = result.rows.size();
    writeFileAtomically(manifestPath(path), manifestText(manifest, set));
    return path;
  }

  std::string wholeCsv(const ScenarioSet& set) {
    BatchOptions options;
    options.jobs = 1;
    return resultCsv(set, runBatch(set, test::syntheticEpisode, options).rows);
  }

  fs::path dir_;
};

TEST_F(BatchMerge, ShardsMergeToTheUnshardedBytes) {
  const ScenarioSet set = test::syntheticSet(5);
  for (int n : {1, 2, 3, 7}) {
    std::vector<std::string> shards;
    for (int k = n; k >= 1; --k)  // any input order
      shards.push_back(writeShard(set, k, n, "s" + std::to_string(k) + ".csv"));
    const std::string out = (dir_ / "all.csv").string();
    mergeResultFiles(shards, out, {"aislebench", "merge"});
    EXPECT_EQ(readTextFile(out), wholeCsv(set)) << n << " shards";
    EXPECT_TRUE(fs::exists(manifestPath(out)));
    EXPECT_FALSE(fs::exists(out + ".tmp"));
  }
}

TEST_F(BatchMerge, MissingShardIsAnError) {
  const ScenarioSet set = test::syntheticSet(2);
  const std::string a = writeShard(set, 1, 3, "a.csv");
  const std::string b = writeShard(set, 3, 3, "b.csv");
  try {
    mergeResultFiles({a, b}, (dir_ / "all.csv").string(), {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shard 2/3 is missing"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "all.csv"));
}

TEST_F(BatchMerge, DuplicateShardIsAnError) {
  const ScenarioSet set = test::syntheticSet(2);
  const std::string a = writeShard(set, 1, 2, "a.csv");
  const std::string b = writeShard(set, 1, 2, "b.csv");
  EXPECT_THROW(mergeResultFiles({a, b}, (dir_ / "all.csv").string(), {}), InputError);
}

TEST_F(BatchMerge, ShardsOfDifferentRunsAreRefused) {
  ScenarioSet other = test::syntheticSet(2);
  other.digest = "ffff";
  const std::string a = writeShard(test::syntheticSet(2), 1, 2, "a.csv");
  const std::string b = writeShard(other, 2, 2, "b.csv");
  try {
    mergeResultFiles({a, b}, (dir_ / "all.csv").string(), {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "scenario");
  }
}

CsvTable table(const std::string& text, const std::string& name) { return parseCsv(text, name); }

TEST(BatchMergeTables, WithoutManifestsInfersTheRowSet) {
  const std::string h = "config,episode,x\n";
  const std::string merged = mergeResultTables(
      {table(h + "1,0,c\n0,1,b\n", "a.csv"), table(h + "0,0,a\n1,1,\"d,\"\n", "b.csv")},
      std::nullopt);
  EXPECT_EQ(merged, h + "0,0,a\n0,1,b\n1,0,c\n1,1,\"d,\"\n");
  // Numeric, not text, order: 10 after 9.
  std::string many = h, shuffled = h;
  for (int e = 0; e <= 10; ++e) many += "0," + std::to_string(e) + ",v\n";
  for (int e = 10; e >= 0; --e) shuffled += "0," + std::to_string(e) + ",v\n";
  EXPECT_EQ(mergeResultTables({table(shuffled, "s.csv")}, std::nullopt), many);
}

TEST(BatchMergeTables, Errors) {
  const std::string h = "config,episode,x\n";
  auto expectError = [](const std::vector<CsvTable>& shards, const std::string& words,
                        const std::optional<std::vector<RowRef>>& expected = std::nullopt) {
    try {
      mergeResultTables(shards, expected);
      FAIL() << "no error; wanted " << words;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expectError({table(h + "0,0,a\n", "a.csv"), table("config,episode,y\n0,1,b\n", "b.csv")},
              "b.csv:1: y: header differs");
  expectError({table(h + "0,0,a\n", "a.csv"), table(h + "0,0,b\n", "b.csv")},
              "b.csv:2: duplicate row config 0 episode 0 (also at a.csv:2)");
  expectError({table(h + "0,0,a\n0,2,c\n", "a.csv")}, "config 0 episode 1 is missing");
  expectError({table(h + "1,0,a\n", "a.csv")}, "config 0 is missing");
  expectError({table(h + "x,0,a\n", "a.csv")}, "a.csv:2: config: expected a whole number");
  expectError({table(h + "0,0,a\n", "a.csv")}, "config 0 episode 1 is missing",
              std::vector<RowRef>{{0, 0}, {0, 1}});
  expectError({table(h + "0,0,a\n0,1,b\n", "a.csv")}, "not part of the run",
              std::vector<RowRef>{{0, 0}});
  expectError({table("a,b\n", "a.csv")}, "config: missing column");
  expectError({}, "no input files");
}

}  // namespace
}  // namespace ab
