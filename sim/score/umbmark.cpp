// UMBmark's formulas; see umbmark.hpp for the conventions.
//
// First-order derivation of the signs (L = side; small angles; headings h in the start frame).
// Leg k (k = 1..4) ideally has heading h_k (0, −90°, −180°, −270° clockwise; 0, 90°, 180°, 270°
// counter-clockwise). A heading perturbation δ_k moves that leg's end by L·δ_k·(−sin h_k, cos h_k).
//   Turn shortfall α: δ_k = (k−1)·α clockwise (each right turn is α too small, so the heading is
//   α more positive), δ_k = −(k−1)·α counter-clockwise. Sum: ε_cw = −2Lα·(1, 1),
//   ε_ccw = −2Lα·(1, −1).
//   Curved legs (heading changes by β along each leg, CCW positive): the leg's chord points at
//   h_k + (k−1)β + β/2, so δ_k = (k − 1/2)·β for both directions. Sum: ε_cw = −2Lβ·(1, 1),
//   ε_ccw = 2Lβ·(1, −1).
// Hence x_cw + x_ccw = −4Lα and x_cw − x_ccw = −4Lβ. A leg of chord L bending by β is an arc of
// radius R = (L/2)/sin(β/2); wheels at R ± b/2 travel in proportion to their diameters, so
// E_d = D_R/D_L = (R + b/2)/(R − b/2) (β > 0 bends left: the right wheel is the larger). A turn
// the odometry believes is 90° is truly 90°/E_b, so 90° − α = 90°/E_b.
#include "sim/score/umbmark.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace ab {
namespace {

Eigen::Vector2d mean(std::span<const Eigen::Vector2d> v) {
  Eigen::Vector2d sum(0.0, 0.0);
  for (const auto& e : v) sum += e;
  return sum / static_cast<double>(v.size());
}

}  // namespace

UmbmarkResult umbmark(std::span<const Eigen::Vector2d> cw_errors_m,
                      std::span<const Eigen::Vector2d> ccw_errors_m, double side_m,
                      double track_m) {
  if (cw_errors_m.empty() || ccw_errors_m.empty())
    throw std::invalid_argument("umbmark: needs at least one clockwise and one ccw run");
  if (!(side_m > 0.0) || !(track_m > 0.0))
    throw std::invalid_argument("umbmark: side and track must be > 0");

  constexpr double kRadToDeg = 180.0 / std::numbers::pi;
  UmbmarkResult r;
  r.cg_cw_m = mean(cw_errors_m);
  r.cg_ccw_m = mean(ccw_errors_m);
  r.r_cw_m = r.cg_cw_m.norm();
  r.r_ccw_m = r.cg_ccw_m.norm();
  r.emax_syst_m = std::max(r.r_cw_m, r.r_ccw_m);

  const double alpha_rad = (r.cg_cw_m.x() + r.cg_ccw_m.x()) / (-4.0 * side_m);
  const double beta_rad = (r.cg_cw_m.x() - r.cg_ccw_m.x()) / (-4.0 * side_m);
  r.alpha_deg = alpha_rad * kRadToDeg;
  r.beta_deg = beta_rad * kRadToDeg;

  const double half_sin = std::sin(beta_rad / 2.0);
  r.radius_m = half_sin == 0.0 ? std::copysign(std::numeric_limits<double>::infinity(), beta_rad)
                               : (side_m / 2.0) / half_sin;
  // (R + b/2)/(R − b/2) multiplied through by sin(β/2)/(L/2): finite and exactly 1 at β = 0.
  r.ed = (side_m + track_m * half_sin) / (side_m - track_m * half_sin);
  r.eb = 90.0 / (90.0 - r.alpha_deg);

  r.c_left = 2.0 / (r.ed + 1.0);
  r.c_right = 2.0 / (1.0 / r.ed + 1.0);
  r.track_corrected_m = r.eb * track_m;
  return r;
}

OdometryCalibration applyUmbmark(const OdometryCalibration& current, const UmbmarkResult& r) {
  return {current.left_scale * r.c_left, current.right_scale * r.c_right, current.track_m * r.eb};
}

}  // namespace ab
