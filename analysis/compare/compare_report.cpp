// Formatting a RunComparison; see compare_report.hpp.
#include "analysis/compare/compare_report.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/compare/rliable_report.hpp"
#include "analysis/compare/text_table.hpp"
#include "batch/results/result_csv.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

std::string value(const MetricComparison& m, double v) {
  return formatNumber(m.traits.binary ? "%.3f" : "%.4g", v);
}

std::string signedValue(const MetricComparison& m, double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  return formatNumber(m.traits.binary ? "%+.3f" : "%+.4g", v);
}

std::string side(const MetricComparison& m, double mean, const Interval& ci) {
  if (!m.traits.binary) return value(m, mean);
  return value(m, mean) + " (" + value(m, ci.lo) + "-" + value(m, ci.hi) + ")";
}

std::string relative(double rel) {
  if (std::isinf(rel)) return rel > 0 ? "+inf%" : "-inf%";
  return formatNumber("%+.1f%%", rel == 0.0 ? 0.0 : rel * 100.0);
}

std::string sampleSize(const MetricComparison& m) {
  if (m.paired) return std::to_string(m.n_base);
  return std::to_string(m.n_base) + "+" + std::to_string(m.n_candidate);
}

std::string mark(Verdict v, bool markdown) {
  switch (v) {
    case Verdict::Better:
      return markdown ? "**better**" : "better";
    case Verdict::Worse:
      return markdown ? "**WORSE**" : "WORSE";
    case Verdict::NoChange:
      return "~";
    case Verdict::Changed:
      return "changed";
    case Verdict::NotComparable:
      return "n/a";
  }
  return "n/a";
}

// The cells of one metric line, shared by text and Markdown.
std::vector<std::string> metricCells(const MetricComparison& m, bool markdown) {
  if (m.verdict == Verdict::NotComparable)
    return {m.traits.name, m.traits.unit,
            "-",           sampleSize(m),
            "-",           "-",
            "-",           "-",
            "-",           mark(m.verdict, markdown) + (m.note.empty() ? "" : " (" + m.note + ")")};
  return {m.traits.name,
          m.traits.unit,
          testName(m.test),
          sampleSize(m),
          side(m, m.base_mean, m.base_ci),
          side(m, m.candidate_mean, m.candidate_ci),
          signedValue(m, m.diff) + " [" + signedValue(m, m.diff_ci.lo) + ", " +
              signedValue(m, m.diff_ci.hi) + "]",
          relative(m.rel_change),
          formatNumber("%.3g", m.p_value),
          mark(m.verdict, markdown)};
}

const std::vector<std::string> kHeader = {"metric",    "unit",          "test",   "n", "base",
                                          "candidate", "diff [95% CI]", "change", "p", "verdict"};

// "2 timeout + 1 error", or "" when every row ended ok.
std::string excludedRows(std::size_t timeout, std::size_t error) {
  std::string s;
  if (timeout > 0) s = std::to_string(timeout) + " timeout";
  if (error > 0) s += (s.empty() ? "" : " + ") + std::to_string(error) + " error";
  return s;
}

std::string groupLine(const GroupComparison& g) {
  std::string s = configLabel(g.config) + ": " + std::to_string(g.base_rows) + " base rows, " +
                  std::to_string(g.candidate_rows) + " candidate rows, " +
                  std::to_string(g.paired_rows) + " paired by seed";
  if (!g.note.empty()) s += " (" + g.note + ")";
  const std::string base = excludedRows(g.base_timeout, g.base_error);
  const std::string candidate = excludedRows(g.candidate_timeout, g.candidate_error);
  if (!base.empty() || !candidate.empty())
    s += "; left out of the metrics (counted in status_ok): " +
         (base.empty() ? "" : "base " + base + (candidate.empty() ? "" : ", ")) +
         (candidate.empty() ? "" : "candidate " + candidate);
  return s;
}

std::string settingsLine(const RunComparison& c) {
  return "alpha " + formatNumber("%g", c.settings.alpha) + ", practical band " +
         formatNumber("%g", c.settings.band_pct) +
         "%: a change is marked when p < alpha and |change| > band";
}

std::string legend() {
  return "n: pairs (paired tests) or base+candidate values, over the rows that ended ok and "
         "measured the metric; rates with 95% Wilson intervals; "
         "~ = no significant change\n";
}

// Text and Markdown leave out metrics neither run measured (e.g. mapping scores in a run without
// mapping) and name them in one line; CSV and JSON keep every metric.
bool unmeasured(const MetricComparison& m) {
  return m.verdict == Verdict::NotComparable && m.n_base == 0 && m.n_candidate == 0 &&
         m.note.rfind("no values", 0) == 0;
}

std::string unmeasuredLine(const GroupComparison& g) {
  std::string names;
  for (const MetricComparison& m : g.metrics)
    if (unmeasured(m)) names += (names.empty() ? "" : ", ") + m.traits.name;
  return names.empty() ? "" : "not measured in either run: " + names + "\n";
}

std::string textReport(const RunComparison& c) {
  std::string out = "base:      " + c.base_path + "\ncandidate: " + c.candidate_path + "\n" +
                    settingsLine(c) + "\n";
  for (const std::string& note : c.notes) out += "note: " + note + "\n";
  for (const GroupComparison& g : c.groups) {
    out += "\n";
    out += groupLine(g) + "\n";
    std::vector<std::vector<std::string>> rows = {kHeader};
    for (const MetricComparison& m : g.metrics)
      if (!unmeasured(m)) rows.push_back(metricCells(m, false));
    out += alignedTable(rows) + unmeasuredLine(g);
  }
  if (c.rliable && c.rliable->pairs > 0) out += "\n" + rliableText(*c.rliable);
  return out + "\n" + legend();
}

std::string markdownReport(const RunComparison& c) {
  std::string out = "**base** `" + c.base_path + "` vs **candidate** `" + c.candidate_path + "` (" +
                    settingsLine(c) + ")\n";
  for (const std::string& note : c.notes) out += "\n> note: " + note + "\n";
  for (const GroupComparison& g : c.groups) {
    out += "\n#### " + groupLine(g) + "\n\n" + markdownRow(kHeader);
    out += markdownRow(std::vector<std::string>(kHeader.size(), "---"));
    for (const MetricComparison& m : g.metrics)
      if (!unmeasured(m)) out += markdownRow(metricCells(m, true));
    const std::string skipped = unmeasuredLine(g);
    if (!skipped.empty()) out += "\n" + skipped;
  }
  if (c.rliable && c.rliable->pairs > 0) out += "\n```\n" + rliableText(*c.rliable) + "```\n";
  return out + "\n" + legend();
}

std::string csvNumber(double v) { return formatMetric(v, 9); }

std::string csvReport(const RunComparison& c) {
  std::string out = csvLine({"config", "metric", "unit", "test", "paired", "n_base", "n_candidate",
                             "base_mean", "candidate_mean", "diff", "diff_ci_lo", "diff_ci_hi",
                             "rel_change", "p_value", "verdict", "note"}) +
                    "\n";
  for (const GroupComparison& g : c.groups)
    for (const MetricComparison& m : g.metrics)
      out += csvLine({configLabel(g.config), m.traits.name, m.traits.unit, testName(m.test),
                      m.paired ? "true" : "false", std::to_string(m.n_base),
                      std::to_string(m.n_candidate), csvNumber(m.base_mean),
                      csvNumber(m.candidate_mean), csvNumber(m.diff), csvNumber(m.diff_ci.lo),
                      csvNumber(m.diff_ci.hi), csvNumber(m.rel_change), csvNumber(m.p_value),
                      verdictName(m.verdict), m.note}) +
             "\n";
  return out;
}

// JSON has no infinity: a relative change from a zero base is written as null.
nlohmann::ordered_json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

std::string jsonReport(const RunComparison& c) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["base"] = c.base_path;
  j["candidate"] = c.candidate_path;
  j["alpha"] = c.settings.alpha;
  j["band_pct"] = c.settings.band_pct;
  j["notes"] = c.notes;
  ordered_json groups = ordered_json::array();
  for (const GroupComparison& g : c.groups) {
    ordered_json config = ordered_json::object();
    for (const auto& [key, v] : g.config) config[key] = v;
    ordered_json metrics = ordered_json::array();
    for (const MetricComparison& m : g.metrics)
      metrics.push_back({{"metric", m.traits.name},
                         {"unit", m.traits.unit},
                         {"test", testName(m.test)},
                         {"paired", m.paired},
                         {"n_base", m.n_base},
                         {"n_candidate", m.n_candidate},
                         {"base_mean", m.base_mean},
                         {"base_ci", {m.base_ci.lo, m.base_ci.hi}},
                         {"candidate_mean", m.candidate_mean},
                         {"candidate_ci", {m.candidate_ci.lo, m.candidate_ci.hi}},
                         {"diff", m.diff},
                         {"diff_ci", {m.diff_ci.lo, m.diff_ci.hi}},
                         {"rel_change", finiteOrNull(m.rel_change)},
                         {"p_value", m.p_value},
                         {"verdict", verdictName(m.verdict)},
                         {"note", m.note}});
    groups.push_back(
        {{"config", config},
         {"base_rows", g.base_rows},
         {"candidate_rows", g.candidate_rows},
         {"paired_rows", g.paired_rows},
         {"base_excluded", {{"timeout", g.base_timeout}, {"error", g.base_error}}},
         {"candidate_excluded", {{"timeout", g.candidate_timeout}, {"error", g.candidate_error}}},
         {"note", g.note},
         {"metrics", metrics}});
  }
  j["configs"] = groups;
  if (c.rliable) j["rliable"] = rliableJson(*c.rliable);
  return j.dump(2) + "\n";
}

}  // namespace

ReportFormat parseReportFormat(const std::string& name) {
  if (name == "text") return ReportFormat::Text;
  if (name == "md") return ReportFormat::Markdown;
  if (name == "csv") return ReportFormat::Csv;
  if (name == "json") return ReportFormat::Json;
  throw InputError("--format", 0, "", "'" + name + "' is not one of text, md, csv, json");
}

std::string compareReport(const RunComparison& comparison, ReportFormat format) {
  switch (format) {
    case ReportFormat::Text:
      return textReport(comparison);
    case ReportFormat::Markdown:
      return markdownReport(comparison);
    case ReportFormat::Csv:
      return csvReport(comparison);
    case ReportFormat::Json:
      return jsonReport(comparison);
  }
  return textReport(comparison);
}

}  // namespace ab
