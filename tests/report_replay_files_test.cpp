// The report's replays beside the page: a side file is a script handing its replay to the page,
// the page names side files and carries only the embedded replays (safe inside their script
// element), its size does not grow with the number of side-file replays, and a new report
// removes the side files of the previous one and nothing else.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "analysis/report/replay_files.hpp"
#include "analysis/report/report_data.hpp"
#include "analysis/report/report_page.hpp"

namespace ab {
namespace {

namespace fs = std::filesystem;

class ReplayFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("ab_replay_files_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string read(const fs::path& path) const {
    std::ifstream in(dir_ / path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  fs::path dir_;
};

// A replay of about `bytes` bytes of JSON.
nlohmann::json replayOf(std::size_t bytes, const std::string& event = "moved") {
  return {{"events", {{{"t", 1.5}, {"what", event}}}}, {"frames", std::string(bytes, 'f')}};
}

TEST_F(ReplayFiles, ASideFileIsAScriptThatHandsItsReplayToThePage) {
  EXPECT_EQ(replayFileName(0, 1, 7), "replays/0-1-7.js");
  const StoredReplay side =
      storeReplay(dir_, "0:1:7", replayFileName(0, 1, 7), replayOf(10), false);
  EXPECT_EQ(side.file, "replays/0-1-7.js");
  EXPECT_TRUE(side.embedded.empty());
  const std::string json = replayOf(10).dump();
  EXPECT_EQ(side.bytes, json.size());
  EXPECT_EQ(read("replays/0-1-7.js"), "aislebenchReplay(\"0:1:7\",\n" + json + ");\n");
  // Embedded, nothing is written and no string can end the element holding it.
  const StoredReplay inline_replay =
      storeReplay(dir_, "0:1:8", replayFileName(0, 1, 8), replayOf(10, "a </script> b"), true);
  EXPECT_TRUE(inline_replay.file.empty());
  EXPECT_FALSE(fs::exists(dir_ / "replays/0-1-8.js"));
  EXPECT_NE(inline_replay.embedded.find("a <\\/script> b"), std::string::npos);
}

TEST_F(ReplayFiles, ThePageNamesSideFilesAndHoldsOnlyTheEmbeddedReplays) {
  ReportInput in;
  in.replays["0:0:1"] =
      storeReplay(dir_, "0:0:1", replayFileName(0, 0, 1), replayOf(100, "in a side file"), false);
  in.replays["0:0:2"] =
      storeReplay(dir_, "0:0:2", replayFileName(0, 0, 2), replayOf(100, "in the page"), true);
  const nlohmann::json data = reportData(in);
  EXPECT_EQ(data["replays"]["0:0:1"]["file"], "replays/0-0-1.js");
  EXPECT_EQ(data["replays"]["0:0:2"]["embedded"], true);
  const std::string page = reportPage(data, in.replays);
  EXPECT_EQ(page.find("in a side file"), std::string::npos);
  EXPECT_NE(page.find("<script type=\"application/json\" id=\"replay-0:0:2\">{"),
            std::string::npos);
  EXPECT_NE(page.find("in the page"), std::string::npos);
  EXPECT_EQ(page.find("<!--INLINE"), std::string::npos);
  // The page's policy lets it load the scripts beside it and nothing else.
  EXPECT_NE(page.find("script-src 'self' 'unsafe-inline'"), std::string::npos);
}

TEST_F(ReplayFiles, ThePageDoesNotGrowWithTheReplaysInSideFiles) {
  ReportInput in;
  const std::size_t empty = reportPage(reportData(in)).size();
  for (int e = 0; e < 500; ++e) {
    const std::string key = replayKey(0, "0", std::to_string(e));
    in.replays[key] = storeReplay(dir_, key, replayFileName(0, 0, e), replayOf(20000), false);
  }
  const std::size_t page = reportPage(reportData(in), in.replays).size();
  // 500 replays of 20 kB in side files: the page grows by their names only (under 100 bytes
  // each), while the side files hold the 10 MB.
  EXPECT_LT(page - empty, 500u * 100u);
  EXPECT_GT(fs::file_size(dir_ / "replays/0-0-499.js"), 20000u);
}

TEST_F(ReplayFiles, ANewReportRemovesThePreviousSideFilesOnly) {
  storeReplay(dir_, "0:0:1", replayFileName(0, 0, 1), replayOf(10), false);
  std::ofstream(dir_ / "replays" / "notes.txt") << "the user's";
  clearReplayFiles(dir_);
  EXPECT_FALSE(fs::exists(dir_ / "replays/0-0-1.js"));
  EXPECT_TRUE(fs::exists(dir_ / "replays/notes.txt"));
  fs::remove(dir_ / "replays/notes.txt");
  storeReplay(dir_, "0:0:1", replayFileName(0, 0, 1), replayOf(10), false);
  clearReplayFiles(dir_);
  EXPECT_FALSE(fs::exists(dir_ / "replays"));  // an emptied folder of ours goes too
  clearReplayFiles(dir_ / "missing");          // nothing to clear: no error
}

}  // namespace
}  // namespace ab
