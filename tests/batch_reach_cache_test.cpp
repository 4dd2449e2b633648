// The batch's shared reach analyses: workers asking for one key at once compute it once and all
// read its count, each key is computed once, a computation that throws is tried again, and
// worker resources built on one cache share it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "sim/episode/worker_resources.hpp"
#include "sim/grading/reach_cache.hpp"

namespace ab {
namespace {

TEST(BatchReachCache, ConcurrentWorkersComputeAKeyOnce) {
  ReachCache cache;
  std::atomic<int> calls{0};
  std::vector<int> got(8, -1);
  std::vector<std::thread> workers;
  for (std::size_t w = 0; w < got.size(); ++w)
    workers.emplace_back([&, w] {
      got[w] = cache.count("store", [&] {
        ++calls;
        // Long enough for the other workers to ask meanwhile.
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        return 7;
      });
    });
  for (std::thread& t : workers) t.join();
  EXPECT_EQ(calls.load(), 1);
  for (int g : got) EXPECT_EQ(g, 7);
  EXPECT_EQ(cache.computed(), 1);
}

TEST(BatchReachCache, EachKeyHasItsOwnCount) {
  ReachCache cache;
  int calls = 0;
  EXPECT_EQ(cache.count("a", [&] { return ++calls, 3; }), 3);
  EXPECT_EQ(cache.count("b", [&] { return ++calls, 5; }), 5);
  EXPECT_EQ(cache.count("a", [&] { return ++calls, 99; }), 3);
  EXPECT_EQ(calls, 2);
}

TEST(BatchReachCache, AFailedComputationIsTriedAgain) {
  ReachCache cache;
  EXPECT_THROW(cache.count("a", []() -> int { throw std::runtime_error("no store"); }),
               std::runtime_error);
  EXPECT_EQ(cache.count("a", [] { return 4; }), 4);
  EXPECT_EQ(cache.computed(), 1);
}

TEST(BatchReachCache, WorkersOfOneBatchShareIt) {
  const auto shared = std::make_shared<ReachCache>();
  WorkerResources first(shared), second(shared), alone;
  int calls = 0;
  const auto compute = [&] { return ++calls, 6; };
  EXPECT_EQ(first.reachable("k", compute), 6);
  EXPECT_EQ(second.reachable("k", compute), 6);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(alone.reachable("k", compute), 6);  // no shared cache: its own analysis
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace ab
