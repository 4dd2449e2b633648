// The controller factory; see controller.hpp.
#include "core/stack/controller.hpp"

#include "core/stack/bearing_controller.hpp"
#include "core/stack/pursuit_controller.hpp"

namespace ab {

std::unique_ptr<Controller> makeController(const ControlParams& control,
                                           const OdometryParams& odometry) {
  switch (control.controller) {
    case ControllerKind::Bearing:
      return std::make_unique<BearingController>(control);
    case ControllerKind::PurePursuit:
      return std::make_unique<PursuitController>(control, odometry);
  }
  return std::make_unique<BearingController>(control);
}

}  // namespace ab
