// The resume journal OUT.csv.journal: each finished row is appended as one checksummed record by
// one write() on an O_APPEND descriptor, so a batch killed at any moment (SIGKILL included) keeps
// every finished row, and `run --resume` re-runs only the rows the journal lacks.
#pragma once

#include <cstddef>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "batch/results/row_plan.hpp"
#include "sim/episode/episode_row.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// OUT.csv -> OUT.csv.journal
std::string journalPath(const std::string& csv_path);

// 16 hex digits identifying a batch: FNV-1a over the tool build id, the metric columns, the swept
// keys, every configuration's complete canonical scenario text (robot settings included, unlike
// the scenario digest) and the row selection. A journal is resumed only by a run with the same key.
std::string batchKey(const ScenarioSet& set, const RowSelection& selection,
                     std::string_view build_id);

// One record: config, episode, seed, status, the metrics as exact hexadecimal floats (so the
// resumed row formats to the same bytes), the escaped message and a checksum; ends in "\n".
std::string journalRecord(const EpisodeRow& row);

// Parses a record (without its "\n"); false when it is torn or corrupt (bad checksum or fields).
bool parseJournalRecord(std::string_view record, EpisodeRow& row);

struct JournalContents {
  std::vector<EpisodeRow> rows;   // the intact records, in file order
  std::size_t valid_bytes = 0;    // length of the intact prefix (header + whole records)
  std::size_t dropped_bytes = 0;  // a torn or corrupt tail, cut off when the journal is reopened
};

// Reads a journal written for batch `key`. Throws InputError naming the file when it is not a
// journal or belongs to another batch (different scenario, options, selection or tool build).
JournalContents readJournal(const std::string& path, const std::string& key);

// The append side. Thread-safe: rows finish on several workers at once.
class RowJournal {
 public:
  // Starts a new journal (truncating any old one) holding only the header for `key`.
  static RowJournal create(const std::string& path, const std::string& key);
  // Reopens an existing journal for appending after cutting it to `valid_bytes`.
  static RowJournal reopen(const std::string& path, std::size_t valid_bytes);

  RowJournal(RowJournal&& other) noexcept;
  RowJournal& operator=(RowJournal&&) = delete;
  RowJournal(const RowJournal&) = delete;
  RowJournal& operator=(const RowJournal&) = delete;
  ~RowJournal();

  // Appends one record with a single write(); throws std::runtime_error when the disk refuses.
  void append(const EpisodeRow& row);
  // fsync: the rows written so far survive a power loss too.
  void sync();

 private:
  RowJournal(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  void writeAll(std::string_view bytes);

  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace ab
