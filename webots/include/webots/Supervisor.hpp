// Webots' C++ controller API for aislebench: webots::Supervisor, refused. A robot's software
// may not read the simulator's truth: constructing one ends the episode with that message.
#pragma once

#include <webots/Robot.hpp>

namespace webots {

class Supervisor : public Robot {
 public:
  Supervisor();
};

}  // namespace webots
