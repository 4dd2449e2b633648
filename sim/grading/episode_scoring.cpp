// Episode scoring; see episode_scoring.hpp.
#include "sim/grading/episode_scoring.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "sim/score/ate.hpp"
#include "sim/score/cross_track.hpp"
#include "sim/score/drift.hpp"
#include "sim/score/rpe.hpp"
#include "sim/score/umbmark.hpp"

namespace ab {
namespace {

std::vector<Pose2> poses(const std::vector<StampedPose2>& stamped) {
  std::vector<Pose2> out;
  out.reserve(stamped.size());
  for (const auto& s : stamped) out.push_back(s.pose);
  return out;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

EpisodeScores scoreEpisode(const EpisodeScoreInput& in) {
  EpisodeScores out;
  auto set = [&](std::string_view name, double v) { out.values.emplace_back(name, v); };
  set("sim_time_s", in.sim_time_s);
  set("distance_m", in.distance_m);
  set("waypoints_reached", in.waypoints_reached);
  set("collisions", in.collisions);
  set("lidar_min_range_m", std::isfinite(in.lidar_min_range_m) ? in.lidar_min_range_m : kNaN);

  double drift_sum = 0, heading_sum = 0, ate_sum = 0;
  double rpe_t_weighted = 0, rpe_r_weighted = 0;
  std::size_t rpe_segments = 0, ct_count = 0;
  double ct_sq = 0, ct_max = 0;
  int measured = 0;
  for (const RunTrajectories& run : in.runs) {
    if (run.truth.empty()) continue;
    const std::vector<Pose2> truth = poses(run.truth);
    const CrossTrackResult ct = crossTrack(truth, run.route_world);
    if (ct.count > 0) {
      ct_sq += ct.rmse_m * ct.rmse_m * static_cast<double>(ct.count);
      ct_count += ct.count;
      ct_max = std::max(ct_max, ct.max_m);
    }
    if (!run.odometryScored()) continue;
    ++measured;
    // From the first step the pose was told on (the whole run for the built-in stack).
    const auto from = static_cast<std::ptrdiff_t>(run.odometry_from);
    const std::vector<Pose2> told = poses(run.odometry_world);
    const std::vector<Pose2> odom(told.begin() + from, told.end());
    const std::vector<Pose2> seen(truth.begin() + from, truth.end());
    const Drift d = finalDrift(seen, odom);
    drift_sum += d.distance_m;
    heading_sum += std::abs(d.heading_rad) * kDegPerRad;
    ate_sum += ateRmse2D(seen, odom);
    const RpeResult rpe = rpeKitti2D(seen, odom, in.score->rpe_segment_lengths_m,
                                     static_cast<std::size_t>(in.score->rpe_start_stride));
    if (rpe.segments > 0) {
      rpe_t_weighted += rpe.trans_pct * static_cast<double>(rpe.segments);
      rpe_r_weighted += rpe.rot_deg_per_m * static_cast<double>(rpe.segments);
      rpe_segments += rpe.segments;
    }
  }
  const double n = measured > 0 ? measured : kNaN;
  set("drift_final_m", drift_sum / n);
  // Summed over runs against the distance of all runs: the same as drift / distance for one run.
  set("drift_per_100m_m",
      in.distance_m > 0 && measured > 0 ? 100.0 * drift_sum / in.distance_m : kNaN);
  set("heading_error_final_deg", heading_sum / n);
  set("ate_rmse_m", ate_sum / n);
  const double segs = rpe_segments > 0 ? static_cast<double>(rpe_segments) : kNaN;
  set("rpe_trans_pct", rpe_t_weighted / segs);
  set("rpe_rot_deg_per_m", rpe_r_weighted / segs);
  set("cross_track_rmse_m", ct_count > 0 ? std::sqrt(ct_sq / static_cast<double>(ct_count)) : kNaN);
  set("cross_track_max_m", ct_count > 0 ? ct_max : kNaN);

  bool all_odometry = true;
  for (const RunTrajectories& r : in.runs) all_odometry = all_odometry && r.odometryScored();
  if (in.square && all_odometry && static_cast<int>(in.runs.size()) == 2 * in.runs_per_direction) {
    std::vector<Eigen::Vector2d> cw, ccw;
    for (std::size_t k = 0; k < in.runs.size(); ++k) {
      const RunTrajectories& r = in.runs[k];
      const Eigen::Vector2d eps(r.truth_end.x_m - r.odometry_end.x_m,
                                r.truth_end.y_m - r.odometry_end.y_m);
      (static_cast<int>(k) < in.runs_per_direction ? cw : ccw).push_back(eps);
    }
    const UmbmarkResult u = umbmark(cw, ccw, in.square_side_m, in.nominal_track_m);
    set("umbmark_ed", u.ed);
    set("umbmark_eb", u.eb);
    set("umbmark_emax_syst_m", u.emax_syst_m);
  }
  return out;
}

}  // namespace ab
