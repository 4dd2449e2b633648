// The lidar safety layer between the autonomous mission and the wheels. It checks the whole
// round footprint against the lidar returns (the newest sweep's and a short memory of earlier
// ones, kept in the odometry frame so that they stay put while the base moves between sweeps)
// along the motion the commanded and the measured wheel speeds make: driving towards a return
// it caps the speed so that the gap beyond a margin would take reaction_s to cover; inside the
// margin it stops, backs off a short way (only as far as the way behind is clear) and asks the
// mission to plan again from there; a wheel's lag that makes the base travel while it turns on
// the spot is braked. It reads only lidar sweeps, the measured wheel speeds and odometry.
#pragma once

#include <string>
#include <vector>

#include "robot/api/commands.hpp"
#include "robot/api/readings.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/stack/control_params.hpp"
#include "robot/stack/safety_sweep.hpp"

namespace ab {

// The distance the footprint disc (radius_m, centred on the base origin) can move straight
// ahead before it touches a return of `scan` whose bearing from the base lies within
// ±half_angle_rad; +infinity when none lies in the way.
double frontGap_m(const LidarScan& scan, double radius_m, double half_angle_rad);

class SafetyLayer {
 public:
  SafetyLayer(const SafetyParams& params, double footprint_radius_m, double wheel_radius_m,
              double track_m);

  // One control step: the mission's wanted command, the newest sweep (nullptr when none came
  // this step), the measured wheel speeds and the odometry pose in; the command to apply out.
  // Appends an event when it stops the base.
  WheelCommand filter(const WheelCommand& wanted, const LidarScan* scan,
                      const WheelSpeeds& measured, const Pose2& odom_pose, double dt_s,
                      std::string* event);
  // True once per finished back-off: the mission should plan again from where the base is.
  bool takeReplan();
  bool active() const { return phase_ != Phase::Clear; }
  int stops() const { return stops_; }
  // The lidar range (m) the layer reads returns within, for a lidar mounted at (mount_x_m,
  // mount_y_m) on the base: every return its memory can keep lies nearer (with a few
  // centimetres to spare for range noise), so a sweep limited to it serves the layer as a full
  // one does.
  double neededRange_m(double mount_x_m, double mount_y_m) const;
  // The free travel (m) the last step found along the motion checked, forward or backward.
  double lastGap_m() const { return gap_m_; }

 private:
  enum class Phase { Clear, Backing, Settling };
  // Forward speed (m/s) and curvature (1/m, 0 when not travelling) of a pair of wheel speeds.
  void motion(double left_rad_s, double right_rad_s, double* v_m_s, double* k_1_m) const;
  // The least free travel in `direction` along the arcs of the wanted and measured motions that
  // go that way (+infinity when neither does).
  double gapAlong(double direction, double v_wanted, double k_wanted, double v_measured,
                  double k_measured) const;
  // Both wheels commanded against the measured travel in `direction` (+1 forward), times
  // brake_gain: the faster wheel cancels the lagging one's travel, the turn is left to coast.
  WheelCommand brake(const WheelSpeeds& measured, double direction) const;
  void startStop(double gap_m, double v_m_s, std::string* event);

  SafetyParams params_;
  double radius_m_;
  double wheel_radius_m_;
  double track_m_;
  ReturnMemory memory_;
  std::vector<Point2d> points_;  // the memory in the current base frame (scratch)
  Phase phase_ = Phase::Clear;
  double gap_m_ = 1e300;
  double backed_m_ = 0.0;
  double phase_s_ = 0.0;
  double brake_direction_ = 1.0;  // the travel a stop brakes: forward, or back once reversing
  bool replan_ = false;
  int stops_ = 0;
};

}  // namespace ab
