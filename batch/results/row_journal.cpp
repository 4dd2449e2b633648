// The resume journal: record format, batch key and the O_APPEND writer; see row_journal.hpp.
// Record: config TAB episode TAB seed TAB status TAB metrics (space-separated %a) TAB message
// (\\ \t \n \r escaped) TAB 16-hex FNV-1a of everything before that last tab.
#include "batch/results/row_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "batch/results/file_io.hpp"
#include "robot/api/input_error.hpp"
#include "sim/scenario/digest.hpp"
#include "sim/scenario/fields.hpp"
#include "sim/scenario/walk.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

constexpr std::string_view kMagic = "aislebench-journal v1 ";

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string escape(std::string_view text) {
  std::string s;
  for (const char c : text) {
    switch (c) {
      case '\\':
        s += "\\\\";
        break;
      case '\t':
        s += "\\t";
        break;
      case '\n':
        s += "\\n";
        break;
      case '\r':
        s += "\\r";
        break;
      default:
        s += c;
    }
  }
  return s;
}

bool unescape(std::string_view text, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\') {
      out += text[i];
      continue;
    }
    if (++i == text.size()) return false;
    switch (text[i]) {
      case '\\':
        out += '\\';
        break;
      case 't':
        out += '\t';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      default:
        return false;
    }
  }
  return true;
}

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = text.find(sep, start);
    parts.push_back(text.substr(start, at == std::string_view::npos ? at : at - start));
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

template <class T>
bool parseWhole(std::string_view text, T& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

bool parseStatus(std::string_view text, EpisodeStatus& status) {
  for (const EpisodeStatus s : {EpisodeStatus::Ok, EpisodeStatus::Timeout, EpisodeStatus::Error})
    if (statusName(s) == text) {
      status = s;
      return true;
    }
  return false;
}

// strtod reads %a's hexadecimal output (and nan/inf) exactly; it needs a terminated string.
bool parseDouble(std::string_view text, double& value) {
  if (text.empty() || text.size() > 64) return false;
  const std::string copy(text);
  char* end = nullptr;
  value = std::strtod(copy.c_str(), &end);
  return end == copy.c_str() + copy.size();
}

}  // namespace

std::string journalPath(const std::string& csv_path) { return csv_path + ".journal"; }

std::string batchKey(const ScenarioSet& set, const RowSelection& selection,
                     std::string_view build_id) {
  std::string text = "build=" + std::string(build_id) + "\nmetrics=";
  for (const MetricInfo& m : metricRegistry()) text += std::string(m.name) + ",";
  text += "\nswept=";
  for (const std::string& key : set.swept_keys) text += key + ",";
  for (std::size_t c = 0; c < set.configs.size(); ++c) {
    Scenario copy = set.configs[c];  // the tables bind to mutable structs; text() only reads
    text += "\nconfig " + std::to_string(c) + " name=" + copy.name + "\n";
    for (const auto& [key, value] : copy.swept) text += key + "=" + value + "\n";
    text += tableText(scenarioFields(copy));
  }
  text += "\nshard=" + std::to_string(selection.shard.index) + "/" +
          std::to_string(selection.shard.count) +
          " episode=" + (selection.episode ? std::to_string(*selection.episode) : "all") + "\n";
  return hex16(fnv1a64(text));
}

std::string journalRecord(const EpisodeRow& row) {
  std::string body = std::to_string(row.config) + "\t" + std::to_string(row.episode) + "\t" +
                     std::to_string(row.seed) + "\t" + std::string(statusName(row.status)) + "\t";
  for (std::size_t i = 0; i < row.metrics.size(); ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", row.metrics[i]);
    if (i > 0) body += ' ';
    body += buf;
  }
  body += "\t" + escape(row.message);
  return body + "\t" + hex16(fnv1a64(body)) + "\n";
}

bool parseJournalRecord(std::string_view record, EpisodeRow& row) {
  const std::size_t last_tab = record.rfind('\t');
  if (last_tab == std::string_view::npos) return false;
  const std::string_view body = record.substr(0, last_tab);
  if (record.substr(last_tab + 1) != hex16(fnv1a64(body))) return false;
  const std::vector<std::string_view> f = split(body, '\t');
  if (f.size() != 6) return false;
  EpisodeRow r;
  if (!parseWhole(f[0], r.config) || !parseWhole(f[1], r.episode) || !parseWhole(f[2], r.seed) ||
      !parseStatus(f[3], r.status) || !unescape(f[5], r.message))
    return false;
  if (!f[4].empty())
    for (const std::string_view m : split(f[4], ' ')) {
      double v = 0.0;
      if (!parseDouble(m, v)) return false;
      r.metrics.push_back(v);
    }
  row = std::move(r);
  return true;
}

JournalContents readJournal(const std::string& path, const std::string& key) {
  const std::string text = readTextFile(path);
  const std::size_t header_end = text.find('\n');
  const std::string_view header = std::string_view(text).substr(0, header_end);
  if (header_end == std::string::npos || !header.starts_with(kMagic))
    throw InputError(path, 1, "", "not an aislebench journal");
  if (header.substr(kMagic.size()) != key)
    throw InputError(path, 1, "",
                     "belongs to another batch (journal key " +
                         std::string(header.substr(kMagic.size())) + ", this run's key " + key +
                         ": scenario, options, --shard/--episode or tool build differ); run "
                         "without --resume to start over");
  JournalContents contents;
  std::size_t pos = header_end + 1;
  contents.valid_bytes = pos;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // a torn last record: never finished writing
    EpisodeRow row;
    if (!parseJournalRecord(std::string_view(text).substr(pos, end - pos), row)) break;
    contents.rows.push_back(std::move(row));
    pos = end + 1;
    contents.valid_bytes = pos;
  }
  contents.dropped_bytes = text.size() - contents.valid_bytes;
  return contents;
}

RowJournal RowJournal::create(const std::string& path, const std::string& key) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0)
    throw InputError(path, 0, "",
                     std::string("cannot create the journal: ") + std::strerror(errno));
  RowJournal journal(path, fd);
  journal.writeAll(std::string(kMagic) + key + "\n");
  return journal;
}

RowJournal RowJournal::reopen(const std::string& path, std::size_t valid_bytes) {
  if (::truncate(path.c_str(), static_cast<off_t>(valid_bytes)) != 0)
    throw InputError(path, 0, "",
                     std::string("cannot truncate the journal: ") + std::strerror(errno));
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0)
    throw InputError(path, 0, "", std::string("cannot open the journal: ") + std::strerror(errno));
  return RowJournal(path, fd);
}

RowJournal::RowJournal(RowJournal&& other) noexcept
    : path_(std::move(other.path_)), fd_(other.fd_) {
  other.fd_ = -1;
}

RowJournal::~RowJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void RowJournal::append(const EpisodeRow& row) { writeAll(journalRecord(row)); }

void RowJournal::writeAll(std::string_view bytes) {
  // One write() normally takes the whole record; the loop only matters on a nearly full disk,
  // where a short record is torn and dropped on resume like one cut by SIGKILL.
  const std::lock_guard lock(mutex_);
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("cannot append to " + path_ + ": " + std::strerror(errno));
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void RowJournal::sync() {
  const std::lock_guard lock(mutex_);
  ::fsync(fd_);
}

}  // namespace ab
