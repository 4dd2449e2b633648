// Vision scores: per-frame matching of image detections to the target blocks the camera really
// saw (true positives, false positives, misses), and the accuracy of the fused block map.
#pragma once

#include <Eigen/Core>
#include <span>
#include <utility>
#include <vector>

namespace ab {

// Ground truth for one block in one frame: its unoccluded pixels in the noise-free render.
struct BlockView {
  int block = -1;  // index into the episode's blocks
  int pixels = 0;
  double u_px = 0.0;  // centroid of those pixels (image coordinates, pixel centres at +0.5)
  double v_px = 0.0;
};

// A detector's blob, in the same image coordinates.
struct ImageDetection {
  double u_px = 0.0;
  double v_px = 0.0;
};

// A block counts as visible — a miss if undetected — when at least this many of its pixels show:
// the reference project's smallest accepted blob ("more than 5 pixels"). Fewer pixels: a detection
// of it is neither a hit nor a false alarm.
inline constexpr int kMinVisiblePx = 6;
// A detection matches a block when its centroid lies within this distance of the block's visible
// pixel centroid (about half a block's image size at 1 m, far less than the gap between blocks).
inline constexpr double kMatchTolerancePx = 3.0;

struct FrameMatch {
  int tp = 0;
  int fp = 0;
  int fn = 0;
  std::vector<std::pair<int, int>> hits;  // (detection index, block) of the true positives
};

// One-to-one greedy matching by centroid distance (nearest pairs first; ties by detection, then
// block index), within `tolerance_px`, against every block with any visible pixel.
FrameMatch matchDetections(std::span<const BlockView> truth,
                           std::span<const ImageDetection> detections,
                           int min_visible_px = kMinVisiblePx,
                           double tolerance_px = kMatchTolerancePx);

struct DetectionTotals {
  long tp = 0;
  long fp = 0;
  long fn = 0;
  void add(const FrameMatch& m) {
    tp += m.tp;
    fp += m.fp;
    fn += m.fn;
  }
  // NaN when undefined (no detections, no visible blocks).
  double precision() const;
  double recall() const;
};

// A fused map against the true block centres: each true block is matched to at most one map
// entry within `match_radius_m` (nearest pairs first).
struct MapScore {
  int blocks_mapped = 0;        // true blocks with a matching map entry
  int false_entries = 0;        // map entries matching no block
  double loc_err_mean_m = 0.0;  // mean 3D distance of the matched pairs (NaN if none)
};
inline constexpr double kMapMatchRadius_m = 0.25;  // half the 0.5 m shelf slot pitch

MapScore scoreBlockMap(std::span<const Eigen::Vector3d> truth,
                       std::span<const Eigen::Vector3d> mapped,
                       double match_radius_m = kMapMatchRadius_m);

}  // namespace ab
