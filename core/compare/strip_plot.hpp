// One box-and-strip plot as a PNG image (OpenCV): a category per column, each drawn as its
// points (spread sideways by a fixed pattern, so the picture is reproducible) over a box from
// the lower to the upper quartile with the median marked and whiskers to the extremes.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ab {

struct PlotCategory {
  std::string label;  // printed in the legend under the plot, numbered
  std::vector<double> values;
};

struct StripPlot {
  std::string title;
  std::string y_label;
  std::vector<PlotCategory> categories;
  bool zero_line = false;  // a reference line at y = 0 (for differences)
};

// Quantile q in [0, 1] of sorted values, linear between order statistics (Hyndman–Fan type 7).
double quantileSorted(const std::vector<double>& sorted, double q);

// The picture, 8-bit BGR. Non-finite values are left out.
cv::Mat drawStripPlot(const StripPlot& plot);

}  // namespace ab
