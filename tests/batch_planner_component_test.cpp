// Planners as components: the exact visibility-graph planner (not OMPL) runs through the same
// interface as OMPL's and finds the optimum; a planner registered in code runs the plan_queries
// mission with its own parameters; unknown planner names and parameters are load errors naming
// the registered planners; a planner that throws is an error row naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/episode/episode.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

// Plans the straight segment when every cell along it is free, else fails (a test planner).
// planner.params.samples: points checked along the segment; fail_after: throw after this many
// plans (0 = never).
class StraightLine final : public Planner {
 public:
  explicit StraightLine(const PlannerContext& c)
      : cspace_(c.cspace),
        samples_(static_cast<int>(c.params.get("samples"))),
        fail_after_(static_cast<int>(c.params.get("fail_after"))) {}
  PlanAttempt plan(const PlanQuery& q) override {
    if (fail_after_ > 0 && ++plans_ > fail_after_) throw std::runtime_error("out of ideas");
    PlanAttempt a;
    a.iterations = 1;
    const GridGeometry& g = cspace_.geometry;
    for (int i = 0; i <= samples_; ++i) {
      const Eigen::Vector2d p = q.start_m + (q.goal_m - q.start_m) * (double(i) / samples_);
      ++a.collision_checks;
      if (cspace_.blocked(g.cellX(p.x()), g.cellY(p.y()))) {
        a.status = "Blocked";
        return a;
      }
    }
    a.solved = true;
    a.status = "Exact solution";
    a.path_m = {q.start_m, q.goal_m};
    return a;
  }

 private:
  const BinaryGrid& cspace_;
  int samples_, fail_after_, plans_ = 0;
};

class PlannerComponent : public ::testing::Test {
 protected:
  PlannerComponent() : components_(componentsWithBuiltins()) {
    components_.planners.add(
        {"straight_line",
         "the straight segment or nothing (test)",
         {{"samples", "", 200.0, 2.0, 10000.0, "points checked along the segment"},
          {"fail_after", "", 0.0, 0.0, 100.0, "throw after this many plans, 0 = never"}},
         [](const PlannerContext& c) { return std::make_unique<StraightLine>(c); }});
  }
  ScenarioSet load(const std::string& planner) {
    LoadOptions options;
    options.components = &components_;
    return loadScenarioText("base: " AB_SOURCE_DIR "/scenarios/grocery.yaml\n"
                            "mission: {strategy: plan_queries, queries: {count: 6}}\n"
                            "planner:\n" + planner,
                            "t.yaml", options);
  }
  EpisodeRow run(const std::string& planner) {
    return runEpisode(load(planner).configs.at(0), 0, 0, false).row;
  }
  static double metric(const EpisodeRow& row, const char* name) {
    return row.metrics.at(static_cast<std::size_t>(metricIndex(name)));
  }
  Components components_;
};

TEST_F(PlannerComponent, TheVisibilityPlannerIsExactThroughTheSameInterface) {
  const EpisodeRow row = run("  name: visibility\n  smoother: none\n");
  ASSERT_EQ(row.status, EpisodeStatus::Ok) << row.message;
  EXPECT_EQ(metric(row, "plans"), 6.0);
  EXPECT_EQ(metric(row, "plan_failures"), 0.0);
  EXPECT_NEAR(metric(row, "path_ratio"), 1.0, 1e-9);  // it returns the optimum itself
  // An OMPL planner on the same queries finds longer paths.
  const EpisodeRow ompl = run("  name: rrtconnect\n  smoother: none\n");
  ASSERT_EQ(ompl.status, EpisodeStatus::Ok) << ompl.message;
  EXPECT_GT(metric(ompl, "path_ratio"), 1.0 + 1e-6);
}

TEST_F(PlannerComponent, APlannerRegisteredInCodePlansTheQueriesWithItsOwnParameters) {
  const EpisodeRow row = run("  name: straight_line\n  params: {samples: 50}\n");
  ASSERT_EQ(row.status, EpisodeStatus::Ok) << row.message;
  EXPECT_EQ(metric(row, "plans"), 6.0);
  // Straight segments across a store of shelves: some blocked, the solved ones near-optimal.
  EXPECT_GT(metric(row, "plan_failures"), 0.0);
  EXPECT_LT(metric(row, "plan_failures"), 6.0);
  const EpisodeRow finer = run("  name: straight_line\n  params: {samples: 500}\n");
  EXPECT_GT(metric(finer, "collision_checks"), metric(row, "collision_checks"));
}

TEST_F(PlannerComponent, UnknownPlannersAndParametersAreLoadErrors) {
  try {
    load("  name: rrtconect\n");
    FAIL() << "an unknown planner loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "planner.name");
    EXPECT_EQ(e.line(), 4);
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown planner 'rrtconect'"), std::string::npos) << what;
    for (const char* known : {"rrtconnect", "bitstar", "visibility", "straight_line"})
      EXPECT_NE(what.find(known), std::string::npos) << known << ": " << what;
  }
  try {
    load("  name: straight_line\n  params: {smaples: 5}\n");
    FAIL() << "an unknown planner parameter loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "planner.params.smaples");
  }
}

TEST_F(PlannerComponent, AThrowingPlannerIsAnErrorRowNamingIt) {
  const EpisodeRow row = run("  name: straight_line\n  params: {fail_after: 2}\n");
  EXPECT_EQ(row.status, EpisodeStatus::Error);
  // The planner study runs in the built-in stack, so the program is named first, as for any of
  // its parts.
  EXPECT_EQ(row.message, "robot program 'builtin_stack': planner 'straight_line': out of ideas");
}

}  // namespace
}  // namespace ab
