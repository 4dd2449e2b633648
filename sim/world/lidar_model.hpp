// The Hokuyo-like 2D lidar: sweep schedule, ray fan from the mount, Box2D-exact ranges from the
// static ray caster, Gaussian range noise, range limits (and a shorter one on request, for
// consumers of near returns only) and the optional body mask.
#pragma once

#include <cstdint>
#include <vector>

#include "robot/api/readings.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/rng/rng.hpp"
#include "sim/scenario/robot_params.hpp"
#include "sim/world/ray_caster.hpp"

namespace ab {

class LidarModel {
 public:
  // noise_enabled = the robot's master noise switch; noise draws come from (seed, Stream::Lidar).
  LidarModel(const LidarParams& params, bool noise_enabled, std::uint64_t episode_seed);

  // A new sweep is due at time t_s (sweeps are on the fixed grid k / rate_hz).
  bool due(double t_s) const;
  // From t_s on, sweeps are on the grid k / rate_hz (the program chose a longer period); the
  // first one at or after t_s. The same rate changes nothing.
  void setRate(double rate_hz, double t_s);
  double rate_hz() const { return p_.rate_hz; }
  // From the next sweep on, only returns within range_m (at most range_max) are computed; the
  // scan's range_max_m says so and farther returns read +inf. 0 (or range_max and beyond) is
  // the full range. A consumer that needs only near returns (a safety layer) saves the ray
  // casting and noise of the rest. A limited sweep draws its noise from its own stream, so
  // the full sweeps' numbers do not depend on how many limited ones came between them.
  void setRangeLimit(double range_m);
  double rangeLimit_m() const { return limit_m_; }
  // Takes the sweep now, instantaneously at `base_pose`, and schedules the next one.
  const LidarScan& sweep(double t_s, const Pose2& base_pose, StaticRayCaster& caster);

 private:
  LidarParams p_;
  bool noise_;
  Rng rng_;
  Rng limited_rng_;                    // the noise of the limited sweeps
  double limit_m_ = 0;                 // 0: full range
  std::int64_t next_index_ = 0;        // the next sweep is due at next_index_ / rate_hz
  std::vector<double> dir_x_, dir_y_;  // ray directions in the base frame
  std::vector<b2Vec2> ends_;
  std::vector<float> fractions_;
  LidarScan scan_;
};

}  // namespace ab
