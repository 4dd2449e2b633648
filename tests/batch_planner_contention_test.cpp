// Every registered deterministic planner gives the same CSV bytes on a quiet single worker and on
// two workers while busy threads compete for every core: nothing a planner does may depend on
// the clock or on how the threads are scheduled (OMPL seeds some of its RNGs from the clock).
#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "batch/results/result_csv.hpp"
#include "batch/runner/batch_runner.hpp"
#include "robot/planning/planner_registry.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

// Spinning threads, two per core (at most 8), from construction to destruction: the batch's
// workers are preempted at arbitrary points. Joined in the destructor, also when a test fails.
class CpuContention {
 public:
  CpuContention() {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const unsigned n = std::min(8u, 2 * cores);
    for (unsigned i = 0; i < n; ++i)
      threads_.emplace_back([this] {
        while (!stop_.load(std::memory_order_relaxed)) {
        }
      });
  }
  CpuContention(const CpuContention&) = delete;
  CpuContention& operator=(const CpuContention&) = delete;
  ~CpuContention() {
    stop_.store(true);
    for (std::thread& t : threads_) t.join();
  }
  std::size_t threads() const { return threads_.size(); }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

// One config per deterministic planner, one episode of three planning queries on the store plan.
// The budgets are small so the whole matrix runs in a few seconds, but large enough that every
// tree outgrows a GNAT leaf (more than 50 states) and the optimising planners prune.
ScenarioSet everyPlanner() {
  std::string names;
  for (const PlannerInfo& info : plannerRegistry())
    if (info.deterministic) names += (names.empty() ? "" : ", ") + std::string(info.name);
  return loadScenarioText("base: " AB_SOURCE_DIR
                          "/scenarios/grocery.yaml\n"
                          "episodes: 1\n"
                          "mission: {strategy: plan_queries, queries: {count: 3}}\n"
                          "planner: {smoother: shortcut, max_iterations: 1500, fmt_samples: 300,"
                          " batch_samples: 60}\n"
                          "matrix: {planner.name: [" +
                              names + "]}\n",
                          "contention.yaml");
}

TEST(BatchPlannerContention, EveryPlannerGivesTheQuietBytesUnderCpuContention) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const ScenarioSet set = everyPlanner();
  std::size_t planners = 0;
  for (const PlannerInfo& info : plannerRegistry()) planners += info.deterministic ? 1 : 0;
  ASSERT_EQ(set.configs.size(), planners);

  BatchOptions quiet;
  quiet.jobs = 1;
  const std::string expected = resultCsv(set, runBatch(set, runEpisode, quiet).rows);
  ASSERT_EQ(expected.find(",error,"), std::string::npos) << expected;
  ASSERT_EQ(std::count(expected.begin(), expected.end(), '\n'),
            static_cast<std::ptrdiff_t>(1 + planners));

  BatchOptions busy;
  busy.jobs = 2;
  std::string loaded;
  {
    const CpuContention contention;
    ASSERT_GT(contention.threads(), 0u);
    loaded = resultCsv(set, runBatch(set, runEpisode, busy).rows);
  }
  EXPECT_EQ(loaded, expected);
}

}  // namespace
}  // namespace ab
