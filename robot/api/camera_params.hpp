// The head camera as the robot knows it (robot.sensors.camera.*): intrinsics, rate, pose of the
// head. Part of RobotKnowledge; the simulator's image noise is CameraSim (robot_params.hpp).
#pragma once

namespace ab {

struct CameraParams {
  bool enabled = false;  // off: no frames are rendered (the reference project's waypoint runs)
  int width_px = 240;    // the reference world's camera
  int height_px = 135;
  double hfov_rad = 2.0;
  // Frames per simulated second (the stack reads none while the arm works). A frame costs
  // ~0.35 ms (render ~0.3 ms, most of it llvmpipe's rasteriser, + detection), so at 2 Hz the
  // camera is about a third of an autonomous episode's CPU; 1 Hz measured 9.6 blocks against
  // 9.82 over 50 seeds, with one episode collecting 4.
  double rate_hz = 2.0;
  double head_pan_rad = 0.0;  // head_1_joint
  // head_2_joint (negative looks down). -0.35 rad: the camera (1.42 m up at full lift) then looks
  // 20 degrees down, so its ±41 degree vertical view holds both shelf boards (blocks at 0.575 and
  // 1.075 m) from about 1 m to the far end of an aisle.
  double head_tilt_rad = -0.35;
  double torso_lift_m = 0.35;  // the reference project lifted the torso fully
};

}  // namespace ab
