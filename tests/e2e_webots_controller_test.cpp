// End-to-end tests of Webots controllers run by the tool: the examples unchanged on seeded
// episodes, byte-identical for -j 1 and -j 2 and under --check-determinism; and controllers that
// raise, abort, exit non-zero, hang, ask for an unknown device or for a Supervisor, each
// costing its own rows only, each row saying what happened, the batch ending with exit 3.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "batch/results/csv_reader.hpp"
#include "tool_runner.hpp"

namespace {

namespace fs = std::filesystem;
using ab::test::runTool;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class WebotsE2e : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("ab_webots_e2e_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path out(const std::string& name) { return dir_ / name; }
  static fs::path source(const std::string& relative) { return fs::path(AB_SOURCE_DIR) / relative; }
  static inline fs::path dir_;
};

TEST_F(WebotsE2e, FaultsCostTheirOwnRowsAndSayWhatHappened) {
  const fs::path csv = out("faults.csv");
  const auto r =
      runTool("run " + source("tests/webots/faults.yaml").string() + " -j 2 -o " + csv.string());
  ASSERT_EQ(r.code, 3) << r.out;
  const ab::CsvTable table = ab::readCsvFile(csv.string());
  ASSERT_EQ(table.rows.size(), 14u) << r.out;
  const std::size_t status = table.requireColumn("status");
  const std::size_t message = table.requireColumn("message");
  const std::size_t config = table.requireColumn("config");
  const std::size_t sim_time = table.requireColumn("sim_time_s");
  const char* expected[] = {"",
                            "exited with status 1: ValueError: the controller gave up at step 20",
                            "killed by signal 6 (SIGABRT)",
                            "exited with status 3",
                            "did not return to step within 3 s of wall time (killed)",
                            "the robot has no device named 'laser_9000'",
                            "Supervisor refused"};
  for (const auto& row : table.rows) {
    const int c = std::stoi(row[config]);
    SCOPED_TRACE("config " + std::to_string(c) + ": " + row[message]);
    if (c == 0) {
      EXPECT_NE(row[status], "error");
      continue;
    }
    EXPECT_EQ(row[status], "error");
    EXPECT_NE(row[message].find(expected[c]), std::string::npos);
    // Scored as far as it got: the failing controllers stepped 20 times (0.64 s) or fewer.
    EXPECT_LE(std::stod(row[sim_time]), 0.7);
  }
}

TEST_F(WebotsE2e, AnIsolatedEpisodePastItsWallLimitNamesTheController) {
  // The controller hangs between steps; the episode's wall-clock limit (2 s) comes before the
  // step's (100 s), so the worker is killed while the Webots program waits on the controller.
  const fs::path csv = out("wall_limit.csv");
  const auto r = runTool("run reference-waypoints -n 1 --set sim.max_time_s=4 --controller " +
                         source("tests/webots/controllers/hangs.py").string() +
                         " --isolate --episode-wall-limit 2 --step-wall-limit 100 -o " +
                         csv.string());
  ASSERT_EQ(r.code, 3) << r.out;
  const ab::CsvTable table = ab::readCsvFile(csv.string());
  ASSERT_EQ(table.rows.size(), 1u) << r.out;
  EXPECT_EQ(table.rows[0][table.requireColumn("message")],
            "wall-clock limit exceeded (2 s) in Webots controller 'hangs.py'");
}

TEST_F(WebotsE2e, FaultRowsAreTheSameForAnyJobs) {
  const fs::path one = out("faults_j1.csv");
  const fs::path two = out("faults_j2.csv");
  const std::string scenario = source("tests/webots/faults.yaml").string();
  ASSERT_EQ(runTool("run " + scenario + " -j 1 -o " + one.string()).code, 3);
  ASSERT_EQ(runTool("run " + scenario + " -j 2 -o " + two.string()).code, 3);
  EXPECT_EQ(readFile(one), readFile(two));
}

TEST_F(WebotsE2e, PythonExampleIsDeterministicForAnyJobs) {
  const std::string controller =
      source("examples/webots/turn_then_drive/turn_then_drive.py").string();
  const std::string common =
      "run reference-waypoints -n 4 --set sim.max_time_s=60 --controller " + controller;
  const fs::path one = out("example_j1.csv");
  const fs::path two = out("example_j2.csv");
  const auto a = runTool(common + " -j 1 -o " + one.string());
  ASSERT_TRUE(a.code == 0) << a.out;
  const auto b = runTool(common + " -j 2 --check-determinism -o " + two.string());
  ASSERT_TRUE(b.code == 0) << b.out;
  EXPECT_EQ(readFile(one), readFile(two));
  const ab::CsvTable table = ab::readCsvFile(one.string());
  const std::size_t distance = table.requireColumn("distance_m");
  const std::size_t drift = table.requireColumn("drift_final_m");
  for (const auto& row : table.rows) {
    EXPECT_GT(std::stod(row[distance]), 1.0);  // it drove
    EXPECT_FALSE(row[drift].empty());          // it reported its pose: drift is scored
  }
}

// The C and C++ examples, built against libController as a user's would be.
TEST_F(WebotsE2e, CAndCppExamplesAreDeterministicForAnyJobs) {
  for (const std::string controller : {AB_ROUTE_DRIVER, AB_WALL_FOLLOWER}) {
    SCOPED_TRACE(controller);
    const std::string common =
        "run reference-waypoints -n 4 --set sim.max_time_s=60 --controller " + controller;
    const fs::path one = out("compiled_j1.csv");
    const fs::path two = out("compiled_j2.csv");
    const auto a = runTool(common + " -j 1 -o " + one.string());
    ASSERT_EQ(a.code, 0) << a.out;
    const auto b = runTool(common + " -j 2 --check-determinism -o " + two.string());
    ASSERT_EQ(b.code, 0) << b.out;
    EXPECT_EQ(readFile(one), readFile(two));
    const ab::CsvTable table = ab::readCsvFile(one.string());
    const std::size_t distance = table.requireColumn("distance_m");
    for (const auto& row : table.rows) EXPECT_GT(std::stod(row[distance]), 1.0);
  }
}

TEST_F(WebotsE2e, AWebotsProjectRunsTheControllerItsWorldNames) {
  const fs::path csv = out("project.csv");
  const fs::path logs = out("project-logs");
  const auto r =
      runTool("run " + source("tests/webots/project/worlds/shop.wbt").string() +
              " -n 2 --set sim.max_time_s=5 --keep-logs " + logs.string() + " -o " + csv.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const ab::CsvTable table = ab::readCsvFile(csv.string());
  ASSERT_EQ(table.rows.size(), 2u);
  const std::size_t distance = table.requireColumn("distance_m");
  const std::size_t sim_time = table.requireColumn("sim_time_s");
  for (const auto& row : table.rows) {
    // 2 rad/s on 0.0985 m wheels for 2 s, less the wheels' lag: ~0.3 m; then it ended.
    EXPECT_GT(std::stod(row[distance]), 0.2);
    EXPECT_LT(std::stod(row[distance]), 0.45);
    EXPECT_NEAR(std::stod(row[sim_time]), 2.0, 0.05);
  }
  // The controller ran in its own folder and read the robot's customData from the world.
  const std::string log = readFile(logs / "c0_e0.log");
  EXPECT_NE(log.find("custom data: shop test"), std::string::npos) << log;
  // Its devices are the world's: the camera and display of its cameraSlot, the Hokuyo.
  EXPECT_NE(log.find("camera 240 135 2.0 True"), std::string::npos) << log;
  EXPECT_NE(log.find("display 360 360"), std::string::npos) << log;
  EXPECT_NE(log.find("lidar 667 4.1888 5.6"), std::string::npos) << log;
}

TEST_F(WebotsE2e, KeptLogsHoldTheOutputAndTheDisplay) {
  const fs::path logs = out("logs");
  const auto r = runTool("run reference-waypoints -n 1 --set sim.max_time_s=10 --controller " +
                         source("examples/webots/turn_then_drive/turn_then_drive.py").string() +
                         " --keep-logs " + logs.string() + " -o " + out("logs.csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(logs / "c0_e0.log"));
  // The controller drew its path on the display: the image is not blank.
  const cv::Mat image = cv::imread((logs / "c0_e0_display.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(image.cols, 360);
  ASSERT_EQ(image.rows, 360);
  int red = 0;
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u) {
      const cv::Vec3b bgr = image.at<cv::Vec3b>(v, u);
      red += bgr[2] == 255 && bgr[1] == 0 && bgr[0] == 0;
    }
  EXPECT_GT(red, 5);  // its path, pixel by pixel (0xFF0000)
}

}  // namespace
