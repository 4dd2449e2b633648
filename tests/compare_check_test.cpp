// `check` on synthetic runs: threshold file errors name line and key, absolute bounds hold or
// fail on hand-known statistics, a relative bound fails only when crossed and significant, and
// the JUnit report is well-formed with one testcase per check.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "analysis/compare/check.hpp"
#include "analysis/compare/junit.hpp"
#include "robot/api/input_error.hpp"
#include "tests/compare_test_support.hpp"

namespace ab {
namespace {

using testing_support::CsvBuilder;

const std::vector<std::string> kMetrics = {"drift_final_m", "waypoints_reached", "collisions"};

// Expects parsing to fail at `line` with `key` and a message containing `words`.
void expectError(const std::string& yaml, int line, const std::string& key,
                 const std::string& words) {
  try {
    parseThresholds(yaml, "t.yaml");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "t.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(CompareCheck, ParsesBoundsAndAlpha) {
  const Thresholds t = parseThresholds(
      "alpha: 0.01\nmetrics:\n  drift_final_m: {mean_max: 0.5, max_increase_pct: 10}\n"
      "  status_ok:\n    rate_min: 1\n    alpha: 0.2\n",
      "t.yaml");
  ASSERT_EQ(t.metrics.size(), 2u);
  EXPECT_EQ(t.metrics[0].metric, "drift_final_m");
  EXPECT_EQ(t.metrics[0].alpha, 0.01);
  ASSERT_EQ(t.metrics[0].bounds.size(), 2u);
  EXPECT_EQ(t.metrics[0].bounds[1].kind, BoundKind::MaxIncreasePct);
  EXPECT_EQ(t.metrics[0].bounds[1].value, 10.0);
  EXPECT_EQ(t.metrics[0].bounds[1].line, 3);
  EXPECT_EQ(t.metrics[1].alpha, 0.2);
  EXPECT_EQ(t.metrics[1].bounds[0].line, 5);
  EXPECT_TRUE(t.needsBaseline());
}

TEST(CompareCheck, FileErrorsNameLineAndKey) {
  expectError("metrics:\n  drift_final_m: {mean_max: 1}\n  blocks_eaten: {mean_max: 1}\n", 3,
              "blocks_eaten", "unknown metric");
  expectError("metrics:\n  drift_final_m:\n    mean_max: 1\n    mean_maxx: 2\n", 4,
              "drift_final_m.mean_maxx", "unknown bound");
  expectError("metrics:\n  drift_final_m:\n    mean_max: lots\n", 3, "drift_final_m.mean_max",
              "not a number");
  expectError("metrics:\n  drift_final_m: {max_increase_pct: 5, alpha: 1.5}\n", 2,
              "drift_final_m.alpha", "(0, 1)");
  expectError("metrics:\n  drift_final_m:\n    mean_min: 2\n    mean_max: 1\n", 4,
              "drift_final_m.mean_max", "below mean_min");
  expectError("metrics:\n  collisions: {rate_max: 2}\n", 2, "collisions.rate_max", "[0, 1]");
  expectError("metrics:\n  drift_final_m: {max_decrease_pct: -3}\n", 2,
              "drift_final_m.max_decrease_pct", "negative");
  expectError("metric:\n  drift_final_m: {mean_max: 1}\n", 1, "metric", "unknown key");
  expectError("metrics:\n  drift_final_m: {mean_max: 1\n", 3, "", "");  // unclosed flow map
  expectError("metrics:\n  drift_final_m: {mean_max: 1}\n  drift_final_m: {mean_min: 0}\n", 3,
              "drift_final_m", "twice");
  expectError("metrics:\n  drift_final_m: 3\n", 2, "drift_final_m", "map of bounds");
}

RunTable sampleRun(const std::string& name, double scale, int n = 20) {
  CsvBuilder b({}, kMetrics);
  for (int i = 0; i < n; ++i)
    b.row({}, testing_support::seedName("s", i),
          {scale * (0.1 + 0.01 * i), 9.0 - (i % 4 == 0 ? 1.0 : 0.0), i % 5 == 0 ? 1.0 : 0.0});
  return b.table(name);
}

TEST(CompareCheck, AbsoluteBounds) {
  // drift 0.10..0.29: mean 0.195; waypoints: 5 of 20 reached 8, the rest 9: median 9;
  // collisions: 4 of 20 episodes had one, rate 0.2.
  const RunTable run = sampleRun("run.csv", 1.0);
  const Thresholds t = parseThresholds(
      "metrics:\n  drift_final_m: {mean_max: 0.2, mean_min: 0.19}\n"
      "  waypoints_reached: {median_min: 9, mean_min: 8.8}\n"
      "  collisions: {rate_max: 0.15}\n",
      "t.yaml");
  const std::vector<CheckResult> r = runChecks(run, t, nullptr, {});
  ASSERT_EQ(r.size(), 5u);
  EXPECT_TRUE(r[0].passed) << r[0].message;
  EXPECT_TRUE(r[1].passed) << r[1].message;
  EXPECT_TRUE(r[2].passed) << r[2].message;
  EXPECT_FALSE(r[3].passed) << r[3].message;  // mean 8.75 < 8.8
  EXPECT_EQ(r[3].message, "mean 8.75 < 8.8 (n=20)");
  EXPECT_FALSE(r[4].passed) << r[4].message;  // rate 0.2 > 0.15
  EXPECT_EQ(r[4].bound, "rate_max 0.15");
  EXPECT_EQ(r[4].config, "all rows");
  EXPECT_FALSE(allPassed(r));
  EXPECT_NE(checkSummary(r).find("2 of 5 checks failed"), std::string::npos);
}

TEST(CompareCheck, RelativeBoundNeedsCrossingAndSignificance) {
  const Thresholds t =
      parseThresholds("metrics:\n  drift_final_m: {max_increase_pct: 10, alpha: 0.01}\n", "t.yaml");
  const RunTable base = sampleRun("base.csv", 1.0);
  // +20 % on every seed: crossed and significant (paired, 20 of 20 up: p = 2^-19).
  std::vector<CheckResult> r = runChecks(sampleRun("worse.csv", 1.2), t, &base, {});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].passed) << r[0].message;
  // +5 %: significant but within the limit.
  r = runChecks(sampleRun("slightly.csv", 1.05), t, &base, {});
  EXPECT_TRUE(r[0].passed) << r[0].message;
  EXPECT_NE(r[0].message.find("within the limit"), std::string::npos);
  // +20 % on 3 seeds only: crossed, but 3 pairs cannot reach p < 0.01 (smallest p is 1/4).
  const RunTable base3 = sampleRun("base3.csv", 1.0, 3);
  r = runChecks(sampleRun("worse3.csv", 1.2, 3), t, &base3, {});
  EXPECT_TRUE(r[0].passed) << r[0].message;
  EXPECT_NE(r[0].message.find("not significant"), std::string::npos);
  // A decrease never fails an increase bound.
  r = runChecks(sampleRun("better.csv", 0.5), t, &base, {});
  EXPECT_TRUE(r[0].passed) << r[0].message;
}

TEST(CompareCheck, BadUseIsInputError) {
  const RunTable run = sampleRun("run.csv", 1.0);
  const Thresholds relative =
      parseThresholds("metrics:\n  drift_final_m: {max_increase_pct: 10}\n", "t.yaml");
  EXPECT_THROW(runChecks(run, relative, nullptr, {}), InputError);
  const Thresholds absent = parseThresholds("metrics:\n  ate_rmse_m: {mean_max: 1}\n", "t.yaml");
  try {
    runChecks(run, absent, nullptr, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "ate_rmse_m");
  }
}

// Tag balance of a small XML document: every <x ...> closed by </x> or self-closed, in order.
bool wellFormed(const std::string& xml) {
  std::vector<std::string> open;
  for (std::size_t i = xml.find('<'); i != std::string::npos; i = xml.find('<', i + 1)) {
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) return false;
    const std::string tag = xml.substr(i + 1, end - i - 1);
    if (tag.front() == '?') continue;
    if (tag.find('<') != std::string::npos) return false;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return false;
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find(' ')));
    }
  }
  return open.empty();
}

TEST(CompareCheck, JUnitOneTestcasePerCheck) {
  std::vector<CheckResult> results = {
      {"drift_final_m", "mean_max 0.2", "a=<1>", true, "mean 0.1 <= 0.2 (n=3)"},
      {"collisions", "rate_max 0", "all rows", false, "rate 0.5 > 0 & \"bad\" (n=2)"}};
  const std::string xml = junitXml(results, "run.csv");
  EXPECT_TRUE(wellFormed(xml)) << xml;
  EXPECT_NE(xml.find("<testsuites name=\"aislebench check\" tests=\"2\" failures=\"1\""),
            std::string::npos);
  const auto count = [&](const std::string& s) {
    std::size_t n = 0;
    for (std::size_t i = xml.find(s); i != std::string::npos; i = xml.find(s, i + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<testcase "), 2u);
  EXPECT_EQ(count("<failure "), 1u);
  EXPECT_NE(xml.find("name=\"mean_max 0.2 [a=&lt;1&gt;]\""), std::string::npos);
  EXPECT_NE(xml.find("&amp; &quot;bad&quot;"), std::string::npos);
  EXPECT_EQ(xmlEscape("<a href='x'>&</a>"), "&lt;a href=&apos;x&apos;&gt;&amp;&lt;/a&gt;");
}

}  // namespace
}  // namespace ab
