// Which pictures of runs are drawn, and their files; see run_plots.hpp.
#include "core/compare/run_plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "core/compare/metric_compare.hpp"
#include "core/compare/run_compare.hpp"
#include "core/robot/input_error.hpp"

namespace ab {
namespace {

std::string fileName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::vector<std::pair<std::string, std::string>> labelled(const std::vector<std::string>& columns,
                                                          const std::vector<std::string>& key) {
  std::vector<std::pair<std::string, std::string>> config;
  for (std::size_t i = 0; i < columns.size(); ++i) config.emplace_back(columns[i], key[i]);
  return config;
}

std::string yLabel(const std::string& metric) {
  const MetricTraits traits = metricTraits(metric);
  return traits.unit.empty() ? metric : metric + " [" + traits.unit + "]";
}

bool hasValues(const RunTable& run, int column) {
  for (const RunRow& row : run.rows)
    if (std::isfinite(row.values[static_cast<std::size_t>(column)])) return true;
  return false;
}

}  // namespace

StripPlot distributionPlot(const std::vector<RunTable>& runs, const std::string& metric) {
  StripPlot plot;
  plot.title = metric + " per configuration";
  plot.y_label = yLabel(metric);
  for (const RunTable& run : runs) {
    const int column = run.metricColumn(metric);
    if (column < 0) continue;
    for (const RowGroup& group : groupRows(run, run.parameters)) {
      PlotCategory category;
      category.label = fileName(run.path) + " " + configLabel(labelled(run.parameters, group.key));
      for (const SeededValue& v : seededValues(run, group.rows, column))
        category.values.push_back(v.value);
      plot.categories.push_back(std::move(category));
    }
  }
  return plot;
}

StripPlot differencePlot(const std::vector<RunTable>& runs, const std::string& metric) {
  StripPlot plot;
  plot.title = metric + ": paired differences (run - " + fileName(runs.front().path) + ")";
  plot.y_label = "difference " + yLabel(metric);
  plot.zero_line = true;
  const RunTable& first = runs.front();
  const int first_column = first.metricColumn(metric);
  for (std::size_t k = 1; k < runs.size(); ++k) {
    const RunTable& run = runs[k];
    const int column = run.metricColumn(metric);
    if (column < 0 || first_column < 0) continue;
    std::vector<std::string> common;
    for (const std::string& p : first.parameters)
      if (std::find(run.parameters.begin(), run.parameters.end(), p) != run.parameters.end())
        common.push_back(p);
    const std::vector<RowGroup> first_groups = groupRows(first, common);
    for (const RowGroup& group : groupRows(run, common)) {
      PlotCategory category;
      category.label = fileName(run.path) + " " + configLabel(labelled(common, group.key));
      std::map<std::string, double> base;
      for (const RowGroup& g : first_groups)
        if (g.key == group.key)
          for (const SeededValue& v : seededValues(first, g.rows, first_column))
            base.emplace(v.seed, v.value);
      for (const SeededValue& v : seededValues(run, group.rows, column)) {
        const auto it = base.find(v.seed);
        if (it != base.end()) category.values.push_back(v.value - it->second);
      }
      plot.categories.push_back(std::move(category));
    }
  }
  return plot;
}

std::vector<std::string> writeRunPlots(const std::vector<RunTable>& runs, const std::string& dir) {
  std::vector<std::string> written;
  if (runs.empty()) return written;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw InputError(dir, 0, "", "cannot create the folder: " + error.message());
  auto write = [&](const std::string& name, const StripPlot& plot) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    if (!cv::imwrite(path, drawStripPlot(plot))) throw InputError(path, 0, "", "cannot write");
    written.push_back(path);
  };
  const RunTable& first = runs.front();
  for (std::size_t m = 0; m < first.metrics.size(); ++m) {
    const std::string& metric = first.metrics[m];
    if (metricTraits(metric).binary || !hasValues(first, static_cast<int>(m))) continue;
    write(metric + ".png", distributionPlot(runs, metric));
    if (runs.size() > 1) write(metric + "_diff.png", differencePlot(runs, metric));
  }
  return written;
}

}  // namespace ab
