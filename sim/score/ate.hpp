// Absolute trajectory error (Sturm et al. 2012, TUM RGB-D) in the plane: rigidly align the
// estimate onto ground truth by closed-form least squares (Umeyama, no scale), then take the RMSE
// of the remaining position differences. Yaw is not scored; ATE measures positions only.
#pragma once

#include <cstddef>
#include <span>

#include "robot/geom/pose2.hpp"

namespace ab {

// The rigid transform T that maps estimate positions into the truth frame: p_truth ≈ R(yaw)·p + t.
struct Alignment2D {
  double yaw_rad = 0.0;
  double tx_m = 0.0;
  double ty_m = 0.0;
  // Applies T to a pose (position rotated and shifted, yaw rotated): estimate → truth frame.
  Pose2 apply(const Pose2& p) const { return Pose2{tx_m, ty_m, yaw_rad}.compose(p); }
};

struct AteResult {
  double rmse_m = 0.0;
  Alignment2D alignment;
  std::size_t count = 0;  // pose pairs used
};

// Least-squares rigid 2D alignment of `estimate` onto `truth` (Eigen::umeyama, with_scaling =
// false, on 2×N position matrices). The sequences are time-matched: truth[k] and estimate[k] are
// the same instant. Throws std::invalid_argument if the sizes differ.
// Degenerate input, chosen so that nothing divides by zero:
//   - 0 poses: identity alignment (and ate2D reports rmse NaN: nothing was measured);
//   - 1 pose, or all truth or all estimate positions identical: the rotation is undetermined, so
//     it is the identity and the translation moves the estimate's centroid onto the truth's.
Alignment2D alignRigid2D(std::span<const Pose2> truth, std::span<const Pose2> estimate);

// Alignment plus the RMSE of ‖truth[k] − T·estimate[k]‖ over all k (NaN only for empty input).
AteResult ate2D(std::span<const Pose2> truth, std::span<const Pose2> estimate);

// ate2D(...).rmse_m.
double ateRmse2D(std::span<const Pose2> truth, std::span<const Pose2> estimate);

}  // namespace ab
