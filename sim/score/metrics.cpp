// The metric registry's contents; see metrics.hpp. Add a metric here and every output has it.
#include "sim/score/metrics.hpp"

#include <array>

namespace ab {
namespace {

constexpr std::array kMetrics = {
    MetricInfo{"sim_time_s", "s", Better::Neither, 3,
               "simulated time until the mission ended (or the watchdog stopped it)"},
    MetricInfo{"blocks_collected", "count", Better::Higher, 0,
               "target blocks lying in the basket when the episode ended (ground truth)"},
    MetricInfo{"blocks_total", "count", Better::Neither, 0,
               "target blocks of the episode's store (on a shelf inside the walls)"},
    MetricInfo{"blocks_reachable", "count", Better::Neither, 0,
               "target blocks the arm can grasp from some free base pose beside their shelf: an "
               "IK solution within the URDF's joint limits (torso lift included) for a "
               "horizontal grasp into the shelf, the arm clear of boards, panels, tables and "
               "walls at the grasp and along the straight approach (aislebench reach says why "
               "each other block is not)"},
    MetricInfo{"grasp_attempts", "count", Better::Neither, 0,
               "times the gripper closed after reaching for a block"},
    MetricInfo{"grasp_failures", "count", Better::Lower, 0,
               "grasp attempts that did not take a block (missed, collided, or not open around "
               "it)"},
    MetricInfo{"time_to_last_block_s", "s", Better::Lower, 3,
               "simulated time when the last collected block landed in the basket (empty when "
               "none was)"},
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
    MetricInfo{"loc_ate_rmse_m", "m", Better::Lower, 6,
               "ATE (as ate_rmse_m) of the localiser's pose belief (localization.method) "
               "against ground truth; equals ate_rmse_m for the odometry method"},
    MetricInfo{"loc_drift_final_m", "m", Better::Lower, 6,
               "distance between the true final position and the localiser's final belief, in "
               "the world frame (no alignment)"},
    MetricInfo{"map_accuracy", "ratio", Better::Higher, 6,
               "share of observed cells whose built occupancy (obstacle or free) equals the "
               "ground-truth grid rasterised from the scenario, at mapping.resolution_m"},
    MetricInfo{"map_coverage", "ratio", Better::Higher, 6,
               "share of the true free cells inside the store that the robot observed"},
    MetricInfo{"map_false_obstacle_rate", "ratio", Better::Lower, 6,
               "observed truly free cells the map calls obstacles / observed truly free cells"},
    MetricInfo{"map_missed_obstacle_rate", "ratio", Better::Lower, 6,
               "observed true obstacle cells the map calls free / observed true obstacle "
               "cells"},
    MetricInfo{"detections_tp", "count", Better::Higher, 0,
               "camera frames x blocks: detections within 3 px of a block's visible-pixel "
               "centroid, matched one to one (nearest first); blocks with fewer than 6 visible "
               "pixels in the depth-tested render are neither hits nor misses"},
    MetricInfo{"detections_fp", "count", Better::Lower, 0, "detections matching no visible block"},
    MetricInfo{"detections_fn", "count", Better::Lower, 0,
               "visible blocks (at least 6 unoccluded pixels) that no detection matched"},
    MetricInfo{"block_loc_err_mean_m", "m", Better::Lower, 6,
               "mean 3D distance between mapped blocks and the true blocks they match (each true "
               "block matched to at most one map entry within 0.25 m, nearest pairs first)"},
    MetricInfo{"blocks_mapped", "count", Better::Higher, 0,
               "true blocks with a matching entry in the robot's block map at the end"},
    MetricInfo{"block_map_false_entries", "count", Better::Lower, 0,
               "block map entries that match no true block"},
    MetricInfo{"plans", "count", Better::Neither, 0, "path plans the robot made"},
    MetricInfo{"plan_failures", "count", Better::Lower, 0,
               "plans without an exact solution within the planner budget"},
    MetricInfo{"path_length_m", "m", Better::Lower, 4,
               "sum over solved plans of the followed (smoothed) path's length"},
    MetricInfo{"path_optimal_m", "m", Better::Neither, 4,
               "sum over solved plans of the exact shortest path (visibility graph in the same "
               "inflated configuration space)"},
    MetricInfo{"path_ratio", "ratio", Better::Lower, 6,
               "mean over solved plans of path length / exact shortest length (>= 1 up to "
               "rounding; below 1 - 1e-6 is counted, never clamped)"},
    MetricInfo{"plans_below_optimal", "count", Better::Lower, 0,
               "solved plans shorter than the exact optimum by a ratio of more than 1e-6: a "
               "flag that the reference or the collision-check resolution is off"},
    MetricInfo{"path_aol_rad_per_m", "rad/m", Better::Lower, 6,
               "mean over solved plans of angle over length: sum of |heading change| at the "
               "path's vertices / its length (Bench-MR)"},
    MetricInfo{"path_cusps", "count", Better::Lower, 0,
               "vertices of solved plans where the heading turns by more than 60 degrees"},
    MetricInfo{"path_min_clearance_m", "m", Better::Higher, 4,
               "smallest distance from a path point to an obstacle cell of the uninflated map, "
               "over solved plans"},
    MetricInfo{"path_mean_clearance_m", "m", Better::Higher, 4,
               "mean over solved plans of the arc-length weighted mean clearance"},
    MetricInfo{"planner_iterations", "count", Better::Lower, 0,
               "planner iterations over all plans (the budget counts these, never seconds)"},
    MetricInfo{"collision_checks", "count", Better::Lower, 0,
               "state validity checks over all plans"},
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
