// `aislebench reach`: the built-in store's verdict per block with the reason for the two deep
// blocks and the count the CSV's blocks_reachable has; an unknown scenario is bad input (2).
#include <gtest/gtest.h>

#include <string>

#include "tests/tool_runner.hpp"

namespace ab {
namespace {

TEST(CliReach, BuiltInStorePerBlock) {
  const test::ToolResult r = test::runTool("reach");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("block 0 at (2.620, 3.589, 0.575) on north_island_s: reachable"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("block 3 at (-1.330, -4.053, 0.575) on south_island_s: collision: the "
                       "arm_5 link hits south_island_s's board at 0.54 m (0.397 m deep"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("blocks_reachable 8 of blocks_total 10"), std::string::npos) << r.out;
}

TEST(CliReach, UnknownScenarioIsBadInput) {
  const test::ToolResult r = test::runTool("reach no-such-scenario");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("no-such-scenario"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace ab
