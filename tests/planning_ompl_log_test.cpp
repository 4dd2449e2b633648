// The OMPL benchmark log text: the header lines and per-planner blocks in the order and wording
// ompl_benchmark_statistics.py (OMPL 1.5.2) parses, properties sorted, one line per run.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "sim/grading/ompl_benchmark_log.hpp"

namespace ab {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(PlanningOmplLog, LayoutFollowsSaveResultsToStream) {
  OmplBenchmarkLog log("store");
  log.setExperimentProperty("max iterations INTEGER", "20000");
  log.setPlannerSetting("geometric_RRTConnect", "range", "0");
  log.addRun("geometric_RRTConnect", {{"solved BOOLEAN", "1"}, {"iterations INTEGER", "12"}});
  log.addRun("geometric_RRTConnect", {{"solved BOOLEAN", "0"}});
  log.addRun("geometric_RRTstar", {{"solved BOOLEAN", "1"}});
  const std::vector<std::string> l = lines(log.text());
  const std::vector<std::string> head = {"OMPL version 1.5.2",
                                         "Experiment store",
                                         "1 experiment properties",
                                         "max iterations INTEGER = 20000",
                                         "Running on aislebench",
                                         "Starting at unrecorded",
                                         "<<<|"};
  ASSERT_GT(l.size(), 30u);
  for (std::size_t i = 0; i < head.size(); ++i) EXPECT_EQ(l[i], head[i]);
  auto at = [&](const std::string& s) {
    for (std::size_t i = 0; i < l.size(); ++i)
      if (l[i] == s) return static_cast<long>(i);
    return -1L;
  };
  EXPECT_GE(at("0 is the random seed"), 0);
  EXPECT_GE(at("2 runs per planner"), 0);
  EXPECT_GE(at("1 enum type"), 0);
  EXPECT_EQ(l[at("1 enum type") + 1].rfind("status|Unknown status|Invalid start|", 0), 0u);
  const long p = at("2 planners");
  ASSERT_GE(p, 0);
  const std::vector<std::string> block = {"geometric_RRTConnect",
                                          "1 common properties",
                                          "range = 0",
                                          "2 properties for each run",
                                          "iterations INTEGER",
                                          "solved BOOLEAN",
                                          "2 runs",
                                          "12; 1; ",
                                          "; 0; ",
                                          ".",
                                          "geometric_RRTstar"};
  for (std::size_t i = 0; i < block.size(); ++i) EXPECT_EQ(l[p + 1 + i], block[i]);
  EXPECT_EQ(l.back(), ".");
}

}  // namespace
}  // namespace ab
