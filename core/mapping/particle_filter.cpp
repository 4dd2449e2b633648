// The particle filter's steps; see particle_filter.hpp.
#include "core/mapping/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/mapping/motion_model.hpp"

namespace ab {

MonteCarloLocalizer::MonteCarloLocalizer(const LocalizationParams& params, const Pose2& start,
                                         std::uint64_t seed)
    : params_(params), rng_(seed), mean_(start) {
  const std::size_t n = static_cast<std::size_t>(std::max(1, params.particles));
  particles_.resize(n);
  const double w = 1.0 / static_cast<double>(n);
  for (Particle& p : particles_) {
    p.pose.x_m = start.x_m + rng_.normal(0.0, params.init_std_xy_m);
    p.pose.y_m = start.y_m + rng_.normal(0.0, params.init_std_xy_m);
    p.pose.yaw_rad = wrapAngle(start.yaw_rad + rng_.normal(0.0, params.init_std_yaw_rad));
    p.weight = w;
  }
  updateMean();
}

void MonteCarloLocalizer::setMap(const BinaryGrid& map) {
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
  const OdometryStep step = decomposeOdometry(odometry_at_run_, odometry);
  for (Particle& p : particles_) p.pose = sampleMotion(p.pose, step, params_, rng_);
  odometry_at_run_ = odometry;
  weigh(*scan);
  double sum_sq = 0.0;
  for (const Particle& p : particles_) sum_sq += p.weight * p.weight;
  const double n_eff = 1.0 / sum_sq;
  updateMean();
  if (n_eff < params_.resample_neff_ratio * static_cast<double>(particles_.size()))
    resampleLowVariance();
  ++runs_;
  return true;
}

// Likelihood field (Thrun et al. table 6.3): each used beam end point scores
// z_hit * N(d; 0, sigma_hit) + z_rand / range_max, d = distance to the nearest obstacle; beams
// are independent, so the log-likelihoods add. Max-range and invalid beams are skipped, as amcl
// does. Weights are normalised through the largest log-likelihood to avoid underflow.
void MonteCarloLocalizer::weigh(const LidarScan& scan) {
  std::vector<std::size_t> beams;
  const std::size_t n = scan.ranges_m.size();
  const std::size_t used = static_cast<std::size_t>(std::max(1, params_.beams));
  for (std::size_t k = 0; k < used && n > 0; ++k) {
    const std::size_t i = used == 1 ? n / 2 : k * (n - 1) / (used - 1);
    const double r = scan.ranges_m[i];
    if (std::isfinite(r) && r >= scan.range_min_m && r <= scan.range_max_m) beams.push_back(i);
  }
  const double denom = 2.0 * params_.sigma_hit_m * params_.sigma_hit_m;
  const double z_rand = params_.z_rand / scan.range_max_m;
  std::vector<double> log_w(particles_.size());
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < particles_.size(); ++j) {
    const Pose2 sensor = particles_[j].pose.compose({scan.mount_x_m, scan.mount_y_m, 0.0});
    double lw = std::log(particles_[j].weight);
    for (std::size_t i : beams) {
      const double a =
          sensor.yaw_rad + scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
      const double r = scan.ranges_m[i];
      const double d =
          field_->distance_m(sensor.x_m + r * std::cos(a), sensor.y_m + r * std::sin(a));
      lw += std::log(params_.z_hit * std::exp(-d * d / denom) + z_rand);
    }
    log_w[j] = lw;
    best = std::max(best, lw);
  }
  double sum = 0.0;
  for (std::size_t j = 0; j < particles_.size(); ++j) {
    particles_[j].weight = std::exp(log_w[j] - best);
    sum += particles_[j].weight;
  }
  for (Particle& p : particles_) p.weight /= sum;
}

// Low-variance (systematic) resampling (Thrun et al. table 4.4): one random offset, N evenly
// spaced pointers into the cumulative weights.
void MonteCarloLocalizer::resampleLowVariance() {
  const std::size_t n = particles_.size();
  const double step = 1.0 / static_cast<double>(n);
  const double r = rng_.uniform01() * step;
  scratch_.clear();
  double c = particles_[0].weight;
  std::size_t i = 0;
  for (std::size_t m = 0; m < n; ++m) {
    const double u = r + static_cast<double>(m) * step;
    while (u > c && i + 1 < n) c += particles_[++i].weight;
    scratch_.push_back({particles_[i].pose, step});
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
