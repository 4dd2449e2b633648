// A test plugin: the built-in bearing controller written again from its description, outside
// the tool, registered as "plugin_bearing" with a gain on the drive speed (1 = the built-in's)
// and, as its own parameters, the control section's constants it drives by (a plugin is not
// handed the built-in stack's settings), their defaults the section's. Given the scenario's
// values, its runs must give the built-in's bytes.
#include <algorithm>
#include <cmath>
#include <memory>

#include "robot/api/plugin_api.hpp"

namespace {

class PluginBearing final : public ab::Controller {
 public:
  explicit PluginBearing(const ab::ControllerContext& k)
      : c_(constants(k.params)), drive_gain_(k.params.get("drive_gain")) {}

  ab::WheelCommand step(const ab::ControlInput& in) override {
    const double bearing = std::atan2(in.target.y_m - in.pose.y_m, in.target.x_m - in.pose.x_m);
    const double error = ab::wrapAngle(bearing - in.pose.yaw_rad);
    if (std::abs(error) < c_.bearing_tolerance_rad) driving_ = true;
    if (std::abs(error) > c_.bearing_retry_rad) driving_ = false;
    if (!driving_) {
      const double s = error > 0.0 ? c_.turn_speed_rad_s : -c_.turn_speed_rad_s;
      return {-s, s};
    }
    const double v = drive_gain_ * c_.drive_speed_rad_s;
    ab::WheelCommand out{v, v};
    if (!c_.velocity_matching) return out;
    // The wheel-speed matching fix as the reference project's code committed it: the faster
    // wheel gets the slower one's absolute measured speed + the offset while it lags by more
    // than the tolerance.
    const double l = in.measured.left_rad_s, r = in.measured.right_rad_s;
    if (l < r - c_.matching_tolerance_rad_s)
      out.right_rad_s = std::abs(l) + c_.matching_offset_rad_s;
    else if (r < l - c_.matching_tolerance_rad_s)
      out.left_rad_s = std::abs(r) + c_.matching_offset_rad_s;
    return out;
  }
  void beginSegment() override { driving_ = false; }

 private:
  struct Constants {
    double bearing_tolerance_rad, bearing_retry_rad, turn_speed_rad_s, drive_speed_rad_s;
    bool velocity_matching;
    double matching_tolerance_rad_s, matching_offset_rad_s;
  };
  static Constants constants(const ab::ComponentParams& p) {
    return {p.get("bearing_tolerance_rad"),    p.get("bearing_retry_rad"),
            p.get("turn_speed_rad_s"),         p.get("drive_speed_rad_s"),
            p.get("velocity_matching") != 0.0, p.get("matching_tolerance_rad_s"),
            p.get("matching_offset_rad_s")};
  }

  Constants c_;
  double drive_gain_;
  bool driving_ = false;
};

}  // namespace

AISLEBENCH_PLUGIN("plugin-bearing 1.0", [](ab::PluginRegistrar& r) {
  r.addController(
      {"plugin_bearing",
       "the bearing controller, rebuilt as a plugin (test)",
       {{"drive_gain", "", 1.0, 0.0, 2.0, "drive speed / drive_speed_rad_s"},
        {"bearing_tolerance_rad", "rad", 0.05, 0.0, 3.2, "drive straight within this"},
        {"bearing_retry_rad", "rad", 0.3, 0.0, 3.2, "while driving, turn again above this"},
        {"turn_speed_rad_s", "rad/s", 2.0, 0.0, 20.0, "wheel speed turning on the spot"},
        {"drive_speed_rad_s", "rad/s", 5.0, 0.0, 20.0, "wheel speed driving straight"},
        {"velocity_matching", "", 0.0, 0.0, 1.0, "the wheel-speed matching fix (1 = on)"},
        {"matching_tolerance_rad_s", "rad/s", 0.1, 0.0, 10.0, "matching: the lag tolerated"},
        {"matching_offset_rad_s", "rad/s", 0.1, 0.0, 10.0, "matching: added to the slow wheel"}},
       [](const ab::ControllerContext& k) { return std::make_unique<PluginBearing>(k); }});
})
