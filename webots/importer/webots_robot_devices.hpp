// The devices a Webots world's robot node carries: its camera, display, lidar, compass and GPS
// as the file gives them (names, resolutions, fields of view, ranges), with Webots' defaults for
// the fields it leaves out and the robot PROTOs' slot defaults (a TiagoSteel's lidarSlot holds a
// Hokuyo URG-04LX-UG01 unless the file says otherwise). Data only: what the episode's sensors and
// a Webots program's device table are built from.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "webots/importer/webots_parser.hpp"

namespace ab {

// Camera (Webots reference manual: fieldOfView 0.7854, width 64, height 64, recognition NULL;
// Recognition: maxRange 100, maxObjects -1).
struct WebotsCamera {
  std::string name = "camera";
  int width_px = 64;
  int height_px = 64;
  double field_of_view_rad = 0.7854;  // horizontal
  bool has_recognition = false;       // the camera's recognition field holds a node
  double recognition_max_range_m = 100.0;
  int recognition_max_objects = -1;  // -1: no limit
  int line = 0;                      // where the node stands in the file
};

// Display (width 64, height 64).
struct WebotsDisplay {
  std::string name = "display";
  int width_px = 64;
  int height_px = 64;
  int line = 0;
};

// Lidar, or one of the Hokuyo PROTOs with the numbers their PROTO files give the Lidar inside
// (HokuyoUrg04lxug01: 667 rays over 4.18879 rad, one layer, 0.2 .. 5.6 m).
struct WebotsLidar {
  std::string name = "lidar";
  std::string type = "Lidar";  // the node's type: "Lidar", "HokuyoUrg04lxug01", ...
  int horizontal_resolution = 512;
  double field_of_view_rad = 1.5708;
  double vertical_field_of_view_rad = 0.2;
  int number_of_layers = 4;  // as the file gives it; the simulated lidar scans one plane
  double min_range_m = 0.01;
  double max_range_m = 1.0;
  double noise = 0.0;            // Webots' noise field: standard deviation / max_range_m
  bool from_proto_slot = false;  // not in the file: the robot PROTO's default lidarSlot
  int line = 0;
};

// A device known by its type and name only (Compass, GPS, and those listed in `others`).
struct WebotsNamedDevice {
  std::string type;  // "Compass", "GPS", "Accelerometer", ...
  std::string name;  // the name field, or Webots' default ("compass", "gps", ...)
  int line = 0;
};

struct WebotsRobotDevices {
  std::optional<WebotsCamera> camera;    // the first Camera found
  std::optional<WebotsDisplay> display;  // the first Display
  std::optional<WebotsLidar> lidar;      // the first Lidar or Hokuyo PROTO
  std::optional<WebotsNamedDevice> compass;
  std::optional<WebotsNamedDevice> gps;
  // Every other device node (motors, position sensors, accelerometers, a second camera ...), in
  // file order: aislebench does not model them from the file.
  std::vector<WebotsNamedDevice> others;
};

// What aislebench can simulate; a robot's first camera, display or lidar outside these is an
// InputError naming the .wbt line (the limits of robot.sensors.camera.* and lidar.*).
inline constexpr int kMinCameraSide_px = 8;
inline constexpr int kMaxCameraSide_px = 4096;
inline constexpr double kMaxCameraFov_rad = 3.0;
inline constexpr int kMaxDisplaySide_px = 4096;
inline constexpr int kMaxLidarRays = 100000;
inline constexpr long long kMaxLidarPoints = 10'000'000;  // rays x layers

// Collects the devices of `robot` (a robot node of the parsed world): every node in its fields
// (cameraSlot, lidarSlot, children, endPoint, device, ...) through any nesting, DEF/USE copies
// counted once, nested robots skipped. Throws InputError(source, line, Type.field, ...) on a bad
// value in the first camera, display or lidar.
WebotsRobotDevices readRobotDevices(const WbtNode& robot, const std::string& source);

// Webots' default name of a robot node of this type ("robot" for Robot, "TIAGo Steel" for
// TiagoSteel ...), or "" for a PROTO it does not know.
std::string defaultRobotName(const std::string& type);

}  // namespace ab
