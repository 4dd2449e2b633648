// Threshold file parsing with yaml-cpp; see thresholds.hpp. yaml-cpp marks are 0-based.
#include "analysis/compare/thresholds.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <optional>

#include "analysis/compare/run_table.hpp"
#include "batch/results/file_io.hpp"
#include "robot/api/input_error.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

constexpr std::array kKinds = {
    BoundKind::MeanMin, BoundKind::MeanMax, BoundKind::MedianMin,      BoundKind::MedianMax,
    BoundKind::RateMin, BoundKind::RateMax, BoundKind::MaxIncreasePct, BoundKind::MaxDecreasePct};

int lineOf(const YAML::Node& node) { return node.Mark().line + 1; }

double number(const YAML::Node& node, const std::string& source, const std::string& key) {
  if (!node.IsScalar()) throw InputError(source, lineOf(node), key, "expected a number");
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) throw YAML::BadConversion(node.Mark());
    return v;
  } catch (const YAML::BadConversion&) {
    throw InputError(source, lineOf(node), key, "'" + node.Scalar() + "' is not a number");
  }
}

double alphaValue(const YAML::Node& node, const std::string& source, const std::string& key) {
  const double a = number(node, source, key);
  if (!(a > 0.0 && a < 1.0)) throw InputError(source, lineOf(node), key, "alpha must be in (0, 1)");
  return a;
}

std::optional<BoundKind> kindOf(const std::string& key) {
  for (BoundKind k : kKinds)
    if (boundKey(k) == key) return k;
  return std::nullopt;
}

const Bound* find(const MetricThresholds& m, BoundKind kind) {
  for (const Bound& b : m.bounds)
    if (b.kind == kind) return &b;
  return nullptr;
}

void checkOrder(const MetricThresholds& m, BoundKind lo, BoundKind hi, const std::string& source) {
  const Bound* a = find(m, lo);
  const Bound* b = find(m, hi);
  if (a && b && a->value > b->value)
    throw InputError(source, b->line, m.metric + "." + std::string(boundKey(hi)),
                     "is below " + std::string(boundKey(lo)));
}

MetricThresholds parseMetric(const std::string& name, const YAML::Node& node, double alpha,
                             const std::string& source) {
  MetricThresholds m;
  m.metric = name;
  m.alpha = alpha;
  m.line = lineOf(node);
  if (name != kStatusOkMetric && metricIndex(name) < 0)
    throw InputError(source, m.line, name, "unknown metric (see 'aislebench list metrics')");
  if (!node.IsMap() || node.size() == 0)
    throw InputError(source, m.line, name, "expected a map of bounds, e.g. {mean_max: 1.0}");
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const std::string path = name + "." + key;
    const int line = lineOf(entry.first);
    if (key == "alpha") {
      m.alpha = alphaValue(entry.second, source, path);
      continue;
    }
    const std::optional<BoundKind> kind = kindOf(key);
    if (!kind)
      throw InputError(source, line, path,
                       "unknown bound (mean_min, mean_max, median_min, median_max, rate_min, "
                       "rate_max, max_increase_pct, max_decrease_pct, alpha)");
    if (find(m, *kind)) throw InputError(source, line, path, "appears twice");
    const double v = number(entry.second, source, path);
    if (isRelative(*kind) && v < 0.0)
      throw InputError(source, line, path, "a percentage bound must not be negative");
    if ((*kind == BoundKind::RateMin || *kind == BoundKind::RateMax) && (v < 0.0 || v > 1.0))
      throw InputError(source, line, path, "a rate is a fraction in [0, 1]");
    m.bounds.push_back({*kind, v, line});
  }
  if (m.bounds.empty()) throw InputError(source, m.line, name, "has no bounds, only alpha");
  checkOrder(m, BoundKind::MeanMin, BoundKind::MeanMax, source);
  checkOrder(m, BoundKind::MedianMin, BoundKind::MedianMax, source);
  checkOrder(m, BoundKind::RateMin, BoundKind::RateMax, source);
  return m;
}

}  // namespace

std::string_view boundKey(BoundKind kind) {
  switch (kind) {
    case BoundKind::MeanMin:
      return "mean_min";
    case BoundKind::MeanMax:
      return "mean_max";
    case BoundKind::MedianMin:
      return "median_min";
    case BoundKind::MedianMax:
      return "median_max";
    case BoundKind::RateMin:
      return "rate_min";
    case BoundKind::RateMax:
      return "rate_max";
    case BoundKind::MaxIncreasePct:
      return "max_increase_pct";
    case BoundKind::MaxDecreasePct:
      return "max_decrease_pct";
  }
  return "";
}

bool isRelative(BoundKind kind) {
  return kind == BoundKind::MaxIncreasePct || kind == BoundKind::MaxDecreasePct;
}

bool Thresholds::needsBaseline() const {
  for (const MetricThresholds& m : metrics)
    for (const Bound& b : m.bounds)
      if (isRelative(b.kind)) return true;
  return false;
}

Thresholds parseThresholds(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, e.mark.line + 1, "", e.msg);
  }
  if (!root.IsMap()) throw InputError(source, 1, "", "expected a map with a 'metrics' key");
  double alpha = 0.05;
  if (root["alpha"]) alpha = alphaValue(root["alpha"], source, "alpha");
  Thresholds t;
  t.source = source;
  for (const auto& entry : root) {
    const std::string key = entry.first.Scalar();
    if (key != "alpha" && key != "metrics")
      throw InputError(source, lineOf(entry.first), key, "unknown key (alpha, metrics)");
  }
  const YAML::Node metrics = root["metrics"];
  if (!metrics || !metrics.IsMap() || metrics.size() == 0)
    throw InputError(source, metrics ? lineOf(metrics) : 1, "metrics",
                     "expected a map from metric names to bounds");
  for (const auto& entry : metrics) {
    const std::string name = entry.first.Scalar();
    for (const MetricThresholds& seen : t.metrics)
      if (seen.metric == name) throw InputError(source, lineOf(entry.first), name, "appears twice");
    t.metrics.push_back(parseMetric(name, entry.second, alpha, source));
  }
  return t;
}

Thresholds loadThresholds(const std::string& path) {
  return parseThresholds(readTextFile(path), path);
}

}  // namespace ab
