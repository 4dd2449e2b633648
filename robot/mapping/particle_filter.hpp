// Monte Carlo localisation (localization.method: mcl) in the manner of ROS amcl: particles move
// by the odometry motion model, are weighted by the likelihood-field beam model on a map (the
// known store plan or the robot's built map), are resampled by low-variance sampling when the
// effective sample size falls, and are partly drawn afresh about the estimate when the sweeps
// stop fitting (amcl's recovery). All randomness comes from the ab::Rng seeded at construction.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "robot/api/readings.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/mapping/likelihood_field.hpp"
#include "robot/mapping/mapping_params.hpp"
#include "robot/rng/rng.hpp"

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

  // The map the beams are scored against (rebuilds the likelihood field). Its obstacle surfaces
  // are read as params.map says: the known map is a raster of solid boxes (surfaces on cell
  // edges), the built map holds the cells where beams ended (surfaces at cell centres).
  void setMap(const BinaryGrid& map);
  // The known map as the store plan's boxes themselves (exact surfaces, see LikelihoodField):
  // better than its raster, whose faces are up to a cell off.
  void setMap(const StorePlan& plan, const GridGeometry& geometry);
  // A built map with its unknown cells: beams that end (at the predicted pose) in a cell the
  // map has not seen are not scored. Otherwise a beam on a shelf face just beyond the mapped
  // part scores best on particles that lag behind, whose end points fall back onto the mapped
  // part, and the belief is dragged back along every aisle.
  void setMap(const CellMap& map);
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
  // The effective sample size 1 / sum(w^2) after the last run's weighting, before resampling.
  double effectiveSampleSize() const { return n_eff_; }
  // How well the last run's sweep fitted the particles: the prior-weighted mean over particles of
  // exp(mean log-likelihood per beam), in (0, 1].
  double fit() const { return fit_; }

  // The log-likelihood of `scan` seen from base pose `pose` under the beam model (the sum over
  // the beams the filter uses). Needs a map.
  double logLikelihood(const LidarScan& scan, const Pose2& pose);

 private:
  // A beam's end point in the base frame (the lidar's mount offset included).
  struct BeamEnd {
    double x_m = 0.0;
    double y_m = 0.0;
  };

  void prepareSweep(const LidarScan& scan);
  // The beams to score: valid ones that end in known map cells seen from `reference`.
  void selectBeams(const LidarScan& scan, const Pose2& reference);
  double beamLogLikelihood(double d_m) const;
  double scoreBeams(const Pose2& pose) const;
  void weigh();
  double injectionShare();  // updates the fit averages
  void resampleLowVariance(double inject);
  void updateMean();

  LocalizationParams params_;
  Rng rng_;
  std::unique_ptr<LikelihoodField> field_;
  std::vector<Particle> particles_;
  std::vector<Particle> scratch_;
  std::vector<BeamEnd> beams_;  // the current sweep's used beams
  std::vector<double> log_w_;   // per particle, reused
  // log(z_hit exp(-d^2 / 2 sigma^2) + z_rand / range_max) on d = k mm, for the range_max it was
  // made for: one table lookup per beam instead of an exp and a log.
  std::vector<double> log_p_table_;
  double log_p_range_max_m_ = -1.0;
  // cos and sin of each beam's angle in the sensor frame, for the sweep layout they were made for.
  std::vector<double> dir_cos_, dir_sin_;
  double dir_angle_min_rad_ = 0.0, dir_increment_rad_ = 0.0;
  bool has_odometry_ = false;
  Pose2 odometry_at_run_;  // odometry when the filter last ran
  Pose2 odometry_now_;
  Pose2 mean_;
  double n_eff_ = 0.0;
  double fit_ = 0.0;                        // the last run's fit (see weigh)
  double fit_slow_ = 0.0, fit_fast_ = 0.0;  // its slow and fast averages (0 = none yet)
  int runs_ = 0;
  int resamples_ = 0;
};

}  // namespace ab
