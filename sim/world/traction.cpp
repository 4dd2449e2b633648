// Implicit creep forces with friction-circle clamping; see traction.hpp.
#include "sim/world/traction.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace ab {
namespace {

using Mat43 = Eigen::Matrix<double, 4, 3>;
using Vec4 = Eigen::Vector4d;

// Scales a wheel's (long, lat) force onto the friction circle; true when it had to.
bool clampToCircle(double& f_long, double& f_lat, double max_n) {
  const double norm = std::hypot(f_long, f_lat);
  if (norm <= max_n) return false;
  // A sliding wheel pushes with mu*N against the direction the implicit creep asked for,
  // i.e. against the slip it would otherwise leave.
  const double scale = max_n / norm;
  f_long *= scale;
  f_lat *= scale;
  return true;
}

}  // namespace

TractionForces solveTraction(const TractionInput& in) {
  const double b = in.half_track_m;
  // Rows: left longitudinal, left lateral, right longitudinal, right lateral (per wheel pairs, so
  // a clamped wheel is one 2-block). Contact point (0, y): velocity (vx - w*y, vy).
  Mat43 J;
  J << 1.0, 0.0, -b, 0.0, 1.0, 0.0, 1.0, 0.0, b, 0.0, 1.0, 0.0;
  const Eigen::Vector3d minv(1.0 / in.mass_kg, 1.0 / in.mass_kg, 1.0 / in.yaw_inertia_kg_m2);
  const Eigen::Vector3d u(in.vx_m_s, in.vy_m_s, in.yaw_rate_rad_s);
  const Eigen::Vector3d f_ext(in.ext_fx_n, in.ext_fy_n, in.ext_torque_n_m);
  const Vec4 w(in.wheel_left_m_s, 0.0, in.wheel_right_m_s, 0.0);
  const double C = in.slip_stiffness_n_per_m_s, h = in.step_s;

  const Eigen::Matrix4d A = J * minv.asDiagonal() * J.transpose();  // contact-space inverse mass
  // Slip at the step end without traction: s = J (u + h M^-1 F_ext) - w.
  const Vec4 s_free = J * (u + h * minv.cwiseProduct(f_ext)) - w;
  const Eigen::Matrix4d K = Eigen::Matrix4d::Identity() + C * h * A;
  Vec4 lambda = K.partialPivLu().solve(-C * s_free);

  TractionForces out;
  out.left_sliding = clampToCircle(lambda[0], lambda[1], in.max_force_n);
  out.right_sliding = clampToCircle(lambda[2], lambda[3], in.max_force_n);
  if (out.left_sliding != out.right_sliding) {
    // One wheel slides with a known force; the other still grips: solve its 2x2 block again
    // with the sliding wheel's force as a given external force.
    const int fixed = out.left_sliding ? 0 : 2;
    const int free = 2 - fixed;
    const Eigen::Matrix2d Kff = K.block<2, 2>(free, free);
    const Eigen::Vector2d rhs =
        -C * (s_free.segment<2>(free) + h * A.block<2, 2>(free, fixed) * lambda.segment<2>(fixed));
    Eigen::Vector2d lf = Kff.partialPivLu().solve(rhs);
    const bool now_sliding = clampToCircle(lf[0], lf[1], in.max_force_n);
    lambda.segment<2>(free) = lf;
    (out.left_sliding ? out.right_sliding : out.left_sliding) = now_sliding;
  }
  out.left_long_n = lambda[0];
  out.left_lat_n = lambda[1];
  out.right_long_n = lambda[2];
  out.right_lat_n = lambda[3];
  const Eigen::Vector3d gen = J.transpose() * lambda;
  out.fx_n = gen[0];
  out.fy_n = gen[1];
  out.torque_n_m = gen[2];
  return out;
}

}  // namespace ab
