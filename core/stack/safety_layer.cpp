// The lidar safety layer; see safety_layer.hpp.
#include "core/stack/safety_layer.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace ab {

double frontGap_m(const LidarScan& scan, double radius_m, double half_angle_rad) {
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r)) continue;
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    const double x = scan.mount_x_m + r * std::cos(a), y = scan.mount_y_m + r * std::sin(a);
    if (x <= 0.0 || std::abs(y) >= radius_m || std::abs(std::atan2(y, x)) > half_angle_rad)
      continue;
    // The disc touches the point once its centre has moved x - sqrt(R² - y²) ahead.
    gap = std::min(gap, x - std::sqrt(radius_m * radius_m - y * y));
  }
  return gap;
}

SafetyLayer::SafetyLayer(const SafetyParams& params, double footprint_radius_m,
                         double wheel_radius_m)
    : params_(params), radius_m_(footprint_radius_m), wheel_radius_m_(wheel_radius_m) {}

bool SafetyLayer::takeReplan() {
  const bool r = replan_;
  replan_ = false;
  return r;
}

WheelCommand SafetyLayer::filter(const WheelCommand& wanted, const LidarScan* scan,
                                 const WheelSpeeds& measured, double dt_s, std::string* event) {
  if (!params_.enabled) return wanted;
  if (scan) gap_m_ = frontGap_m(*scan, radius_m_, params_.sector_half_angle_rad);
  const double v_m_s = 0.5 * wheel_radius_m_ * (measured.left_rad_s + measured.right_rad_s);
  phase_s_ += dt_s;
  switch (phase_) {
    case Phase::Clear: {
      const double wanted_m_s = 0.5 * wheel_radius_m_ * (wanted.left_rad_s + wanted.right_rad_s);
      if (wanted_m_s <= 0.0 || !std::isfinite(gap_m_)) return wanted;
      if (gap_m_ >= params_.margin_m) {
        // Slow down towards the obstacle: at most the speed that covers the gap beyond the
        // margin in reaction_s, both wheels scaled alike (the path's curvature is kept).
        const double limit_m_s = (gap_m_ - params_.margin_m) / params_.reaction_s;
        if (wanted_m_s <= limit_m_s) return wanted;
        const double k = limit_m_s / wanted_m_s;
        return {k * wanted.left_rad_s, k * wanted.right_rad_s};
      }
      ++stops_;
      phase_ = Phase::Backing;
      phase_s_ = 0.0;
      backed_m_ = 0.0;
      if (event) {
        char text[128];
        std::snprintf(text, sizeof text, "safety stop: obstacle %.3f m ahead at %.2f m/s", gap_m_,
                      v_m_s);
        *event = text;
      }
      return {};
    }
    case Phase::Backing:
      backed_m_ -= std::min(v_m_s, 0.0) * dt_s;
      // First come to rest, then reverse until backoff_m are driven (or the time is up).
      if (backed_m_ >= params_.backoff_m || phase_s_ > params_.backoff_timeout_s) {
        phase_ = Phase::Settling;
        phase_s_ = 0.0;
        return {};
      }
      if (phase_s_ < params_.stop_s) return {};
      return {-params_.backoff_speed_rad_s, -params_.backoff_speed_rad_s};
    case Phase::Settling:
      if (std::abs(measured.left_rad_s) + std::abs(measured.right_rad_s) < 1e-3 ||
          phase_s_ > params_.backoff_timeout_s) {
        phase_ = Phase::Clear;
        replan_ = true;
        gap_m_ = std::numeric_limits<double>::infinity();  // judge the next sweep afresh
      }
      return {};
  }
  return {};
}

}  // namespace ab
