// The end-of-run summary; see run_summary.hpp. Blocks are counted against blocks_reachable
// where the CSV has that column, else against blocks_total (every target in the world).
#include "tool/run_summary.hpp"

#include <cmath>
#include <cstdio>

#include "analysis/compare/check.hpp"
#include "sim/score/metrics.hpp"

namespace ab::cli {
namespace {

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// The finite values of one metric over the rows of one configuration.
std::vector<double> column(const std::vector<const EpisodeRow*>& rows, const char* name) {
  std::vector<double> values;
  const int index = metricIndex(name);
  if (index < 0) return values;
  for (const EpisodeRow* r : rows)
    if (static_cast<std::size_t>(index) < r->metrics.size() && std::isfinite(r->metrics[index]))
      values.push_back(r->metrics[index]);
  return values;
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace

void printRunSummary(std::ostream& out, const std::string& shown, const ScenarioSet& set,
                     const std::vector<EpisodeRow>& rows, const RunSpeed& speed,
                     const RunFiles& files) {
  const bool has_reachable = metricIndex("blocks_reachable") >= 0;
  const char* of = has_reachable ? "blocks_reachable" : "blocks_total";
  out << "Summary of " << shown << " (" << set.configs.size() << " configuration"
      << (set.configs.size() == 1 ? "" : "s") << "):\n";
  for (std::size_t c = 0; c < set.configs.size(); ++c) {
    std::vector<const EpisodeRow*> mine;
    int ok = 0, timeout = 0, error = 0;
    for (const EpisodeRow& r : rows) {
      if (r.config != static_cast<int>(c)) continue;
      mine.push_back(&r);
      ok += r.status == EpisodeStatus::Ok;
      timeout += r.status == EpisodeStatus::Timeout;
      error += r.status == EpisodeStatus::Error;
    }
    std::string label;
    for (const auto& [key, value] : set.configs[c].swept)
      label += (label.empty() ? " (" : ", ") + key + "=" + value;
    if (!label.empty()) label += ")";
    out << "  config " << c << label << ": " << mine.size() << " episodes, " << ok << " ok, "
        << timeout << " timeout, " << error << " error\n";
    // Each line only for what the run measured: a planner study drives nowhere and collects
    // nothing, a UMBmark run has no blocks.
    const std::vector<double> got = column(mine, "blocks_collected"), all = column(mine, of);
    if (!got.empty()) {
      out << "    blocks collected: median " << fixed(median(got), 1) << ", mean "
          << fixed(mean(got), 2) << " of " << fixed(median(all), 0) << " ("
          << (has_reachable ? "reachable" : "in the store") << ")\n";
    }
    const std::vector<double> drift = column(mine, "drift_final_m");
    if (!drift.empty()) {
      out << "    collisions per episode: mean " << fixed(mean(column(mine, "collisions")), 2)
          << "; odometry drift at the end: mean " << fixed(mean(drift), 3) << " m, per 100 m "
          << fixed(mean(column(mine, "drift_per_100m_m")), 3) << " m\n";
    }
    const std::vector<double> plans = column(mine, "plans");
    if (!plans.empty() && got.empty()) {
      out << "    plans per episode: mean " << fixed(mean(plans), 1) << "; path length / shortest: "
          << "median " << fixed(median(column(mine, "path_ratio")), 3) << "; failed plans: mean "
          << fixed(mean(column(mine, "plan_failures")), 2) << "\n";
    }
  }
  const double wall_s = speed.wall_s, sim_s = speed.computed_sim_s;
  const bool resumed = speed.computed_rows != rows.size();
  out << "  wall time " << fixed(wall_s, 1) << " s for " << speed.computed_rows
      << (resumed ? " episodes run now" : " episodes");
  if (sim_s > 0.0 && wall_s > 0.0)
    out << " (" << fixed(sim_s / wall_s, 0) << " simulated s per wall s)";
  if (resumed) out << "; " << rows.size() - speed.computed_rows << " came from the journal";
  out << "\n";
  out << "  results: " << files.csv << "; manifest: " << files.manifest << "\n";
}

}  // namespace ab::cli
