// The particle filter's steps; see particle_filter.hpp.
#include "robot/mapping/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/mapping/motion_model.hpp"

namespace ab {
namespace {

// The beam model's table spacing: far below the lidar's noise and the field's resolution, so
// linear interpolation in it is as good as the formula.
constexpr double kLogPStep_m = 0.001;

}  // namespace

MonteCarloLocalizer::MonteCarloLocalizer(const LocalizationParams& params, const Pose2& start,
                                         std::uint64_t seed)
    : params_(params), rng_(seed), mean_(start) {
  const std::size_t n = static_cast<std::size_t>(std::max(1, params.particles));
  particles_.resize(n);
  const double w = 1.0 / static_cast<double>(n);
  // A built map is drawn in the frame of the believed start, so that pose is exact by
  // definition: spread particles there would only let the first sweeps rotate and shift the map
  // (and with it every later belief) by the noise of the first few weightings.
  const bool spread = params.map == LocalizationMap::Known;
  for (Particle& p : particles_) {
    p.pose = start;
    if (spread) {
      p.pose.x_m += rng_.normal(0.0, params.init_std_xy_m);
      p.pose.y_m += rng_.normal(0.0, params.init_std_xy_m);
      p.pose.yaw_rad = wrapAngle(start.yaw_rad + rng_.normal(0.0, params.init_std_yaw_rad));
    }
    p.weight = w;
  }
  updateMean();
}

void MonteCarloLocalizer::setMap(const BinaryGrid& map) {
  const ObstacleSurface surface = params_.map == LocalizationMap::Known
                                      ? ObstacleSurface::CellEdges
                                      : ObstacleSurface::CellCentres;
  field_ = std::make_unique<LikelihoodField>(map, params_.max_dist_m, surface);
}

void MonteCarloLocalizer::setMap(const StorePlan& plan, const GridGeometry& geometry) {
  field_ = std::make_unique<LikelihoodField>(plan, geometry, params_.max_dist_m);
}

void MonteCarloLocalizer::setMap(const CellMap& map) {
  field_ = std::make_unique<LikelihoodField>(map, params_.max_dist_m);
}

bool MonteCarloLocalizer::update(const Pose2& odometry, const LidarScan* scan) {
  odometry_now_ = odometry;
  if (!has_odometry_) {
    has_odometry_ = true;
    odometry_at_run_ = odometry;
    return false;
  }
  if (scan == nullptr || !field_) return false;
  const Pose2 moved = odometry_at_run_.between(odometry);
  if (std::hypot(moved.x_m, moved.y_m) < params_.update_min_d_m &&
      std::abs(moved.yaw_rad) < params_.update_min_a_rad)
    return false;
  const Pose2 predicted = mean_.compose(moved);
  const OdometryStep step = decomposeOdometry(odometry_at_run_, odometry);
  for (Particle& p : particles_) p.pose = sampleMotion(p.pose, step, params_, rng_);
  odometry_at_run_ = odometry;
  selectBeams(*scan, predicted);
  weigh();
  updateMean();
  const double inject = injectionShare();
  if (inject > 0.0 || n_eff_ < params_.resample_neff_ratio * static_cast<double>(particles_.size()))
    resampleLowVariance(inject);
  ++runs_;
  return true;
}

// amcl's augmented MCL (Thrun et al. table 8.3): a fast and a slow average of how well the
// particles explain the sweeps; when the fast one falls below the slow one, the sweeps fit worse
// than they used to, the cloud has most likely lost the robot (a collision turned the base
// without the encoders seeing it, say), and that share of the resampled particles is drawn
// anew. amcl draws them over the whole free map; here they are drawn about the estimate: the
// store's aisles look alike, and a jump to the next aisle is worse than a slow recovery.
double MonteCarloLocalizer::injectionShare() {
  if (!(params_.recovery_alpha_slow > 0.0 && params_.recovery_alpha_fast > 0.0) || beams_.empty())
    return 0.0;
  if (!(fit_slow_ > 0.0)) fit_slow_ = fit_fast_ = fit_;
  fit_slow_ += params_.recovery_alpha_slow * (fit_ - fit_slow_);
  fit_fast_ += params_.recovery_alpha_fast * (fit_ - fit_fast_);
  return std::max(0.0, 1.0 - fit_fast_ / fit_slow_);
}

double MonteCarloLocalizer::logLikelihood(const LidarScan& scan, const Pose2& pose) {
  selectBeams(scan, pose);
  return scoreBeams(pose);
}

// The beam model and the beams' directions depend only on the lidar's constants, so they are
// made once for the first sweep (and again should another lidar's sweep come in).
void MonteCarloLocalizer::prepareSweep(const LidarScan& scan) {
  if (scan.range_max_m != log_p_range_max_m_) {
    // The beam model (Thrun et al. table 6.3): z_hit * N(d; 0, sigma_hit) + z_rand / range_max
    // for an end point at distance d from the nearest obstacle, unnormalised as in amcl.
    const double denom = 2.0 * params_.sigma_hit_m * params_.sigma_hit_m;
    const double z_rand = params_.z_rand / scan.range_max_m;
    const std::size_t n = static_cast<std::size_t>(std::ceil(params_.max_dist_m / kLogPStep_m)) + 2;
    log_p_table_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double d = static_cast<double>(k) * kLogPStep_m;
      log_p_table_[k] = std::log(params_.z_hit * std::exp(-d * d / denom) + z_rand);
    }
    log_p_range_max_m_ = scan.range_max_m;
  }
  if (dir_cos_.size() != scan.ranges_m.size() || scan.angle_min_rad != dir_angle_min_rad_ ||
      scan.angle_increment_rad != dir_increment_rad_) {
    dir_cos_.resize(scan.ranges_m.size());
    dir_sin_.resize(scan.ranges_m.size());
    for (std::size_t i = 0; i < dir_cos_.size(); ++i) {
      const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
      dir_cos_[i] = std::cos(a);
      dir_sin_[i] = std::sin(a);
    }
    dir_angle_min_rad_ = scan.angle_min_rad;
    dir_increment_rad_ = scan.angle_increment_rad;
  }
}

// Up to `beams` beams evenly spread over the sweep's usable ones. Max-range and invalid readings
// are skipped, as amcl does (a beam that saw nothing says little in a store whose aisles are
// longer than the lidar's range), and so are beams that end in cells the map has not seen; the
// budget goes to the rest, so a sweep down an aisle with half its beams empty is still scored on
// `beams` beams.
void MonteCarloLocalizer::selectBeams(const LidarScan& scan, const Pose2& reference) {
  prepareSweep(scan);
  const double c = std::cos(reference.yaw_rad), s = std::sin(reference.yaw_rad);
  beams_.clear();
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!(std::isfinite(r) && r >= scan.range_min_m && r <= scan.range_max_m)) continue;
    const BeamEnd e{scan.mount_x_m + r * dir_cos_[i], scan.mount_y_m + r * dir_sin_[i]};
    if (field_->known(reference.x_m + c * e.x_m - s * e.y_m, reference.y_m + s * e.x_m + c * e.y_m))
      beams_.push_back(e);
  }
  const std::size_t n = beams_.size();
  const std::size_t used =
      std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, params_.beams)));
  // In place: the k-th kept beam comes from index >= k.
  for (std::size_t k = 0; k < used; ++k)
    beams_[k] = beams_[used == 1 ? n / 2 : k * (n - 1) / (used - 1)];
  beams_.resize(used);
}

double MonteCarloLocalizer::beamLogLikelihood(double d_m) const {
  const double f = d_m / kLogPStep_m;
  const std::size_t k = std::min(static_cast<std::size_t>(f), log_p_table_.size() - 2);
  const double t = std::min(f - static_cast<double>(k), 1.0);
  return log_p_table_[k] + t * (log_p_table_[k + 1] - log_p_table_[k]);
}

// Beams are independent given the pose, so their log-likelihoods add.
double MonteCarloLocalizer::scoreBeams(const Pose2& pose) const {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  double sum = 0.0;
  for (const BeamEnd& b : beams_) {
    const double x = pose.x_m + c * b.x_m - s * b.y_m;
    const double y = pose.y_m + s * b.x_m + c * b.y_m;
    sum += beamLogLikelihood(field_->distance_m(x, y));
  }
  return sum;
}

// Weights are normalised through the largest log-weight, so none underflows to zero together.
// The fit is the prior-weighted mean over particles of exp(mean log-likelihood per beam): in
// (0, 1], independent of how many beams were scored, about 0.95 on the right pose.
void MonteCarloLocalizer::weigh() {
  log_w_.resize(particles_.size());
  double best = -std::numeric_limits<double>::infinity();
  const double per_beam = beams_.empty() ? 0.0 : 1.0 / static_cast<double>(beams_.size());
  fit_ = 0.0;
  for (std::size_t j = 0; j < particles_.size(); ++j) {
    const double ll = scoreBeams(particles_[j].pose);
    fit_ += particles_[j].weight * std::exp(ll * per_beam);
    log_w_[j] = std::log(particles_[j].weight) + ll;
    best = std::max(best, log_w_[j]);
  }
  double sum = 0.0;
  for (std::size_t j = 0; j < particles_.size(); ++j) {
    particles_[j].weight = std::exp(log_w_[j] - best);
    sum += particles_[j].weight;
  }
  double sum_sq = 0.0;
  for (Particle& p : particles_) {
    p.weight /= sum;
    sum_sq += p.weight * p.weight;
  }
  n_eff_ = 1.0 / sum_sq;
}

// Low-variance (systematic) resampling (Thrun et al. table 4.4): one random offset, N evenly
// spaced pointers into the cumulative weights. Each output particle is replaced, with
// probability `inject`, by one drawn about the estimate with the recovery spread.
void MonteCarloLocalizer::resampleLowVariance(double inject) {
  const std::size_t n = particles_.size();
  const double step = 1.0 / static_cast<double>(n);
  const double r = rng_.uniform01() * step;
  scratch_.clear();
  double c = particles_[0].weight;
  std::size_t i = 0;
  for (std::size_t m = 0; m < n; ++m) {
    const double u = r + static_cast<double>(m) * step;
    while (u > c && i + 1 < n) c += particles_[++i].weight;
    Pose2 pose = particles_[i].pose;
    if (inject > 0.0 && rng_.uniform01() < inject) {
      pose = {mean_.x_m + rng_.normal(0.0, params_.recovery_std_xy_m),
              mean_.y_m + rng_.normal(0.0, params_.recovery_std_xy_m),
              wrapAngle(mean_.yaw_rad + rng_.normal(0.0, params_.recovery_std_yaw_rad))};
    }
    scratch_.push_back({pose, step});
  }
  particles_.swap(scratch_);
  ++resamples_;
}

void MonteCarloLocalizer::updateMean() {
  double x = 0.0, y = 0.0, c = 0.0, s = 0.0;
  for (const Particle& p : particles_) {
    x += p.weight * p.pose.x_m;
    y += p.weight * p.pose.y_m;
    c += p.weight * std::cos(p.pose.yaw_rad);
    s += p.weight * std::sin(p.pose.yaw_rad);
  }
  mean_ = {x, y, std::atan2(s, c)};
}

Pose2 MonteCarloLocalizer::estimate() const {
  return mean_.compose(odometry_at_run_.between(odometry_now_));
}

Eigen::Matrix3d MonteCarloLocalizer::covariance() const {
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Particle& p : particles_) {
    const Eigen::Vector3d d(p.pose.x_m - mean_.x_m, p.pose.y_m - mean_.y_m,
                            wrapAngle(p.pose.yaw_rad - mean_.yaw_rad));
    cov += p.weight * d * d.transpose();
  }
  return cov;
}

}  // namespace ab
