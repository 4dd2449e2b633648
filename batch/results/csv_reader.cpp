// The RFC 4180 reader: a small state machine over the bytes; see csv_reader.hpp.
#include "batch/results/csv_reader.hpp"

#include "batch/results/file_io.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

// One parsed record and the line it started on.
struct Record {
  std::vector<std::string> fields;
  int line = 0;
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  bool atEnd() const { return pos_ >= text_.size(); }

  // Reads one record; `columns` names fields in errors (empty while reading the header).
  Record next(const std::vector<std::string>& columns) {
    Record record;
    record.line = line_;
    while (true) {
      record.fields.push_back(field(columns, record.fields.size()));
      if (atEnd()) return record;
      const char c = text_[pos_];
      if (c == ',') {
        ++pos_;
        continue;
      }
      // field() stops only at a comma, a line end or the end of the text.
      if (c == '\r') ++pos_;
      ++pos_;  // the '\n'
      ++line_;
      return record;
    }
  }

 private:
  std::string columnName(const std::vector<std::string>& columns, std::size_t i) const {
    return i < columns.size() ? columns[i] : "column " + std::to_string(i + 1);
  }

  [[noreturn]] void fail(const std::vector<std::string>& columns, std::size_t i,
                         const std::string& message) const {
    throw InputError(source_, line_, columnName(columns, i), message);
  }

  bool lineEndAt(std::size_t p) const {
    return p < text_.size() &&
           (text_[p] == '\n' || (text_[p] == '\r' && p + 1 < text_.size() && text_[p + 1] == '\n'));
  }

  std::string field(const std::vector<std::string>& columns, std::size_t i) {
    std::string value;
    if (!atEnd() && text_[pos_] == '"') {
      ++pos_;
      const int start_line = line_;
      while (true) {
        if (atEnd()) {
          line_ = start_line;
          fail(columns, i, "unterminated quoted field");
        }
        const char c = text_[pos_++];
        if (c == '"') {
          if (!atEnd() && text_[pos_] == '"') {
            value += '"';
            ++pos_;
            continue;
          }
          break;
        }
        if (c == '\n') ++line_;
        value += c;
      }
      if (!atEnd() && text_[pos_] != ',' && !lineEndAt(pos_))
        fail(columns, i, "unexpected text after a closing quote");
      return value;
    }
    while (!atEnd() && text_[pos_] != ',' && !lineEndAt(pos_)) {
      const char c = text_[pos_++];
      if (c == '"') fail(columns, i, "double quote inside an unquoted field");
      if (c == '\r') fail(columns, i, "carriage return inside an unquoted field");
      value += c;
    }
    return value;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

int CsvTable::columnIndex(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::size_t CsvTable::requireColumn(std::string_view name) const {
  const int i = columnIndex(name);
  if (i < 0) throw InputError(source, 1, std::string(name), "missing column");
  return static_cast<std::size_t>(i);
}

CsvTable parseCsv(std::string_view text, const std::string& source) {
  CsvTable table;
  table.source = source;
  if (text.empty()) throw InputError(source, 1, "", "empty file; expected a CSV header");
  Parser parser(text, source);
  table.header = parser.next({}).fields;
  for (std::size_t i = 0; i < table.header.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (table.header[i] == table.header[j])
        throw InputError(source, 1, table.header[i], "column appears twice in the header");
  while (!parser.atEnd()) {
    Record record = parser.next(table.header);
    if (record.fields.size() < table.header.size())
      throw InputError(source, record.line, table.header[record.fields.size()],
                       "row ends early: " + std::to_string(record.fields.size()) + " of " +
                           std::to_string(table.header.size()) + " fields");
    if (record.fields.size() > table.header.size())
      throw InputError(source, record.line, "",
                       "row has " + std::to_string(record.fields.size()) +
                           " fields, the header has " + std::to_string(table.header.size()));
    table.rows.push_back(std::move(record.fields));
    table.lines.push_back(record.line);
  }
  return table;
}

CsvTable readCsvFile(const std::string& path) { return parseCsv(readTextFile(path), path); }

}  // namespace ab
