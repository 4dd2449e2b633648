// The built tool's compare, check and report commands on small synthetic CSVs and manifests:
// exit codes (0 / 1 / 2), refusal of mismatched runs, the JUnit file and the HTML report.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/compare_test_support.hpp"

namespace ab {
namespace {

namespace fs = std::filesystem;
using testing_support::CsvBuilder;

class CompareE2E : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test and process: CTest runs these tests in parallel processes.
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("ab_compare_e2e_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }

  // A run whose drift is scale * (1 + i/10) on seeds s0..s19, with a manifest.
  void writeRun(const std::string& name, double scale, const std::string& digest) const {
    CsvBuilder b({}, {"drift_final_m", "waypoints_reached"});
    for (int i = 0; i < 20; ++i)
      b.row({}, testing_support::seedName("s", i), {scale * (1.0 + i / 10.0), 9});
    write(name, b.text());
    write(name + ".json",
          "{\"scenario\": {\"source\": \"x.yaml\", \"digest\": \"" + digest + "\"}}");
  }

  // Runs the tool; returns its exit code, stdout+stderr in `output`.
  int tool(const std::string& args, std::string& output) const {
    const std::string log = path("out.txt");
    const int status =
        std::system((std::string(AB_TOOL) + " " + args + " > " + log + " 2>&1").c_str());
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    output = ss.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_;
};

TEST_F(CompareE2E, CompareIdenticalRunsShowsNoChange) {
  writeRun("a.csv", 1.0, "00ce99ff626b2d37");
  std::string out;
  ASSERT_EQ(tool("compare " + path("a.csv") + " " + path("a.csv"), out), 0) << out;
  EXPECT_NE(out.find("drift_final_m"), std::string::npos) << out;
  EXPECT_EQ(out.find("WORSE"), std::string::npos) << out;
  EXPECT_EQ(out.find("better  "), std::string::npos) << out;
  ASSERT_EQ(tool("compare --format json " + path("a.csv") + " " + path("a.csv"), out), 0);
  EXPECT_EQ(out.find("\"verdict\": \"worse\""), std::string::npos);
  EXPECT_NE(out.find("\"verdict\": \"no change\""), std::string::npos);
}

TEST_F(CompareE2E, CompareRefusesDifferentScenariosUnlessForced) {
  writeRun("a.csv", 1.0, "00ce99ff626b2d37");
  writeRun("b.csv", 1.5, "ffffffffffffffff");
  std::string out;
  EXPECT_EQ(tool("compare " + path("a.csv") + " " + path("b.csv"), out), 2);
  EXPECT_NE(out.find("scenario digests differ"), std::string::npos) << out;
  ASSERT_EQ(tool("compare --force --format md " + path("a.csv") + " " + path("b.csv"), out), 0);
  EXPECT_NE(out.find("**WORSE**"), std::string::npos) << out;
  EXPECT_EQ(tool("compare --format html " + path("a.csv") + " " + path("a.csv"), out), 2);
  EXPECT_EQ(tool("compare " + path("a.csv") + " " + path("missing.csv"), out), 2);
}

TEST_F(CompareE2E, CheckExitCodesAndJUnit) {
  writeRun("base.csv", 1.0, "00ce99ff626b2d37");
  writeRun("same.csv", 1.0, "00ce99ff626b2d37");
  writeRun("worse.csv", 1.5, "00ce99ff626b2d37");
  write("t.yaml",
        "metrics:\n  drift_final_m: {mean_max: 2.5, max_increase_pct: 10}\n"
        "  waypoints_reached: {median_min: 9}\n");
  std::string out;
  const std::string check = "check --thresholds " + path("t.yaml") + " --baseline " +
                            path("base.csv") + " --junit " + path("j.xml") + " ";
  EXPECT_EQ(tool(check + path("same.csv"), out), 0) << out;
  EXPECT_NE(out.find("0 of 3 checks failed"), std::string::npos) << out;
  EXPECT_EQ(tool(check + path("worse.csv"), out), 1) << out;
  EXPECT_NE(out.find("2 of 3 checks failed"), std::string::npos) << out;  // mean 2.925, +50 %
  std::ifstream junit(path("j.xml"));
  std::stringstream xml;
  xml << junit.rdbuf();
  EXPECT_NE(xml.str().find("tests=\"3\" failures=\"2\""), std::string::npos) << xml.str();
  // Bad threshold file: exit 2, naming file, line and key.
  write("bad.yaml", "metrics:\n  drift_final_m: {mean_mx: 1}\n");
  EXPECT_EQ(tool("check --thresholds " + path("bad.yaml") + " " + path("same.csv"), out), 2);
  EXPECT_NE(out.find("bad.yaml:2: drift_final_m.mean_mx: unknown bound"), std::string::npos) << out;
}

TEST_F(CompareE2E, ReportWritesOnePageWithTheComparison) {
  writeRun("a.csv", 1.0, "00ce99ff626b2d37");
  writeRun("b.csv", 1.2, "00ce99ff626b2d37");
  std::string out;
  ASSERT_EQ(
      tool("report " + path("a.csv") + " " + path("b.csv") + " -o " + path("rep") + " --no-replays",
           out),
      0)
      << out;
  std::ifstream page(path("rep/index.html"));
  std::stringstream html;
  html << page.rdbuf();
  EXPECT_NE(html.str().find("\"comparisons\":[{"), std::string::npos);
  EXPECT_NE(html.str().find("drift_final_m"), std::string::npos);
  // Runs with different digests are refused unless forced, as by compare.
  writeRun("c.csv", 1.0, "1111111111111111");
  EXPECT_EQ(tool("report " + path("a.csv") + " " + path("c.csv") + " -o " + path("rep2"), out), 2);
}

}  // namespace
}  // namespace ab
