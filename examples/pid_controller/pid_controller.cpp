// An aislebench controller plugin: proportional heading control toward the route's next point,
// registered as "my_pid" with its gain and speed as parameters (control.params.kp, .speed_rad_s).
#include <algorithm>
#include <cmath>
#include <memory>

#include "robot/api/plugin_api.hpp"
struct Pid : ab::Controller {
  explicit Pid(const ab::ControllerContext& k) : kp(k.params.get("kp")), v(k.params.get("speed_rad_s")) {}
  ab::WheelCommand step(const ab::ControlInput& in) override {
    const double dx = in.target.x_m - in.pose.x_m, dy = in.target.y_m - in.pose.y_m;
    const double e = ab::wrapAngle(std::atan2(dy, dx) - in.pose.yaw_rad);  // heading error
    // Turn on the spot when far off; slow down onto a stop (40 rad/s of wheel speed per m left).
    const double s = std::abs(e) > 0.5 ? 0.0 : in.stop_at_target ? std::min(v, 40.0 * std::hypot(dx, dy)) : v;
    return {s - kp * e, s + kp * e};
  }
  double kp, v;
};
AISLEBENCH_PLUGIN("my-pid 1.0", [](ab::PluginRegistrar& r) {
  r.addController({"my_pid", "PID heading control",
                   {{"kp", "rad/s per rad", 2.0, 0.0, 50.0, "heading gain"},
                    {"speed_rad_s", "rad/s", 5.0, 0.0, 10.0, "wheel speed on the route"}},
                   [](const ab::ControllerContext& k) { return std::make_unique<Pid>(k); }});
})
