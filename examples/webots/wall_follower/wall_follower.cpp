// A Webots controller in C++ for the TIAGo in the grocery store, written against Webots' C++ API
// (webots::Robot, webots::Motor, webots::Lidar): it follows the shelves on its right along an
// aisle with the Hokuyo lidar, keeping 0.9 m from them, slowing for what is ahead and turning
// away when it is blocked. It reports no pose (its row's drift columns stay empty) and runs
// until the episode ends. The same file builds and runs in Webots.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <webots/Lidar.hpp>
#include <webots/Motor.hpp>
#include <webots/Robot.hpp>

int main() {
  webots::Robot robot;
  const int timestep = static_cast<int>(robot.getBasicTimeStep());
  webots::Motor* left = robot.getMotor("wheel_left_joint");
  webots::Motor* right = robot.getMotor("wheel_right_joint");
  left->setPosition(INFINITY);
  right->setPosition(INFINITY);
  webots::Lidar* lidar = robot.getLidar("Hokuyo URG-04LX-UG01");
  lidar->enable(timestep);
  const int n = lidar->getHorizontalResolution();
  const double fov = lidar->getFov();
  std::cout << "wall follower: " << n << " beams over " << fov << " rad" << std::endl;

  // The range of the nearest return within +-10 degrees of `angle` (0 ahead, positive left:
  // Webots orders the range image from left to right).
  auto nearest = [&](const float* ranges, double angle) {
    double best = INFINITY;
    for (int i = 0; i < n; ++i) {
      const double a = fov / 2 - fov * i / (n - 1);
      if (std::fabs(a - angle) < 0.17) best = std::min(best, static_cast<double>(ranges[i]));
    }
    return best;
  };
  while (robot.step(timestep) != -1) {
    const float* ranges = lidar->getRangeImage();
    if (!ranges || std::isnan(ranges[0])) continue;
    const double ahead = nearest(ranges, 0.0);
    const double side = nearest(ranges, -M_PI / 2);
    double speed = std::clamp((ahead - 0.5) * 4.0, 0.0, 5.0);
    double turn = std::isinf(side) ? -1.0 : std::clamp((0.9 - side) * 3.0, -1.5, 1.5);
    if (ahead < 0.8) turn = 2.0;  // blocked: turn left on the spot
    left->setVelocity(speed - turn);
    right->setVelocity(speed + turn);
  }
  return 0;
}
