// Monte Carlo localisation (localization.method: mcl) in the manner of ROS amcl: particles move
// by the odometry motion model, are weighted by the likelihood-field beam model on a map (the
// known true map or the robot's built map) and are resampled by low-variance sampling when the
// effective sample size falls. All randomness comes from the ab::Rng seeded at construction.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/geom/pose2.hpp"
#include "core/io/readings.hpp"
#include "core/mapping/likelihood_field.hpp"
#include "core/rng/rng.hpp"
#include "core/scenario/mapping_params.hpp"

namespace ab {

struct Particle {
  Pose2 pose;
  double weight = 0.0;
};

class MonteCarloLocalizer {
 public:
  // Particles drawn about `start` (the believed start pose in the map frame) with the
  // configured spread. `seed` feeds the filter's own generator (e.g. the episode's Stack stream).
  MonteCarloLocalizer(const LocalizationParams& params, const Pose2& start, std::uint64_t seed);

  // The map the beams are scored against (rebuilds the likelihood field).
  void setMap(const BinaryGrid& map);
  bool hasMap() const { return field_ != nullptr; }

  // Feeds the odometry pose (any fixed odometry frame) and the newest sweep (nullptr if none).
  // The filter runs (motion, weighting, maybe resampling) when a sweep arrives after at least
  // update_min_d_m of travel or update_min_a_rad of turning since its last run, and a map is
  // set. Returns true when it ran.
  bool update(const Pose2& odometry, const LidarScan* scan);

  // The belief now: the particles' weighted mean at the last run, moved on by the odometry
  // since then (so the estimate is smooth between filter runs).
  Pose2 estimate() const;
  // Weighted covariance of (x, y, yaw) at the last run; yaw differences are wrapped.
  Eigen::Matrix3d covariance() const;
  const std::vector<Particle>& particles() const { return particles_; }
  int runs() const { return runs_; }
  int resamples() const { return resamples_; }

 private:
  void weigh(const LidarScan& scan);
  void resampleLowVariance();
  void updateMean();

  LocalizationParams params_;
  Rng rng_;
  std::unique_ptr<LikelihoodField> field_;
  std::vector<Particle> particles_;
  std::vector<Particle> scratch_;
  bool has_odometry_ = false;
  Pose2 odometry_at_run_;  // odometry when the filter last ran
  Pose2 odometry_now_;
  Pose2 mean_;
  int runs_ = 0;
  int resamples_ = 0;
};

}  // namespace ab
