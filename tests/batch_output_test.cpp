// Tests of the run's side files: TUM traces, the manifest (no wall time) and the timing file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "batch/results/file_io.hpp"
#include "batch/results/manifest.hpp"
#include "batch/results/trace_writer.hpp"
#include "batch_test_support.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

namespace fs = std::filesystem;

TEST(BatchOutput, TumLinesCarryTheYawQuaternion) {
  const std::string text =
      tumText({{0.032, {1.5, -2.0, std::numbers::pi / 2}}, {0.064, {0, 0, 0}}});
  EXPECT_EQ(text,
            "# timestamp tx ty tz qx qy qz qw\n"
            "0.032000000 1.500000000 -2.000000000 0 0 0 0.707106781187 0.707106781187\n"
            "0.064000000 0.000000000 0.000000000 0 0 0 0.000000000000 1.000000000000\n");
  EXPECT_EQ(traceStem(3, 12), "c3_e12");
}

TEST(BatchOutput, TraceFilesAndAtomicWrites) {
  const fs::path dir = fs::temp_directory_path() / ("ab_batch_out_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  EpisodeTrace trace;
  trace.truth = {{0.0, {0, 0, 0}}};
  trace.odometry = {{0.0, {0, 0, 0}}, {1.0, {1, 0, 0}}};
  trace.events = {"0.000 start", "1.000 done"};
  writeEpisodeTrace(dir.string(), 1, 2, trace);
  EXPECT_EQ(readTextFile((dir / "c1_e2_events.txt").string()), "0.000 start\n1.000 done\n");
  EXPECT_NE(readTextFile((dir / "c1_e2_odom.tum").string()).find("1.000000000 1.000000000"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "c1_e2_truth.tum"));
  for (const auto& entry : fs::directory_iterator(dir)) EXPECT_NE(entry.path().extension(), ".tmp");
  fs::remove_all(dir);
  EXPECT_THROW(writeFileAtomically((dir / "missing" / "x.csv").string(), "x"), InputError);
  EXPECT_THROW(readTextFile((dir / "missing.csv").string()), InputError);
}

TEST(BatchOutput, ManifestRecordsTheRunWithoutWallTime) {
  const ScenarioSet set = test::syntheticSet(3);
  RunManifest run;
  run.build.tool_version = "0.1.0";
  run.build.libraries = {{"box2d", "2.4.1"}};
  run.command_line = {"aislebench", "run", "-j", "2"};
  run.selection.shard = {2, 3};
  run.rows = 6;
  const std::string text = manifestText(run, set);
  EXPECT_EQ(text, manifestText(run, set));
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["scenario"]["digest"], "0123abcd");
  EXPECT_EQ(j["seed"], 42);
  EXPECT_EQ(j["episodes"], 3);
  EXPECT_EQ(j["configs"].size(), 6u);
  EXPECT_EQ(j["configs"][4]["swept"]["planner.name"], "rrt,star");
  EXPECT_EQ(j["shard"]["index"], 2);
  EXPECT_EQ(j["shard"]["count"], 3);
  EXPECT_TRUE(j["episode"].is_null());
  EXPECT_EQ(j["libraries"]["box2d"], "2.4.1");
  EXPECT_EQ(text.find("wall"), std::string::npos);
  EXPECT_EQ(manifestPath("out/r.csv"), "out/r.csv.json");
  EXPECT_EQ(timingPath("out/r.csv"), "out/r.csv.timing.json");
}

TEST(BatchOutput, Timing) {
  std::vector<EpisodeRow> rows(2);
  for (EpisodeRow& row : rows) row.metrics.assign(metricRegistry().size(), NAN);
  rows[0].metrics[static_cast<std::size_t>(metricIndex("sim_time_s"))] = 30.0;
  rows[1].metrics[static_cast<std::size_t>(metricIndex("sim_time_s"))] = 10.0;
  EXPECT_EQ(totalSimTime(rows), 40.0);
  const auto j = nlohmann::json::parse(timingText({2.0, 2, 40.0}));
  EXPECT_EQ(j["episodes_per_s"], 1.0);
  EXPECT_EQ(j["sim_s_per_wall_s"], 20.0);
}

}  // namespace
}  // namespace ab
