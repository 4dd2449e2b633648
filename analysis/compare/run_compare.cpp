// Matching configurations and seeds between two runs; see run_compare.hpp.
#include "analysis/compare/run_compare.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace ab {
namespace {

std::vector<std::string> commonParameters(const RunTable& base, const RunTable& candidate) {
  std::vector<std::string> common;
  for (const std::string& p : base.parameters)
    if (std::find(candidate.parameters.begin(), candidate.parameters.end(), p) !=
        candidate.parameters.end())
      common.push_back(p);
  return common;
}

std::vector<std::string> unionMetrics(const RunTable& base, const RunTable& candidate) {
  std::vector<std::string> all = base.metrics;
  for (const std::string& m : candidate.metrics)
    if (std::find(all.begin(), all.end(), m) == all.end()) all.push_back(m);
  return all;
}

const RowGroup* findGroup(const std::vector<RowGroup>& groups,
                          const std::vector<std::string>& key) {
  for (const RowGroup& g : groups)
    if (g.key == key) return &g;
  return nullptr;
}

std::size_t countPairs(const RunTable& base, const RowGroup& b, const RunTable& candidate,
                       const RowGroup& c) {
  std::set<std::string> seeds;
  for (std::size_t r : b.rows) seeds.insert(base.rows[r].seed);
  return static_cast<std::size_t>(std::count_if(c.rows.begin(), c.rows.end(), [&](std::size_t r) {
    return seeds.count(candidate.rows[r].seed) > 0;
  }));
}

std::vector<std::pair<std::string, std::string>> configOf(const std::vector<std::string>& columns,
                                                          const std::vector<std::string>& key) {
  std::vector<std::pair<std::string, std::string>> config;
  for (std::size_t i = 0; i < columns.size(); ++i) config.emplace_back(columns[i], key[i]);
  return config;
}

}  // namespace

std::vector<PairedStratum> pairedStrata(const RunTable& base, const RunTable& candidate,
                                        const std::string& metric) {
  std::vector<PairedStratum> strata;
  const int bm = base.metricColumn(metric), cm = candidate.metricColumn(metric);
  if (bm < 0 || cm < 0) return strata;
  const std::vector<std::string> columns = commonParameters(base, candidate);
  const std::vector<RowGroup> candidate_groups = groupRows(candidate, columns);
  for (const RowGroup& b : groupRows(base, columns)) {
    const RowGroup* c = findGroup(candidate_groups, b.key);
    if (!c) continue;
    std::map<std::string, double> by_seed;
    for (std::size_t r : c->rows)
      by_seed.emplace(candidate.rows[r].seed,
                      candidate.rows[r].values[static_cast<std::size_t>(cm)]);
    PairedStratum s;
    s.label = configLabel(configOf(columns, b.key));
    for (std::size_t r : b.rows) {
      const auto it = by_seed.find(base.rows[r].seed);
      const double v = base.rows[r].values[static_cast<std::size_t>(bm)];
      if (it == by_seed.end() || !std::isfinite(v) || !std::isfinite(it->second)) continue;
      s.base.push_back(v);
      s.candidate.push_back(it->second);
    }
    strata.push_back(std::move(s));
  }
  return strata;
}

std::string configLabel(const std::vector<std::pair<std::string, std::string>>& config) {
  if (config.empty()) return "all rows";
  std::string s;
  for (const auto& [key, value] : config) s += (s.empty() ? "" : ", ") + key + "=" + value;
  return s;
}

std::vector<SeededValue> seededValues(const RunTable& table, const std::vector<std::size_t>& rows,
                                      int metric) {
  std::vector<SeededValue> values;
  if (metric < 0) return values;
  for (std::size_t r : rows)
    values.push_back({table.rows[r].seed, table.rows[r].values[static_cast<std::size_t>(metric)]});
  return values;
}

RunComparison compareRuns(const RunTable& base, const RunTable& candidate,
                          const CompareSettings& settings) {
  RunComparison out;
  out.base_path = base.path;
  out.candidate_path = candidate.path;
  out.settings = settings;
  out.notes = incompatibilities(base, candidate);
  if (!base.digest)
    out.notes.push_back(base.path + " has no manifest: scenario digest not checked");
  if (!candidate.digest)
    out.notes.push_back(candidate.path + " has no manifest: scenario digest not checked");

  const std::vector<std::string> columns = commonParameters(base, candidate);
  const std::vector<RowGroup> base_groups = groupRows(base, columns);
  const std::vector<RowGroup> candidate_groups = groupRows(candidate, columns);
  std::vector<std::vector<std::string>> keys;
  for (const RowGroup& g : base_groups) keys.push_back(g.key);
  for (const RowGroup& g : candidate_groups)
    if (!findGroup(base_groups, g.key)) keys.push_back(g.key);

  const std::vector<std::string> metrics = unionMetrics(base, candidate);
  const RowGroup empty;
  for (const std::vector<std::string>& key : keys) {
    GroupComparison group;
    group.config = configOf(columns, key);
    const RowGroup* b = findGroup(base_groups, key);
    const RowGroup* c = findGroup(candidate_groups, key);
    if (!b) group.note = "only in the candidate run";
    if (!c) group.note = "only in the base run";
    const RowGroup& bg = b ? *b : empty;
    const RowGroup& cg = c ? *c : empty;
    group.base_rows = bg.rows.size();
    group.candidate_rows = cg.rows.size();
    group.paired_rows = countPairs(base, bg, candidate, cg);
    for (std::size_t r : bg.rows) {
      group.base_timeout += base.rows[r].status == "timeout";
      group.base_error += base.rows[r].status == "error";
    }
    for (std::size_t r : cg.rows) {
      group.candidate_timeout += candidate.rows[r].status == "timeout";
      group.candidate_error += candidate.rows[r].status == "error";
    }
    for (const std::string& name : metrics) {
      const int bm = base.metricColumn(name), cm = candidate.metricColumn(name);
      MetricComparison m = compareMetric(metricTraits(name), seededValues(base, bg.rows, bm),
                                         seededValues(candidate, cg.rows, cm), settings);
      if (bm < 0) m.note = "no such column in the base run";
      if (cm < 0) m.note = "no such column in the candidate run";
      group.metrics.push_back(std::move(m));
    }
    out.groups.push_back(std::move(group));
  }
  if (base.metricColumn(kRliableMetric) >= 0 && candidate.metricColumn(kRliableMetric) >= 0)
    out.rliable = rliableSummary(kRliableMetric, pairedStrata(base, candidate, kRliableMetric),
                                 settings.bootstrap);
  return out;
}

bool anyWorse(const RunComparison& comparison) {
  for (const GroupComparison& g : comparison.groups)
    for (const MetricComparison& m : g.metrics)
      if (m.verdict == Verdict::Worse) return true;
  return false;
}

}  // namespace ab
