// Relative pose error in the KITTI odometry benchmark's style (Geiger et al. 2012): drift per
// metre over segments of fixed lengths measured along the true path. No alignment, so it scores
// local drift independently of where the estimate wandered off globally.
#pragma once

#include <cstddef>
#include <span>

#include "robot/geom/pose2.hpp"

namespace ab {

struct RpeResult {
  double trans_pct = 0.0;      // mean over segments of |E.t| / L, in percent
  double rot_deg_per_m = 0.0;  // mean over segments of |E.yaw| / L, in degrees per metre
  std::size_t segments = 0;    // number of (start, length) segments that fitted
};

// truth (Q) and estimate (P) are time-matched and of equal length (else std::invalid_argument).
// dist[k] is the cumulative length of the TRUE path up to pose k. For every start i = 0, stride,
// 2·stride, … and every length L in `segment_lengths_m`, the segment ends at the first j > i with
// dist[j] − dist[i] ≥ L (starts whose path is too short for L contribute nothing for that L). Its
// error is E = (Q_i⁻¹Q_j)⁻¹(P_i⁻¹P_j); it adds |E.t|/L and |wrap(E.yaw)|/L to the means. Dividing
// by the nominal L rather than the travelled dist[j] − dist[i] is what KITTI's devkit does.
// No segment fits (short path, empty input, no lengths): both means are NaN and segments = 0, so
// a short episode shows up as "not measured" rather than as a perfect score.
// stride 0 is treated as 1; lengths ≤ 0 are rejected with std::invalid_argument.
RpeResult rpeKitti2D(std::span<const Pose2> truth, std::span<const Pose2> estimate,
                     std::span<const double> segment_lengths_m, std::size_t stride);

}  // namespace ab
