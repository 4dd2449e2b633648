// The lidar sweep; see lidar_model.hpp.
#include "sim/world/lidar_model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ab {
namespace {
// Sweep times are compared with a little slack so that t = k / rate computed from a step count
// (e.g. 25 * 0.016 vs 4 / 10) does not miss its sweep by one rounding.
constexpr double kScheduleSlack = 1e-9;
// Mixed into the episode seed for the limited sweeps' noise stream (ASCII "LIMITED").
constexpr std::uint64_t kLimitedStreamTag = 0x4c494d49544544ull;
}  // namespace

LidarModel::LidarModel(const LidarParams& params, bool noise_enabled, std::uint64_t episode_seed)
    : p_(params),
      noise_(noise_enabled && params.noise_std_m > 0.0),
      rng_(episode_seed, Stream::Lidar),
      limited_rng_(splitmix64(episode_seed ^ kLimitedStreamTag), Stream::Lidar) {
  if (p_.rays < 2) throw std::invalid_argument("lidar needs at least 2 rays");
  if (!(p_.rate_hz > 0.0)) throw std::invalid_argument("lidar rate must be > 0");
  if (!(p_.range_max_m > p_.range_min_m))
    throw std::invalid_argument("lidar range_max must exceed range_min");
  const double increment = p_.fov_rad / (p_.rays - 1);
  dir_x_.resize(p_.rays);
  dir_y_.resize(p_.rays);
  for (int i = 0; i < p_.rays; ++i) {
    const double a = -0.5 * p_.fov_rad + i * increment;
    dir_x_[i] = std::cos(a);
    dir_y_[i] = std::sin(a);
  }
  ends_.resize(p_.rays);
  fractions_.resize(p_.rays);
  scan_.angle_min_rad = -0.5 * p_.fov_rad;
  scan_.angle_increment_rad = increment;
  scan_.range_min_m = p_.range_min_m;
  scan_.range_max_m = p_.range_max_m;
  scan_.mount_x_m = p_.mount_x_m;
  scan_.mount_y_m = p_.mount_y_m;
  scan_.ranges_m.resize(p_.rays);
}

bool LidarModel::due(double t_s) const {
  return t_s * p_.rate_hz + kScheduleSlack >= static_cast<double>(next_index_);
}

void LidarModel::setRate(double rate_hz, double t_s) {
  if (rate_hz == p_.rate_hz) return;
  p_.rate_hz = rate_hz;
  next_index_ = static_cast<std::int64_t>(std::ceil(t_s * rate_hz - kScheduleSlack));
}

void LidarModel::setRangeLimit(double range_m) {
  if (!(range_m >= 0.0)) throw std::invalid_argument("a lidar range limit must be >= 0 m");
  limit_m_ = range_m > 0.0 && range_m < p_.range_max_m ? range_m : 0.0;
}

const LidarScan& LidarModel::sweep(double t_s, const Pose2& base_pose, StaticRayCaster& caster) {
  next_index_ = static_cast<std::int64_t>(std::floor(t_s * p_.rate_hz + kScheduleSlack)) + 1;
  const Pose2 sensor = base_pose.compose({p_.mount_x_m, p_.mount_y_m, 0.0});
  const double c = std::cos(sensor.yaw_rad), s = std::sin(sensor.yaw_rad);
  // Box2D works in float: the fan's origin and end points are what both casters see.
  const b2Vec2 origin(static_cast<float>(sensor.x_m), static_cast<float>(sensor.y_m));
  const bool limited = limit_m_ > 0.0;
  Rng& rng = limited ? limited_rng_ : rng_;
  const double ox = origin.x, oy = origin.y, r = limited ? limit_m_ : p_.range_max_m;
  for (int i = 0; i < p_.rays; ++i) {
    const double wx = c * dir_x_[i] - s * dir_y_[i];
    const double wy = s * dir_x_[i] + c * dir_y_[i];
    ends_[i].Set(static_cast<float>(ox + r * wx), static_cast<float>(oy + r * wy));
  }
  RayFan fan;
  fan.origin = origin;
  fan.ends = ends_.data();
  fan.count = p_.rays;
  fan.first_angle_rad = sensor.yaw_rad + scan_.angle_min_rad;
  fan.increment_rad = scan_.angle_increment_rad;
  fan.length_m = r;
  caster.castFan(fan, fractions_.data());

  constexpr double inf = std::numeric_limits<double>::infinity();
  const int first = p_.body_mask ? p_.mask_first : 0;
  const int last = p_.body_mask ? p_.mask_last : p_.rays - 1;
  scan_.t_s = t_s;
  scan_.range_max_m = r;
  for (int i = 0; i < p_.rays; ++i) {
    double range = inf;
    if (fractions_[i] <= 1.0f && i >= first && i <= last) {
      range = static_cast<double>(fractions_[i]) * r;
      // One draw per ray that sees something: a miss reads +inf whatever the noise, so drawing
      // for it would only cost time. The draws stay deterministic (same geometry, same draws).
      if (noise_) range += p_.noise_std_m * rng.normal();
      if (range < p_.range_min_m || range > r) range = inf;
    }
    scan_.ranges_m[i] = range;
  }
  return scan_;
}

}  // namespace ab
