// The simulated robot's true physical and sensor parameters (what the world does), as opposed
// to the nominal values the robot's software believes (robot/api/robot_knowledge.hpp).
#pragma once

#include "robot/api/camera_params.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

struct BaseParams {
  double wheel_radius_m = 0.0985;     // nominal (mean) wheel radius
  double track_m = 0.4044;            // nominal wheel separation
  double wheel_diameter_ratio = 1.0;  // true D_R / D_L; mean diameter kept (UMBmark E_d)
  double track_scale = 1.0;           // true track / nominal track (UMBmark E_b)
  double footprint_radius_m = 0.272;  // bumper radius
  double mass_kg = 60.0;              // base + everything that does not sway
  double yaw_inertia_kg_m2 = 2.2;     // about the wheel-axle centre
  double max_wheel_speed_rad_s = 10.1523;
  double max_wheel_accel_rad_s2 = 5.0762;
  double friction_mu = 0.8;                 // wheel/floor Coulomb coefficient
  double slip_stiffness_n_per_m_s = 2.0e4;  // linear creep force per m/s of slip, per wheel
  double normal_force_share = 0.5;          // share of the weight on the two drive wheels
  double com_height_m = 0.15;               // the base's own centre of mass above the floor
  // Normal load per metre a wheel's effective rolling radius shrinks by; 0 = rigid wheels. A
  // heavier-loaded wheel rolls a little less far per radian than its encoder counts.
  double rolling_radius_stiffness_n_per_m = 0.0;
};

// Each wheel's motor: a first-order lag from command to wheel speed, and the share of
// base.max_wheel_accel_rad_s2 it reaches while speeding up (braking reaches the whole limit: a
// gearbox's friction that eats drive torque adds to braking torque). A wheel with k times the lag
// and 1/k of the share follows the other one's speed curve from rest k times slower, at every
// commanded speed.
struct WheelLagParams {
  double tau_left_s = 0.05;
  double tau_right_s = 0.05;
  double accel_share_left = 1.0;
  double accel_share_right = 1.0;
};

// The lifted torso as a planar damped oscillator about the base (fore-aft and lateral).
struct SwayParams {
  bool enabled = true;
  double mass_kg = 15.0;       // swaying mass
  double offset_x_m = -0.054;  // torso attachment in the base frame
  // The swaying mass's centre of mass above the floor with the lift down (the lift raises it):
  // the lever of its roll moment, which moves normal load between the wheels.
  double com_height_m = 0.85;
  double frequency_hz = 1.5;   // undamped natural frequency
  double damping_ratio = 0.08;
  double forcing_std_n = 2.0;  // random forcing, piecewise constant per forcing interval
  double forcing_interval_s = 0.1;
};

struct EncoderParams {
  int ticks_per_rev = 4096;  // quantisation; an injected error source (off with noise)
  double noise_std_rad = 0.0;
};

struct CompassParams {
  double noise_std_rad = 0.002;
};

// Hokuyo URG-04LX-UG01 as the Webots TIAGo carries it.
struct LidarParams {
  bool enabled = true;
  int rays = 667;
  double fov_rad = 4.18879020478639;  // 240°
  double range_min_m = 0.02;
  double range_max_m = 5.6;
  double rate_hz = 10.0;
  double noise_std_m = 0.01;
  double mount_x_m = 0.202;
  double mount_y_m = 0.0;
  bool body_mask = false;  // the reference project's mask: keep rays mask_first..mask_last only
  int mask_first = 83;
  int mask_last = 583;
};

// The simulated head camera: what the robot knows of it plus the image noise it injects.
struct CameraSim : CameraParams {
  double pixel_noise_std = 0.0;  // Gaussian noise per channel, in 0..255 units (seeded)
  double exposure_gain = 1.0;    // multiplies every channel before clamping
};

struct RobotParams {
  Pose2 start;                // true start pose in the world
  // Master switch: false turns off every injected noise source, the sway and the wheels' load-
  // dependent rolling radius (an exact robot on rigid wheels).
  bool noise_enabled = true;
  BaseParams base;
  WheelLagParams wheels;
  SwayParams sway;
  EncoderParams encoders;
  CompassParams compass;
  LidarParams lidar;
  CameraSim camera;

  // Sway is one of the injected error sources (a force the encoders cannot see), so the master
  // noise switch turns it off along with sensor noise and quantisation.
  bool swayActive() const { return noise_enabled && sway.enabled; }
};

}  // namespace ab
