// Comparing synthetic runs whose right answer is known: a real shift is found, a change inside
// the practical band is not, pairing by seed finds a shift the unpaired test misses, identical
// files show no change, cut-short episodes count through status_ok, and mismatched runs refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/compare/compare_report.hpp"
#include "analysis/compare/run_compare.hpp"
#include "robot/api/input_error.hpp"
#include "robot/rng/rng.hpp"
#include "tests/compare_test_support.hpp"

namespace ab {
namespace {

using testing_support::CsvBuilder;

const std::vector<std::string> kMetrics = {"drift_final_m", "waypoints_reached"};

// Finds a metric's comparison in the first configuration.
const MetricComparison& metric(const RunComparison& c, const std::string& name) {
  for (const MetricComparison& m : c.groups.at(0).metrics)
    if (m.traits.name == name) return m;
  throw std::runtime_error("no metric " + name);
}

// Base drift values with a spread between seeds; the candidate is f(base, noise draw).
template <class F>
std::pair<RunTable, RunTable> runs(int n, double spread, F candidate_of,
                                   const std::string& candidate_seed_prefix = "s") {
  Rng rng(42);
  CsvBuilder base({}, kMetrics), candidate({}, kMetrics);
  for (int i = 0; i < n; ++i) {
    const double x = 1.0 + spread * rng.normal();
    const double noise = rng.normal();
    base.row({}, testing_support::seedName("s", i), {x, 9.0});
    candidate.row({}, testing_support::seedName(candidate_seed_prefix, i),
                  {candidate_of(x, noise), 9.0});
  }
  return {base.table("base.csv"), candidate.table("candidate.csv")};
}

TEST(CompareRuns, RealShiftIsWorse) {
  // Drift up by 30 % with a little noise: paired Wilcoxon, every difference positive.
  const auto [base, candidate] =
      runs(30, 0.1, [](double x, double e) { return 1.3 * x + 0.01 * e; });
  const RunComparison c = compareRuns(base, candidate, {});
  const MetricComparison& drift = metric(c, "drift_final_m");
  EXPECT_TRUE(drift.paired);
  EXPECT_EQ(drift.test, TestKind::Wilcoxon);
  EXPECT_EQ(drift.n_base, 30u);
  EXPECT_LT(drift.p_value, 1e-6);  // all 30 of one sign: 2 / 2^30
  EXPECT_NEAR(drift.rel_change, 0.3, 0.02);
  EXPECT_GT(drift.diff_ci.lo, 0.25);
  EXPECT_EQ(drift.verdict, Verdict::Worse);
  EXPECT_EQ(metric(c, "waypoints_reached").verdict, Verdict::NoChange);
  EXPECT_TRUE(anyWorse(c));
  // The same shift the other way is better (drift: lower is better).
  const RunComparison back = compareRuns(candidate, base, {});
  EXPECT_EQ(metric(back, "drift_final_m").verdict, Verdict::Better);
}

TEST(CompareRuns, ChangeInsidePracticalBandIsNoChange) {
  // A consistent 1 % increase is significant but inside the 5 % band; at a 0.5 % band it counts.
  const auto [base, candidate] =
      runs(30, 0.1, [](double x, double e) { return 1.01 * x + 0.001 * e; });
  const MetricComparison drift = metric(compareRuns(base, candidate, {}), "drift_final_m");
  EXPECT_LT(drift.p_value, 1e-4);
  EXPECT_EQ(drift.verdict, Verdict::NoChange);
  CompareSettings narrow;
  narrow.band_pct = 0.5;
  EXPECT_EQ(metric(compareRuns(base, candidate, narrow), "drift_final_m").verdict, Verdict::Worse);
}

TEST(CompareRuns, PureNoiseIsNoChange) {
  // Zero-mean noise (sd 0.05 on values near 1): whatever p the draw gives, the whole 95 %
  // interval of the mean difference lies inside the 5 % band, so it is never a change.
  const auto [base, candidate] = runs(40, 0.1, [](double x, double e) { return x + 0.05 * e; });
  const MetricComparison drift = metric(compareRuns(base, candidate, {}), "drift_final_m");
  EXPECT_GT(drift.diff_ci.lo, -0.05);
  EXPECT_LT(drift.diff_ci.hi, 0.05);
  EXPECT_LT(std::abs(drift.rel_change), 0.05);
  EXPECT_EQ(drift.verdict, Verdict::NoChange);
}

TEST(CompareRuns, PairingFindsShiftThatUnpairedTestMisses) {
  // Seeds differ a lot (spread 0.3), the candidate adds 0.06 (6 %) to every seed. Paired, the
  // shift stands out; with the seeds renamed the samples overlap and Mann–Whitney sees nothing.
  auto shift = [](double x, double e) { return x + 0.06 + 0.005 * e; };
  const auto [base, paired] = runs(30, 0.3, shift);
  const auto [base2, unpaired] = runs(30, 0.3, shift, "other");
  const MetricComparison p = metric(compareRuns(base, paired, {}), "drift_final_m");
  const MetricComparison u = metric(compareRuns(base2, unpaired, {}), "drift_final_m");
  EXPECT_TRUE(p.paired);
  EXPECT_FALSE(u.paired);
  EXPECT_EQ(u.test, TestKind::MannWhitney);
  EXPECT_EQ(u.n_base, 30u);
  EXPECT_EQ(u.n_candidate, 30u);
  EXPECT_LT(p.p_value, 1e-6);
  EXPECT_GT(u.p_value, 0.2);
  EXPECT_EQ(p.verdict, Verdict::Worse);
  EXPECT_EQ(u.verdict, Verdict::NoChange);
  EXPECT_DOUBLE_EQ(p.diff, u.diff);  // same means, only the test differs
}

TEST(CompareRuns, IdenticalFilesShowNoChangeOnEveryMetric) {
  const auto [base, candidate] = runs(25, 0.2, [](double x, double) { return x; });
  const RunComparison c = compareRuns(base, base, {});
  ASSERT_EQ(c.groups.size(), 1u);
  ASSERT_EQ(c.groups[0].metrics.size(), 3u);  // status_ok + 2
  for (const MetricComparison& m : c.groups[0].metrics) {
    EXPECT_EQ(m.verdict, Verdict::NoChange) << m.traits.name;
    EXPECT_EQ(m.p_value, 1.0) << m.traits.name;
    EXPECT_EQ(m.diff, 0.0) << m.traits.name;
    EXPECT_EQ(m.rel_change, 0.0) << m.traits.name;
  }
  // compareRuns(base, candidate) with candidate == base values: the same.
  // Named: a range-for over a member of a temporary does not extend its life before C++23.
  const RunComparison same = compareRuns(base, candidate, {});
  for (const MetricComparison& m : same.groups[0].metrics)
    EXPECT_EQ(m.verdict, Verdict::NoChange) << m.traits.name;
}

TEST(CompareRuns, CutShortEpisodesCountOnlyThroughStatusOk) {
  // 10 of 30 candidate episodes time out with absurd drift cells: those cells are ignored, and
  // status_ok drops from 1 to 2/3 (McNemar: 10 discordant pairs one way, p = 2/1024).
  CsvBuilder base({}, kMetrics), candidate({}, kMetrics);
  for (int i = 0; i < 30; ++i) {
    base.row({}, testing_support::seedName("s", i), {1.0 + 0.01 * i, 9.0});
    if (i < 10)
      candidate.row({}, testing_support::seedName("s", i), {1000.0, 0.0}, "timeout");
    else
      candidate.row({}, testing_support::seedName("s", i), {1.0 + 0.01 * i, 9.0});
  }
  const RunComparison c = compareRuns(base.table("b.csv"), candidate.table("c.csv"), {});
  const MetricComparison& ok = metric(c, kStatusOkMetric);
  EXPECT_EQ(ok.test, TestKind::McNemar);
  EXPECT_DOUBLE_EQ(ok.p_value, 2.0 / 1024.0);
  EXPECT_NEAR(ok.candidate_mean, 20.0 / 30.0, 1e-12);
  EXPECT_EQ(ok.verdict, Verdict::Worse);
  const MetricComparison& drift = metric(c, "drift_final_m");
  EXPECT_EQ(drift.n_base, 20u);  // only the pairs where both episodes ended by themselves
  EXPECT_EQ(drift.diff, 0.0);
  EXPECT_EQ(drift.verdict, Verdict::NoChange);
}

TEST(CompareRuns, EmptyMetricIsNotComparable) {
  const double nan = std::nan("");
  CsvBuilder base({}, kMetrics);
  for (int i = 0; i < 5; ++i) base.row({}, testing_support::seedName("s", i), {nan, 9.0});
  const RunTable t = base.table("b.csv");
  const MetricComparison drift = metric(compareRuns(t, t, {}), "drift_final_m");
  EXPECT_EQ(drift.verdict, Verdict::NotComparable);
  EXPECT_EQ(drift.note, "no values in the base run");
}

TEST(CompareRuns, ConfigurationsMatchByParameterValues) {
  // The candidate lists its configurations in the other order and has one more.
  CsvBuilder base({"control.velocity_matching"}, kMetrics);
  CsvBuilder candidate({"control.velocity_matching"}, kMetrics);
  for (int i = 0; i < 6; ++i) {
    base.row({"false"}, testing_support::seedName("a", i), {1.0 + i, 9.0});
    base.row({"true"}, testing_support::seedName("b", i), {0.1 + i, 9.0});
  }
  for (int i = 0; i < 6; ++i)
    candidate.row({"true"}, testing_support::seedName("b", i), {0.1 + i, 9.0});
  for (int i = 0; i < 6; ++i)
    candidate.row({"false"}, testing_support::seedName("a", i), {2.0 + i, 9.0});
  for (int i = 0; i < 6; ++i)
    candidate.row({"maybe"}, testing_support::seedName("c", i), {2.0 + i, 9.0});
  const RunComparison c = compareRuns(base.table("b.csv"), candidate.table("c.csv"), {});
  ASSERT_EQ(c.groups.size(), 3u);
  EXPECT_EQ(configLabel(c.groups[0].config), "control.velocity_matching=false");
  EXPECT_EQ(c.groups[0].paired_rows, 6u);
  EXPECT_EQ(c.groups[0].metrics[1].diff, 1.0);
  EXPECT_EQ(c.groups[1].metrics[1].diff, 0.0);
  EXPECT_EQ(c.groups[2].note, "only in the candidate run");
  EXPECT_EQ(c.groups[2].metrics[1].verdict, Verdict::NotComparable);
}

TEST(CompareRuns, MismatchedRunsAreRefusedUnlessForced) {
  CsvBuilder a({}, kMetrics), b({"planner.name"}, kMetrics), d({}, {"drift_final_m"});
  a.row({}, "s0", {1.0, 9.0});
  b.row({"rrt"}, "s0", {1.0, 9.0});
  d.row({}, "s0", {1.0});
  const RunTable base = a.table("a.csv");
  EXPECT_NO_THROW(requireComparable(base, a.table("a2.csv"), false));
  EXPECT_NO_THROW(requireComparable(base, a.table("a2.csv", std::nullopt), false));
  try {
    requireComparable(base, a.table("other.csv", "0123456789abcdef"), false);
    FAIL() << "different digests were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario digests differ"), std::string::npos);
  }
  EXPECT_NO_THROW(requireComparable(base, a.table("other.csv", "0123456789abcdef"), true));
  EXPECT_THROW(requireComparable(base, b.table("b.csv"), false), InputError);
  EXPECT_THROW(requireComparable(base, d.table("d.csv"), false), InputError);
  // Forced: the missing column is not comparable, the rest still compares.
  const RunComparison c = compareRuns(base, d.table("d.csv"), {});
  EXPECT_EQ(metric(c, "waypoints_reached").verdict, Verdict::NotComparable);
  EXPECT_EQ(metric(c, "waypoints_reached").note, "no such column in the candidate run");
}

TEST(CompareRuns, ReportFormats) {
  const auto [base, candidate] = runs(12, 0.1, [](double x, double) { return 2.0 * x; });
  const RunComparison c = compareRuns(base, candidate, {});
  const std::string text = compareReport(c, ReportFormat::Text);
  EXPECT_NE(text.find("drift_final_m"), std::string::npos);
  EXPECT_NE(text.find("WORSE"), std::string::npos);
  const std::string md = compareReport(c, ReportFormat::Markdown);
  EXPECT_NE(md.find("| drift_final_m | m | wilcoxon | 12 |"), std::string::npos);
  const CsvTable csv = parseCsv(compareReport(c, ReportFormat::Csv), "report.csv");
  ASSERT_EQ(csv.rows.size(), 3u);
  EXPECT_EQ(csv.rows[1][csv.requireColumn("verdict")], "worse");
  const nlohmann::json j = nlohmann::json::parse(compareReport(c, ReportFormat::Json));
  EXPECT_EQ(j["configs"][0]["metrics"][1]["verdict"], "worse");
  EXPECT_EQ(j["configs"][0]["metrics"][1]["paired"], true);
  EXPECT_THROW(parseReportFormat("html"), InputError);
}

}  // namespace
}  // namespace ab
