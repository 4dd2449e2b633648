// The built tool's report and replay commands on a real short batch: the report re-simulates the
// episodes of a run from its manifest (the default selection and --replay) into side files, keeps
// its page's size and its number of replays bounded for a batch of many timeouts with the same
// bytes every time, a task changed since the run is refused by name, a robot setting changed
// since makes a note, and replay writes a WebM video and a PNG frame (with the head camera's
// inset when asked), refusing other file types with exit 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ab {
namespace {

namespace fs = std::filesystem;

class ReportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("ab_report_cli_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string read(const std::string& name) const {
    std::ifstream in(path(name), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  // Runs the tool in the test's directory; returns its exit code, stdout+stderr in `output`.
  int tool(const std::string& args, std::string& output) const {
    const std::string command =
        "cd " + dir_.string() + " && " + std::string(AB_TOOL) + " " + args + " > out.txt 2>&1";
    const int status = std::system(command.c_str());
    output = read("out.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
};

const std::string kShort = " --set sim.max_time_s=6";

TEST_F(ReportCli, ReportReplaysEpisodesFromTheRunsManifest) {
  fs::copy_file(std::string(AB_SOURCE_DIR) + "/scenarios/reference-waypoints.yaml", path("s.yaml"));
  fs::copy_file(std::string(AB_SOURCE_DIR) + "/scenarios/grocery.yaml", path("grocery.yaml"));
  std::string out;
  ASSERT_EQ(tool("run s.yaml -n 3 -j 1 -o run.csv", out), 0) << out;
  ASSERT_EQ(tool("report run.csv -o rep --replay 0:2", out), 0) << out;
  const std::string page = read("rep/index.html");
  EXPECT_NE(page.find("\"0:0:2\":{"), std::string::npos);  // the replay of episode 2
  EXPECT_NE(page.find("\"replays/0-0-2.js\""), std::string::npos);
  EXPECT_NE(read("rep/replays/0-0-2.js").find("aislebenchReplay(\"0:0:2\""), std::string::npos);
  EXPECT_EQ(page.find("\"0:0:1\":{"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("rep/replays/0-0-1.js")));
  // Three episodes: the default's five worst are all of them.
  ASSERT_EQ(tool("report run.csv -o rep2", out), 0) << out;
  const std::string all = read("rep2/index.html");
  for (const char* key : {"\"0:0:0\":{", "\"0:0:1\":{", "\"0:0:2\":{"})
    EXPECT_NE(all.find(key), std::string::npos) << key;
  // A robot setting changed since the run (not part of the digest): the replayed episode no
  // longer ends as its row did, and the page says so.
  std::string original = read("s.yaml");
  const std::size_t lag = original.find("tau_left_s: 0.6");
  ASSERT_NE(lag, std::string::npos);
  std::ofstream(path("s.yaml"), std::ios::binary)
      << std::string(original).replace(lag, 15, "tau_left_s: 2.5");
  ASSERT_EQ(tool("report run.csv -o rep4 --replay 0", out), 0) << out;
  EXPECT_NE(read("rep4/index.html").find("does not reproduce its row"), std::string::npos);
  std::ofstream(path("s.yaml"), std::ios::binary) << original;
  // A task that changed since the run: its replays would be other episodes.
  std::string yaml = read("s.yaml");
  const std::size_t point = yaml.find("[0, 2.4, -1]");
  ASSERT_NE(point, std::string::npos);
  std::ofstream(path("s.yaml"), std::ios::binary) << yaml.replace(point, 12, "[0, 2.5, -1]");
  EXPECT_EQ(tool("report run.csv -o rep3 --replay 1", out), 2);
  EXPECT_NE(out.find("run.csv.json"), std::string::npos) << out;
  EXPECT_NE(out.find("changed since the run"), std::string::npos) << out;
}

TEST_F(ReportCli, ThePageStaysBoundedForABatchOfManyTimeouts) {
  std::string out;
  // Every episode of the route stopped after 6 s: 30 timeouts, each a default replay.
  ASSERT_EQ(tool("run reference-waypoints -n 30 -j 2 -o run.csv" + kShort, out), 0) << out;
  ASSERT_EQ(tool("report run.csv -o bare --no-replays", out), 0) << out;
  ASSERT_EQ(tool("report run.csv -o rep", out), 0) << out;
  EXPECT_NE(out.find("10 of its 30 timeouts and errors not replayed"), std::string::npos) << out;
  std::size_t files = 0, side_bytes = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(path("rep/replays"))) {
    ++files;
    side_bytes += e.file_size();
  }
  EXPECT_EQ(files, 20u);  // --max-replays' default
  const std::string page = read("rep/index.html");
  // The page grows by the replays' names and a note, not by the replays themselves.
  EXPECT_LT(page.size(), read("bare/index.html").size() + 20 * 100 + 300);
  EXPECT_GT(side_bytes, 20u * 5000u);
  EXPECT_NE(page.find("not replayed"), std::string::npos);
  // The same bytes again, and a report into the same folder keeps only its own replays.
  const std::string side = read("rep/replays/0-0-19.js");
  ASSERT_EQ(tool("report run.csv -o rep", out), 0) << out;
  EXPECT_EQ(read("rep/index.html"), page);
  EXPECT_EQ(read("rep/replays/0-0-19.js"), side);
  ASSERT_EQ(tool("report run.csv -o rep --max-replays 3 --embed-replays 1", out), 0) << out;
  EXPECT_FALSE(fs::exists(path("rep/replays/0-0-19.js")));
  EXPECT_TRUE(fs::exists(path("rep/replays/0-0-1.js")));
  EXPECT_TRUE(fs::exists(path("rep/replays/0-0-2.js")));
  EXPECT_NE(read("rep/index.html").find("id=\"replay-0:0:0\""), std::string::npos);
}

TEST_F(ReportCli, ReplayWritesAVideoAndAFrame) {
  const std::string scenario = std::string(AB_SOURCE_DIR) + "/scenarios/reference-waypoints.yaml";
  std::string out;
  ASSERT_EQ(tool("replay " + scenario + " --episode 1" + kShort + " -o ep.webm", out), 0) << out;
  const std::string video = read("ep.webm");
  ASSERT_GT(video.size(), 1000u);
  EXPECT_EQ(video.substr(0, 4), "\x1a\x45\xdf\xa3");  // Matroska/WebM header
  ASSERT_EQ(tool("replay " + scenario + " --episode 1" + kShort + " -o f.png --at 3", out), 0)
      << out;
  EXPECT_EQ(read("f.png").substr(1, 3), "PNG");
  EXPECT_EQ(tool("replay " + scenario + " --episode 1 -o ep.gif", out), 2);
  EXPECT_NE(out.find("ep.gif"), std::string::npos) << out;
  EXPECT_EQ(tool("replay " + scenario + " --episode 1 -o f.png", out), 2);
  EXPECT_NE(out.find("--at"), std::string::npos) << out;
  // This route's robot has no head camera: no inset to show.
  EXPECT_EQ(tool("replay " + scenario + " --episode 1 -o c.png --at 3 --camera-inset", out), 2);
  EXPECT_NE(out.find("robot.sensors.camera.enabled"), std::string::npos) << out;
}

TEST_F(ReportCli, ReplayShowsTheHeadCameraAsAnInsetWhenAsked) {
  // The waypoint route with the head camera on: the stack reads it at 2 Hz from the start.
  const std::string run = "replay " + std::string(AB_SOURCE_DIR) +
                          "/scenarios/reference-waypoints.yaml --episode 0" + kShort +
                          " --set robot.sensors.camera.enabled=true --at 5";
  std::string out;
  ASSERT_EQ(tool(run + " -o plain.png", out), 0) << out;
  ASSERT_EQ(tool(run + " -o inset.png --camera-inset", out), 0) << out;
  EXPECT_EQ(read("inset.png").substr(1, 3), "PNG");
  EXPECT_NE(read("inset.png"), read("plain.png"));
}

}  // namespace
}  // namespace ab
