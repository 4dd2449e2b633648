// A test controller in C++ against Webots' classes (webots::Robot, Motor, ...), for
// tests/webots_controller_cpp_test.cpp: it drives a wheel and an arm joint, reads an encoder,
// the lidar and the GPS, and prints what it read, one "key value" a line.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <webots/Robot.hpp>
#include <webots/Supervisor.hpp>

using namespace webots;

int main(int argc, char **argv) {
  const char *mode = argc > 1 ? argv[1] : "drive";
  if (std::strcmp(mode, "supervisor") == 0) {
    Supervisor supervisor;
    return 0;
  }
  Robot *robot = new Robot();
  if (std::strcmp(mode, "twice") == 0) {
    Robot second;  // Webots refuses a second Robot: the process ends here
    std::printf("second created\n");
    return 0;
  }
  const int step = static_cast<int>(robot->getBasicTimeStep());
  Motor *wheel = robot->getMotor("wheel_right_joint");
  Motor *arm = robot->getMotor("arm_2_joint");
  PositionSensor *encoder = wheel->getPositionSensor();
  encoder->enable(step);
  Lidar *lidar = robot->getLidar("Hokuyo URG-04LX-UG01");
  lidar->enable(step);
  GPS *gps = robot->getGPS("gps");
  gps->enable(step);
  robot->getKeyboard()->enable(step);
  wheel->setPosition(INFINITY);
  wheel->setVelocity(2.5);
  arm->setPosition(0.5);
  arm->setVelocity(arm->getMaxVelocity() / 2);
  int steps = 0;
  while (robot->step(step) != -1) {
    ++steps;
    std::printf("encoder %.4f\n", encoder->getValue());
  }
  std::printf("steps %d\n", steps);
  std::printf("sensor_motor %s\n", encoder->getMotor()->getName().c_str());
  std::printf("same %d\n", encoder->getMotor() == wheel);
  std::printf("range %.4f\n", lidar->getRangeImage()[1]);
  std::printf("gps %.3f\n", gps->getValues()[0]);
  std::printf("key %d\n", robot->getKeyboard()->getKey());
  delete robot;
  return 0;
}
