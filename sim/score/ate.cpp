// ATE with closed-form 2D alignment; see ate.hpp.
#include "sim/score/ate.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ab {
namespace {

// A 2×N matrix of positions. Dynamic rows (MatrixXd, not Matrix2Xd) on purpose: with a fixed
// 2-row input, umeyama writes a runtime-sized block of a fixed 3×3 result, which GCC 12
// misreports as -Wstringop-overread.
Eigen::MatrixXd positions(std::span<const Pose2> poses) {
  Eigen::MatrixXd m(2, static_cast<Eigen::Index>(poses.size()));
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const auto col = static_cast<Eigen::Index>(k);
    m(0, col) = poses[k].x_m;
    m(1, col) = poses[k].y_m;
  }
  return m;
}

// True when every column equals the first: no spread, so no direction to rotate.
bool allEqual(const Eigen::MatrixXd& m) {
  return (m.colwise() - m.col(0)).cwiseAbs().maxCoeff() == 0.0;
}

}  // namespace

Alignment2D alignRigid2D(std::span<const Pose2> truth, std::span<const Pose2> estimate) {
  if (truth.size() != estimate.size())
    throw std::invalid_argument("alignRigid2D: truth and estimate differ in length");
  if (truth.empty()) return {};
  const Eigen::MatrixXd dst = positions(truth);
  const Eigen::MatrixXd src = positions(estimate);
  if (allEqual(dst) || allEqual(src)) {
    // The cross-covariance is zero and the SVD's rotation would be arbitrary; pick the identity
    // explicitly so the result does not depend on how the SVD treats a zero matrix.
    const Eigen::VectorXd t = dst.rowwise().mean() - src.rowwise().mean();
    return {0.0, t(0), t(1)};
  }
  const Eigen::MatrixXd T = Eigen::umeyama(src, dst, /*with_scaling=*/false);
  return {std::atan2(T(1, 0), T(0, 0)), T(0, 2), T(1, 2)};
}

AteResult ate2D(std::span<const Pose2> truth, std::span<const Pose2> estimate) {
  AteResult r;
  r.alignment = alignRigid2D(truth, estimate);
  r.count = truth.size();
  if (truth.empty()) {
    r.rmse_m = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  // Rotate with the cos/sin of the returned yaw, not Umeyama's matrix, so that the RMSE is
  // exactly the one of the alignment the caller sees.
  const double c = std::cos(r.alignment.yaw_rad), s = std::sin(r.alignment.yaw_rad);
  double sum_sq_m2 = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double ax = c * estimate[k].x_m - s * estimate[k].y_m + r.alignment.tx_m;
    const double ay = s * estimate[k].x_m + c * estimate[k].y_m + r.alignment.ty_m;
    const double dx = truth[k].x_m - ax, dy = truth[k].y_m - ay;
    sum_sq_m2 += dx * dx + dy * dy;
  }
  r.rmse_m = std::sqrt(sum_sq_m2 / static_cast<double>(truth.size()));
  return r;
}

double ateRmse2D(std::span<const Pose2> truth, std::span<const Pose2> estimate) {
  return ate2D(truth, estimate).rmse_m;
}

}  // namespace ab
