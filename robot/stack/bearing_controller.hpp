// The reference project's controller: turn on the spot until the bearing error is below the
// tolerance, then drive with equal wheel speeds, re-computing the bearing every step and turning
// again when it grows past the tolerance; optionally with the reference project's wheel-speed
// matching fix.
#pragma once

#include "robot/stack/controller.hpp"

namespace ab {

class BearingController final : public Controller {
 public:
  explicit BearingController(const ControlParams& params) : params_(params) {}
  WheelCommand step(const ControlInput& in) override;
  void beginSegment() override { driving_ = false; }

 private:
  ControlParams params_;
  bool driving_ = false;
};

}  // namespace ab
