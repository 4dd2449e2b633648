// Plain data the simulated robot hands to the robot's software: sensor readings.
// The stack sees only these, never the simulator's ground truth.
#pragma once

#include <vector>

namespace ab {

// Cumulative wheel angles as the position sensors report them (quantised, maybe noisy).
struct EncoderReading {
  double t_s = 0.0;
  double left_rad = 0.0;
  double right_rad = 0.0;
};

// Wheel speeds as measured from two successive encoder readings (angle change / time).
struct WheelSpeeds {
  double left_rad_s = 0.0;
  double right_rad_s = 0.0;
};

// Heading from the compass, in the world frame (yaw 0 = +x), maybe noisy.
struct CompassReading {
  double t_s = 0.0;
  double yaw_rad = 0.0;
};

// Position from a GPS receiver in the world frame (Webots' GPS node with its default accuracy 0:
// exact), and its speed over ground.
struct GpsReading {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double speed_m_s = 0.0;
};

// One object a camera's recognition reports (Webots' Recognition node, which reads the objects
// in the camera's view from the simulator as Webots' does): the target blocks in the frame.
struct RecognizedObject {
  int id = 0;                        // stable per object within an episode
  double position_m[3] = {0, 0, 0};  // centre in the camera frame: x forward, y left, z up
  double size_m[2] = {0, 0};         // width, height
  double u_px = 0.0;                 // centre on the image (pixel centres at +0.5)
  double v_px = 0.0;
  int width_px = 0;  // its extent on the image
  int height_px = 0;
  double color[3] = {0, 0, 0};  // its recognition colour (RGB 0..1)
  const char* model = "";       // what it is, e.g. "target block"
};

// One lidar sweep. Ray i points at angle_min_rad + i * angle_increment_rad in the robot frame
// (counter-clockwise from the robot's forward axis); a ray that hits nothing within range, or
// is masked as seeing the robot's own body, reads +infinity.
struct LidarScan {
  double t_s = 0.0;
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  double mount_x_m = 0.0;  // sensor origin in the base frame
  double mount_y_m = 0.0;
  std::vector<double> ranges_m;
};

}  // namespace ab
