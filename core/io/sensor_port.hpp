// The boundary through which the robot's software reads its sensors. The simulator implements
// it; a reading is computed only when the stack asks for it, so unused sensors cost nothing.
#pragma once

#include "core/io/arm_io.hpp"
#include "core/io/camera_image.hpp"
#include "core/io/readings.hpp"

namespace ab {

class SensorPort {
 public:
  virtual ~SensorPort() = default;
  // Simulated time now.
  virtual double time_s() const = 0;
  virtual EncoderReading encoders() = 0;
  virtual CompassReading compass() = 0;
  // The newest complete lidar sweep if one has completed since the last call (the lidar runs
  // at its own rate), else nullptr. The pointer stays valid until the next call.
  virtual const LidarScan* lidar() = 0;
  // The newest head-camera frame if one is due at the camera's rate since the last frame, else
  // nullptr (a frame is rendered only when asked for). Valid until the next call.
  virtual const CameraImage* camera() { return nullptr; }
  // The arm's joint encoders and gripper. A robot without an arm reads all zeros.
  virtual ArmReading arm() { return {}; }
};

}  // namespace ab
