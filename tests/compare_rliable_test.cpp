// rliable's summaries on data whose answers are known by hand: the IQM trims a quarter at each
// end, the profile counts episodes at or above each k, the paired probability of improvement
// counts wins and half ties per seed and averages strata, and the bootstrap intervals contain
// the estimate, collapse for identical runs and are the same on every call. compareRuns attaches
// the summary of blocks collected, and the text and JSON reports show it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "analysis/compare/compare_report.hpp"
#include "analysis/compare/rliable.hpp"
#include "analysis/compare/run_compare.hpp"
#include "tests/compare_test_support.hpp"

namespace ab {
namespace {

TEST(Rliable, InterquartileMeanDropsAQuarterAtEachEnd) {
  EXPECT_DOUBLE_EQ(interquartileMean({1, 2, 3, 4, 5, 6, 7, 8}), 4.5);  // mean of 3..6
  EXPECT_DOUBLE_EQ(interquartileMean({0, 0, 5, 5, 5, 5, 100, 100}), 5.0);
  EXPECT_DOUBLE_EQ(interquartileMean({2, 4, 9}), 5.0);  // n < 4: nothing trimmed
  EXPECT_DOUBLE_EQ(interquartileMean({}), 0.0);
}

TEST(Rliable, PerformanceProfileCountsValuesAtOrAboveK) {
  const std::vector<double> v = {0, 1, 1, 3};
  EXPECT_DOUBLE_EQ(fractionAtLeast(v, 0), 1.0);
  EXPECT_DOUBLE_EQ(fractionAtLeast(v, 1), 0.75);
  EXPECT_DOUBLE_EQ(fractionAtLeast(v, 2), 0.25);
  EXPECT_DOUBLE_EQ(fractionAtLeast(v, 4), 0.0);
}

TEST(Rliable, PairedProbabilityOfImprovementCountsHalfTiesAndAveragesStrata) {
  // Stratum 1: 2 wins, 1 tie, 1 loss of 4 -> 2.5 / 4; stratum 2: all wins -> 1.
  const std::vector<PairedStratum> strata = {{"a", {1, 1, 2, 3}, {2, 3, 2, 0}},
                                             {"b", {0, 0}, {1, 1}}};
  EXPECT_DOUBLE_EQ(pairedProbabilityOfImprovement(strata), (0.625 + 1.0) / 2.0);
  EXPECT_DOUBLE_EQ(pairedProbabilityOfImprovement({{"x", {1, 2}, {1, 2}}}), 0.5);
}

TEST(Rliable, PairingSeesAShiftThatTheSpreadBetweenSeedsHides) {
  // Seeds differ a lot (0..11 blocks) but the candidate collects one more on every seed.
  PairedStratum s{"all", {}, {}};
  for (int i = 0; i < 24; ++i) {
    s.base.push_back(i % 12);
    s.candidate.push_back(i % 12 + 1);
  }
  const RliableSummary r = rliableSummary("blocks_collected", {s}, {2000});
  EXPECT_EQ(r.pairs, 24u);
  EXPECT_DOUBLE_EQ(r.p_improvement, 1.0);
  EXPECT_DOUBLE_EQ(r.p_improvement_ci.lo, 1.0);  // every resample wins every pair
  EXPECT_DOUBLE_EQ(r.iqm_diff, 1.0);
  EXPECT_GT(r.iqm_diff_ci.lo, 0.0);
  EXPECT_LE(r.base_iqm_ci.lo, r.base_iqm);
  EXPECT_GE(r.base_iqm_ci.hi, r.base_iqm);
  // The two runs' own intervals overlap: unpaired, the shift would not look significant.
  EXPECT_LT(r.candidate_iqm_ci.lo, r.base_iqm_ci.hi);
  ASSERT_EQ(r.thresholds.size(), 13u);  // k = 0..12
  EXPECT_DOUBLE_EQ(r.base_profile[12], 0.0);
  EXPECT_DOUBLE_EQ(r.candidate_profile[12], 2.0 / 24.0);
  EXPECT_DOUBLE_EQ(r.candidate_profile[0], 1.0);
  const RliableSummary again = rliableSummary("blocks_collected", {s}, {2000});
  EXPECT_EQ(again.iqm_diff_ci.lo, r.iqm_diff_ci.lo);
  EXPECT_EQ(again.base_profile_ci[5].hi, r.base_profile_ci[5].hi);
}

TEST(Rliable, IdenticalRunsHaveAZeroDifferenceAndAnEvenChance) {
  const PairedStratum s{"all", {0, 2, 3, 5, 5, 7}, {0, 2, 3, 5, 5, 7}};
  const RliableSummary r = rliableSummary("blocks_collected", {s}, {500});
  EXPECT_DOUBLE_EQ(r.iqm_diff_ci.lo, 0.0);
  EXPECT_DOUBLE_EQ(r.iqm_diff_ci.hi, 0.0);
  EXPECT_DOUBLE_EQ(r.p_improvement_ci.lo, 0.5);
  EXPECT_DOUBLE_EQ(r.p_improvement_ci.hi, 0.5);
}

TEST(Rliable, CompareReportsCarryTheSummaryOfBlocksCollected) {
  using testing_support::CsvBuilder;
  CsvBuilder base({"k"}, {"blocks_collected"}), candidate({"k"}, {"blocks_collected"});
  for (int i = 0; i < 10; ++i) {
    const std::string seed = testing_support::seedName("s", i);
    base.row({"a"}, seed, {static_cast<double>(i % 5)});
    candidate.row({"a"}, seed, {static_cast<double>(i % 5 + (i < 5 ? 1 : 0))});
  }
  // A timed-out episode measured nothing: its pair is dropped.
  base.row({"a"}, "s10", {3.0}, "timeout");
  candidate.row({"a"}, "s10", {3.0});
  const RunComparison c = compareRuns(base.table("base.csv"), candidate.table("candidate.csv"), {});
  ASSERT_TRUE(c.rliable.has_value());
  EXPECT_EQ(c.rliable->pairs, 10u);
  EXPECT_DOUBLE_EQ(c.rliable->p_improvement, 0.75);  // 5 wins, 5 ties
  const std::string text = compareReport(c, ReportFormat::Text);
  EXPECT_NE(text.find("IQM"), std::string::npos);
  EXPECT_NE(text.find("P(candidate > base) + 1/2 P(equal), paired by seed: 0.750"),
            std::string::npos);
  const auto j = nlohmann::json::parse(compareReport(c, ReportFormat::Json));
  EXPECT_DOUBLE_EQ(j["rliable"]["p_improvement"]["value"].get<double>(), 0.75);
  EXPECT_EQ(j["rliable"]["profile"]["thresholds"].size(), 6u);  // k = 0..5
}

}  // namespace
}  // namespace ab
