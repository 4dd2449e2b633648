// The report page and its data: every asset marker is replaced (the Vega libraries and the
// page's scripts are inside, nothing is loaded from elsewhere), no data string can end a script
// element, source-map comments are dropped, and the default replay selection takes the worst
// episodes by blocks collected and every cut-short one up to its limit (errors first, spread over
// the configurations), while --replay items name rows.
#include "analysis/report/report_page.hpp"

#include <gtest/gtest.h>

#include "analysis/report/replay_source.hpp"
#include "analysis/report/report_data.hpp"
#include "robot/api/input_error.hpp"
#include "tests/compare_test_support.hpp"

namespace ab {
namespace {

using testing_support::CsvBuilder;

TEST(ReportPage, InlinesEveryAssetAndEscapesTheData) {
  nlohmann::json data = {{"runs", nlohmann::json::array()}, {"note", "a </script><b>x"}};
  const std::string page = reportPage(data);
  EXPECT_EQ(page.find("<!--INLINE"), std::string::npos);
  EXPECT_NE(page.find("vega-embed"), std::string::npos);
  EXPECT_NE(page.find("class ReplayPlayer"), std::string::npos);
  EXPECT_EQ(page.find("a </script>"), std::string::npos);
  EXPECT_NE(page.find("a <\\/script><b>x"), std::string::npos);
  EXPECT_EQ(page.find("sourceMappingURL"), std::string::npos);
  // The page's policy forbids every request: it must open offline.
  EXPECT_NE(page.find("default-src 'none'"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_EQ(scriptSafe("a\n//# sourceMappingURL=x.map\nb </script>"), "a\nb <\\/script>");
}

RunTable run() {
  CsvBuilder b({"k"}, {"blocks_collected"});
  const double blocks[] = {4, 1, 3, 0, 5, 2, 1, 6};
  for (int i = 0; i < 8; ++i)
    b.row({"a"}, testing_support::seedName("s", i), {blocks[i]}, i == 6 ? "timeout" : "ok");
  return b.table("run.csv");
}

TEST(ReportPage, DefaultReplaysAreTheWorstAndTheCutShort) {
  // ok rows by blocks: 3 (0), 1 (1), 5 (2), 2 (3): the three worst are rows 1, 3, 5; row 6 timed
  // out.
  EXPECT_EQ(defaultReplayRows(run(), 3), (std::vector<std::size_t>{1, 3, 5, 6}));
  EXPECT_EQ(selectReplayRows(run(), {"2", "0:7"}), (std::vector<std::size_t>{2, 7}));
  EXPECT_THROW(selectReplayRows(run(), {"9"}), InputError);
  EXPECT_THROW(selectReplayRows(run(), {"x:1"}), InputError);
}

TEST(ReportPage, DefaultReplaysStopAtTheLimitErrorsFirstOverEveryConfiguration) {
  // Twelve rows in configurations 0, 1, 2 (row % 3): rows 0 and 1 ok, 2 and 7 errors, the rest
  // timeouts.
  CsvBuilder b({}, {"blocks_collected"});
  for (int i = 0; i < 12; ++i)
    b.row({}, testing_support::seedName("s", i), {i < 2 ? double(i) : NAN},
          i < 2              ? "ok"
          : i == 2 || i == 7 ? "error"
                             : "timeout");
  RunTable t = b.table("run.csv");
  for (std::size_t i = 0; i < t.rows.size(); ++i) t.rows[i].config = std::to_string(i % 3);
  EXPECT_EQ(defaultReplayRows(t, 1).size(), 11u);  // no limit: the worst and all ten cut short
  // Limit 6: the worst (row 0), both errors, then the first timeout of configurations 0, 1, 2
  // (rows 3, 4, 5), in file order.
  EXPECT_EQ(defaultReplayRows(t, 1, 6), (std::vector<std::size_t>{0, 2, 3, 4, 5, 7}));
  // Limit 3: the worst and the errors.
  EXPECT_EQ(defaultReplayRows(t, 1, 3), (std::vector<std::size_t>{0, 2, 7}));
  EXPECT_EQ(defaultReplayRows(t, 5, 1), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(defaultReplayRows(t, 5, 0).empty());
}

TEST(ReportPage, DataCarriesRowsComparisonsAndRliable) {
  ReportInput in;
  in.runs = {run(), run()};
  in.compared.push_back(compareRuns(in.runs[0], in.runs[1], {}));
  const nlohmann::json j = reportData(in);
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][0]["rows"].size(), 8u);
  EXPECT_TRUE(j["runs"][0]["rows"][6]["values"][1].is_null());  // a timeout measured nothing
  EXPECT_EQ(j["runs"][0]["metrics"][1]["better"], "higher");
  EXPECT_DOUBLE_EQ(j["comparisons"][0]["rliable"]["p_improvement"]["value"].get<double>(), 0.5);
}

}  // namespace
}  // namespace ab
