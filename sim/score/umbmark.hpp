// UMBmark (Borenstein & Feng 1996): estimates the two dominant systematic odometry errors of a
// differential-drive base, unequal wheel diameters (E_d) and an uncertain track (E_b), from the
// return errors of square runs driven clockwise and counter-clockwise, and the corrections.
//
// Conventions (these are what make the paper's formulas come out with the signs below):
//   - x forward, y to the left, yaw counter-clockwise positive (right-handed, as Pose2);
//   - every run starts at the origin facing +x; clockwise = right turns (the square lies in
//     y ≤ 0), counter-clockwise = left turns (y ≥ 0); the robot drives the square by its own
//     odometry, so its odometry believes it returned to the origin;
//   - return error ε = true end position − odometry end position, both in the start frame;
//   - E_d = D_R / D_L (right over left wheel diameter); E_b = true track / nominal track.
// To first order the errors separate in x (derived in umbmark.cpp, checked by a kinematic
// simulation in tests/score_umbmark_test.cpp):
//   - α is the angle every 90° turn falls short by (α > 0: the robot under-turns, as it does when
//     the true track is wider than nominal). It gives x_cw = x_ccw = −2Lα.
//   - β is the heading change along each straight leg, counter-clockwise positive (β > 0: the
//     path bends left, as it does when the right wheel is larger). It gives x_cw = −x_ccw = −2Lβ.
// So α = (x_cw + x_ccw)/(−4L) and β = (x_cw − x_ccw)/(−4L), exactly the paper's equations.
#pragma once

#include <Eigen/Core>
#include <span>

namespace ab {

struct UmbmarkResult {
  Eigen::Vector2d cg_cw_m{0.0, 0.0};   // centre of gravity (mean) of the clockwise ε
  Eigen::Vector2d cg_ccw_m{0.0, 0.0};  // same for the counter-clockwise runs
  double r_cw_m = 0.0;                 // ‖cg_cw‖
  double r_ccw_m = 0.0;                // ‖cg_ccw‖
  double emax_syst_m = 0.0;            // max(r_cw, r_ccw): the measure of systematic odometry error
  double alpha_deg = 0.0;              // turn shortfall per corner (see above)
  double beta_deg = 0.0;               // heading change per straight leg (see above)
  double radius_m = 0.0;               // R = (L/2)/sin(β/2), signed like β; ±inf when β = 0
  double ed = 1.0;                     // E_d = D_R/D_L = (R + b/2)/(R − b/2)
  double eb = 1.0;                     // E_b = 90°/(90° − α)
  double c_left = 1.0;                 // 2/(E_d + 1): multiply the left wheel's distance by it
  double c_right = 1.0;                // 2/(1/E_d + 1): multiply the right wheel's distance by it
  double track_corrected_m = 0.0;      // E_b · b: the track odometry should use
};

// cw_errors_m / ccw_errors_m: ε of each clockwise / counter-clockwise run (the paper uses five
// of each). side_m: the square's side L; track_m: the nominal track b that odometry used.
// Throws std::invalid_argument if either run set is empty or side_m or track_m is not > 0.
// β = 0 gives E_d = 1 exactly (E_d is computed as (L + b·sin(β/2))/(L − b·sin(β/2)), the same
// quantity without the infinite R), so error-free runs give E_d = E_b = 1 and c_L = c_R = 1.
UmbmarkResult umbmark(std::span<const Eigen::Vector2d> cw_errors_m,
                      std::span<const Eigen::Vector2d> ccw_errors_m, double side_m, double track_m);

// The kinematic parameters odometry uses: wheel distance = encoder distance × scale, heading
// change = (right − left distance) / track. Nominal: scales 1 and the nominal track.
struct OdometryCalibration {
  double left_scale = 1.0;
  double right_scale = 1.0;
  double track_m = 0.0;
};

// The calibration after applying `r`, a UMBmark measured while odometry used `current`:
// scales multiplied by c_L and c_R, track multiplied by E_b. The formulas are first order: with
// E_d = 1.002 and E_b = 1.01 together one pass leaves ~5 % of each deviation (the α·β cross
// terms); a second UMBmark with the corrected odometry, applied on top, leaves < 0.1 %.
// The overall E_d estimate is right_scale / left_scale, E_b is track_m / nominal track.
OdometryCalibration applyUmbmark(const OdometryCalibration& current, const UmbmarkResult& r);

}  // namespace ab
