// The metric registry's contents; see metrics.hpp. Add a metric here and every output has it.
#include "core/score/metrics.hpp"

#include <array>

namespace ab {
namespace {

constexpr std::array kMetrics = {
    MetricInfo{"sim_time_s", "s", Better::Neither, 3,
               "simulated time until the mission ended (or the watchdog stopped it)"},
    MetricInfo{"distance_m", "m", Better::Neither, 4,
               "length of the true path of the base's axle centre"},
    MetricInfo{"waypoints_reached", "count", Better::Higher, 0,
               "waypoints the controller reached (by its own odometry) before the episode ended"},
    MetricInfo{"drift_final_m", "m", Better::Lower, 6,
               "distance between the true final position and the odometry's final position, "
               "odometry mapped into the world through the true start pose (no alignment); for the "
               "square mission the mean over its runs"},
    MetricInfo{"drift_per_100m_m", "m", Better::Lower, 6,
               "100 m x (sum of the runs' final drifts) / distance_m"},
    MetricInfo{"heading_error_final_deg", "deg", Better::Lower, 4,
               "|true final yaw - odometry final yaw|, the angle wrapped to [0, 180]"},
    MetricInfo{"ate_rmse_m", "m", Better::Lower, 6,
               "absolute trajectory error: RMSE of position after the closed-form 2D rigid "
               "alignment (Horn/Umeyama, no scale) of odometry to ground truth, at control steps; "
               "square mission: mean over runs"},
    MetricInfo{"rpe_trans_pct", "%", Better::Lower, 4,
               "KITTI-style relative error: mean translation error / segment length over all "
               "segments of score.rpe_segment_lengths_m (default 1..8 m) along the true path, "
               "starting every score.rpe_start_stride-th pose; no alignment"},
    MetricInfo{"rpe_rot_deg_per_m", "deg/m", Better::Lower, 6,
               "KITTI-style relative error: mean rotation error / segment length over the same "
               "segments"},
    MetricInfo{"cross_track_rmse_m", "m", Better::Lower, 6,
               "RMSE of the true path's distance from the commanded route (the polyline through "
               "the waypoints or square corners, mapped into the world through the true start)"},
    MetricInfo{"cross_track_max_m", "m", Better::Lower, 6,
               "largest distance of the true path from the commanded route"},
    MetricInfo{"collisions", "count", Better::Lower, 0,
               "times the base's footprint began touching a wall, shelf or table"},
    MetricInfo{"lidar_min_range_m", "m", Better::Higher, 4,
               "shortest lidar range the robot read during the episode (closest approach as "
               "its sensor saw it)"},
    MetricInfo{"umbmark_ed", "ratio", Better::Neither, 6,
               "UMBmark wheel-diameter ratio estimate E_d = D_R/D_L (Borenstein & Feng 1996) "
               "from one pass of the square runs"},
    MetricInfo{"umbmark_eb", "ratio", Better::Neither, 6,
               "UMBmark wheelbase error estimate E_b = true track / nominal track"},
    MetricInfo{"umbmark_emax_syst_m", "m", Better::Lower, 6,
               "UMBmark E_max,syst = max(r_cw, r_ccw), the larger distance of the clockwise "
               "and counter-clockwise centres of gravity of the return errors"},
};

}  // namespace

std::span<const MetricInfo> metricRegistry() { return kMetrics; }

int metricIndex(std::string_view name) {
  for (std::size_t i = 0; i < kMetrics.size(); ++i)
    if (kMetrics[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace ab
