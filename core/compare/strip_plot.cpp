// Drawing box-and-strip plots with OpenCV; see strip_plot.hpp. Axis ticks use the 1-2-5 rule.
#include "core/compare/strip_plot.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/compare/text_table.hpp"

namespace ab {
namespace {

constexpr int kWidth = 900, kPlotHeight = 420, kLeft = 90, kRight = 20, kTop = 55, kLegendLine = 18;
const cv::Scalar kBlack(0, 0, 0), kGrey(200, 200, 200), kBox(180, 110, 40), kPoint(40, 40, 200);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

struct Range {
  double lo = 0.0, hi = 1.0;
};

Range dataRange(const StripPlot& plot) {
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotCategory& c : plot.categories)
    for (double v : c.values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (plot.zero_line) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  if (!(lo <= hi)) return {};
  if (lo == hi) {
    const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    return {lo - pad, hi + pad};
  }
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

// A tick step of 1, 2 or 5 times a power of ten giving about five ticks.
double tickStep(const Range& r) {
  const double raw = (r.hi - r.lo) / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) return m * power;
  return 10.0 * power;
}

}  // namespace

double quantileSorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double h = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (h - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

cv::Mat drawStripPlot(const StripPlot& plot) {
  const int legend = kLegendLine * static_cast<int>(plot.categories.size()) + 30;
  cv::Mat image(kTop + kPlotHeight + legend, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const Range range = dataRange(plot);
  const int bottom = kTop + kPlotHeight;
  auto y = [&](double v) {
    return static_cast<int>(
        std::lround(bottom - (v - range.lo) / (range.hi - range.lo) * kPlotHeight));
  };
  cv::putText(image, plot.title, {kLeft, 22}, kFont, 0.6, kBlack, 1, cv::LINE_AA);
  // Axes, ticks and grid.
  cv::line(image, {kLeft, kTop}, {kLeft, bottom}, kBlack);
  cv::line(image, {kLeft, bottom}, {kWidth - kRight, bottom}, kBlack);
  const double step = tickStep(range);
  for (double t = std::ceil(range.lo / step) * step; t <= range.hi; t += step) {
    const double tick = std::abs(t) < step * 1e-9 ? 0.0 : t;
    cv::line(image, {kLeft + 1, y(tick)}, {kWidth - kRight, y(tick)}, kGrey);
    cv::line(image, {kLeft - 5, y(tick)}, {kLeft, y(tick)}, kBlack);
    cv::putText(image, formatNumber("%.4g", tick), {5, y(tick) + 4}, kFont, 0.4, kBlack, 1,
                cv::LINE_AA);
  }
  cv::putText(image, plot.y_label, {5, kTop - 12}, kFont, 0.4, kBlack, 1, cv::LINE_AA);
  if (plot.zero_line) cv::line(image, {kLeft, y(0.0)}, {kWidth - kRight, y(0.0)}, kBlack, 1);

  const int n = static_cast<int>(plot.categories.size());
  const int slot = n > 0 ? (kWidth - kLeft - kRight) / n : 1;
  for (int c = 0; c < n; ++c) {
    const PlotCategory& category = plot.categories[static_cast<std::size_t>(c)];
    const int centre = kLeft + slot * c + slot / 2;
    const int half = std::max(4, std::min(60, slot / 3));
    std::vector<double> sorted;
    for (double v : category.values)
      if (std::isfinite(v)) sorted.push_back(v);
    std::sort(sorted.begin(), sorted.end());
    if (!sorted.empty()) {
      const int q1 = y(quantileSorted(sorted, 0.25)), q3 = y(quantileSorted(sorted, 0.75));
      cv::line(image, {centre, y(sorted.front())}, {centre, q1}, kBox);
      cv::line(image, {centre, q3}, {centre, y(sorted.back())}, kBox);
      cv::rectangle(image, {centre - half, q3}, {centre + half, q1}, kBox, 2);
      const int med = y(quantileSorted(sorted, 0.5));
      cv::line(image, {centre - half, med}, {centre + half, med}, kBox, 3);
    }
    // Sideways spread from the golden-ratio sequence: even, and the same on every run.
    for (std::size_t i = 0; i < category.values.size(); ++i) {
      const double v = category.values[i];
      if (!std::isfinite(v)) continue;
      const double u = std::fmod(static_cast<double>(i) * 0.6180339887498949, 1.0) - 0.5;
      const int x = centre + static_cast<int>(std::lround(u * 1.6 * half));
      cv::circle(image, {x, y(v)}, 3, kPoint, cv::FILLED, cv::LINE_AA);
    }
    cv::putText(image, std::to_string(c + 1), {centre - 4, bottom + 18}, kFont, 0.45, kBlack, 1,
                cv::LINE_AA);
    cv::putText(image,
                std::to_string(c + 1) + ": " + category.label +
                    " (n=" + std::to_string(sorted.size()) + ")",
                {kLeft, bottom + 40 + kLegendLine * c}, kFont, 0.4, kBlack, 1, cv::LINE_AA);
  }
  return image;
}

}  // namespace ab
