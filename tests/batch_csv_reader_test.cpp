// Tests of the RFC 4180 reader: round trip of the writer's output and errors on bad input.
#include <gtest/gtest.h>

#include "batch/results/csv_reader.hpp"
#include "batch/results/result_csv.hpp"
#include "batch_test_support.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

TEST(BatchCsvReader, RoundTripsTheWriter) {
  const ScenarioSet set = test::syntheticSet(6);
  std::vector<EpisodeRow> rows;
  for (int c = 0; c < 6; ++c)
    for (int e = 0; e < 6; ++e)
      rows.push_back(test::syntheticEpisode(set.configs[c], c, e, false).row);
  const std::string text = resultCsv(set, rows);
  const CsvTable table = parseCsv(text, "x.csv");
  EXPECT_EQ(table.header, resultColumns(set.swept_keys));
  ASSERT_EQ(table.rows.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    EXPECT_EQ(table.rows[i], resultCells(rows[i], set.configs[rows[i].config], set.swept_keys));
  std::string again = csvLine(table.header) + "\n";
  for (const auto& row : table.rows) again += csvLine(row) + "\n";
  EXPECT_EQ(again, text);
}

TEST(BatchCsvReader, QuotedFieldsCrlfAndLines) {
  const CsvTable t = parseCsv("a,b\r\n\"x,\"\"y\"\"\",\"two\nlines\"\r\n3,\n5,6", "q.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0][0], "x,\"y\"");
  EXPECT_EQ(t.rows[0][1], "two\nlines");
  EXPECT_EQ(t.rows[1][1], "");
  EXPECT_EQ(t.lines, (std::vector<int>{2, 4, 5}));
  EXPECT_EQ(t.columnIndex("b"), 1);
  EXPECT_EQ(t.columnIndex("c"), -1);
  EXPECT_THROW(t.requireColumn("c"), InputError);
}

// Expects parseCsv(text) to fail at `line` naming `column`.
void expectError(const std::string& text, int line, const std::string& column,
                 const std::string& words) {
  try {
    parseCsv(text, "bad.csv");
    FAIL() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.csv");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), column) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(BatchCsvReader, MalformedInputNamesLineAndColumn) {
  expectError("", 1, "", "empty");
  expectError("a,b\n1,2\n3\n", 3, "b", "row ends early");
  expectError("a,b\n1,2,3\n", 2, "", "3 fields");
  expectError("a,b\n1,\"open\n", 2, "b", "unterminated");
  expectError("a,b\n1,x\"y\n", 2, "b", "double quote inside");
  expectError("a,b\n\"q\"z,1\n", 2, "a", "after a closing quote");
  expectError("a,a\n", 1, "a", "twice");
}

TEST(BatchCsvReader, MissingFileIsInputError) {
  EXPECT_THROW(readCsvFile("/nonexistent/dir/x.csv"), InputError);
}

}  // namespace
}  // namespace ab
