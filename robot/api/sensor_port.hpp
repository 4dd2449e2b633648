// The boundary through which the robot's software reads its sensors. The simulator implements
// it. As in Webots, a program enables each sensor with the sampling period it wants
// (enable(sensor, period)), may change it per phase, and a disabled sensor is never computed:
// it costs nothing and draws nothing from its noise stream.
#pragma once

#include <stdexcept>

#include "robot/api/arm_io.hpp"
#include "robot/api/camera_image.hpp"
#include "robot/api/readings.hpp"

namespace ab {

enum class Sensor { Encoders, Compass, Lidar, Camera, Gps };

class SensorPort {
 public:
  virtual ~SensorPort() = default;

  // Samples `sensor` every period_s from now on; 0 disables it. No sensor samples faster than it
  // can: the encoders and compass once per control step (a period up to the control step means
  // every step), the lidar and camera at their rates (RobotKnowledge). Reading a disabled
  // encoder or compass is an error; a disabled lidar or camera returns nullptr. Enabling a
  // sensor the robot does not have is an error. A port that always samples (the bare simulator
  // in tests) ignores this.
  virtual void enable(Sensor sensor, double period_s) {
    (void)sensor;
    (void)period_s;
  }
  void disable(Sensor sensor) { enable(sensor, 0.0); }
  // From the next sweep on, the lidar need compute only the returns within range_m (0: its full
  // range): a program whose consumers of a sweep read only near returns says so, and farther
  // ones read +inf (the scan's range_max_m gives the limit). A port may ignore it.
  virtual void limitLidarRange(double range_m) { (void)range_m; }

  // Simulated time now.
  virtual double time_s() const = 0;
  virtual EncoderReading encoders() = 0;
  virtual CompassReading compass() = 0;
  // The newest complete lidar sweep if one has completed since the last call (the lidar runs
  // at its sampling period), else nullptr. The pointer stays valid until the next call.
  virtual const LidarScan* lidar() = 0;
  // The newest head-camera frame if one is due at the camera's period since the last frame, else
  // nullptr (a frame is rendered only when asked for). Valid until the next call.
  virtual const CameraImage* camera() { return nullptr; }
  // The objects a recognising camera saw in the frame camera() last returned (a robot whose
  // camera has a Recognition node; nullptr otherwise). Valid until the next camera() call.
  virtual const std::vector<RecognizedObject>* recognition() { return nullptr; }
  // The arm's joint encoders and gripper. A robot without an arm reads all zeros.
  virtual ArmReading arm() { return {}; }
  // The GPS receiver's newest sample (a robot that carries one: the Webots robots). Reading it
  // while disabled is an error, as for the compass.
  virtual GpsReading gps() { throw std::logic_error("this robot has no GPS"); }
};

}  // namespace ab
