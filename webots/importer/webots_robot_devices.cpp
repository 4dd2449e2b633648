// Reading a Webots robot node's devices; see webots_robot_devices.hpp. Defaults are those of
// Webots' reference manual (Camera, Display, Lidar, Recognition nodes) and of the PROTO files
// (the Hokuyo lidars, the TIAGo robots' slots).
#include "webots/importer/webots_robot_devices.hpp"

#include <cmath>
#include <numbers>
#include <set>
#include <string_view>

#include "webots/importer/webots_fields.hpp"

namespace ab {
namespace {

// The lidar PROTOs: their own fields are translation, rotation, name, noise and resolution (the
// Lidar's horizontalResolution); the rest is fixed inside the PROTO.
struct LidarProto {
  std::string_view type, name;
  int resolution;
  double fov_rad, min_range_m, max_range_m;
};
constexpr LidarProto kLidarProtos[] = {
    {"HokuyoUrg04lxug01", "Hokuyo URG-04LX-UG01", 667, 4.18879, 0.2, 5.6},
    {"HokuyoUrg04lx", "Hokuyo URG-04LX", 667, 4.18879, 0.06, 4.096},
    {"HokuyoUtm30lx", "Hokuyo UTM-30LX", 1080, 4.71238, 0.1, 30.0},
};

// Robot PROTOs: their default name, and whether their lidarSlot holds a HokuyoUrg04lxug01 when
// the file leaves the field out (the TIAGo PROTOs of R2022b/R2023; TiagoBase's slot is empty).
struct RobotProto {
  std::string_view type, name;
  bool hokuyo_in_lidar_slot;
};
constexpr RobotProto kRobotProtos[] = {
    {"Robot", "robot", false},         {"TiagoSteel", "TIAGo Steel", true},
    {"Tiago", "TIAGo", true},          {"TiagoTitanium", "TIAGo Titanium", true},
    {"TiagoIron", "TIAGo Iron", true}, {"TiagoBase", "TIAGo Base", false},
};

// Device nodes the struct does not model, with Webots' default names.
struct OtherDevice {
  std::string_view type, name;
};
constexpr OtherDevice kOtherDevices[] = {
    {"Accelerometer", "accelerometer"},
    {"Altimeter", "altimeter"},
    {"Brake", "brake"},
    {"Connector", "connector"},
    {"DistanceSensor", "distance sensor"},
    {"Emitter", "emitter"},
    {"Gyro", "gyro"},
    {"InertialUnit", "inertial unit"},
    {"LED", "led"},
    {"LightSensor", "light sensor"},
    {"LinearMotor", "linear motor"},
    {"Pen", "pen"},
    {"PositionSensor", "position sensor"},
    {"Radar", "radar"},
    {"RangeFinder", "range-finder"},
    {"Receiver", "receiver"},
    {"RotationalMotor", "rotational motor"},
    {"Speaker", "speaker"},
    {"TouchSensor", "touch sensor"},
    {"VacuumGripper", "vacuum gripper"},
};

const LidarProto* findLidarProto(const std::string& type) {
  for (const LidarProto& p : kLidarProtos)
    if (p.type == type) return &p;
  return nullptr;
}

const RobotProto* findRobotProto(const std::string& type) {
  for (const RobotProto& p : kRobotProtos)
    if (p.type == type) return &p;
  return nullptr;
}

// Webots' default `name` of a device node of this type.
std::string defaultDeviceName(const std::string& type) {
  if (type == "Camera") return "camera";
  if (type == "Display") return "display";
  if (type == "Lidar") return "lidar";
  if (type == "Compass") return "compass";
  if (type == "GPS") return "gps";
  if (const LidarProto* p = findLidarProto(type)) return std::string(p->name);
  for (const OtherDevice& d : kOtherDevices)
    if (d.type == type) return std::string(d.name);
  return "";
}

bool isDevice(const std::string& type) { return !defaultDeviceName(type).empty(); }

bool isRobotNode(const std::string& type) {
  return type == "Robot" || type.starts_with("Tiago") || type.starts_with("TIAGo");
}

class DeviceReader : WbtFieldReader {
 public:
  explicit DeviceReader(const std::string& source) : WbtFieldReader(source) {}

  WebotsRobotDevices run(const WbtNode& robot) {
    seen_.insert(&robot);
    walkFields(robot);
    const RobotProto* proto = findRobotProto(robot.type);
    if (proto && proto->hokuyo_in_lidar_slot && !robot.field("lidarSlot")) {
      WebotsLidar l = protoLidar(kLidarProtos[0]);
      l.from_proto_slot = true;
      l.line = robot.line;
      if (out_.lidar)
        out_.others.push_back({l.type, l.name, l.line});
      else
        out_.lidar = l;
    }
    return std::move(out_);
  }

 private:
  void walkFields(const WbtNode& n) {
    for (const WbtField& f : n.fields)
      for (const WbtNode* c : f.value.nodes) walk(*c);
  }

  void walk(const WbtNode& n) {
    // A DEF'd node USEd again is the same device; every node is read once (bounded work).
    if (!seen_.insert(&n).second) return;
    if (isRobotNode(n.type)) return;  // another robot's devices are not this robot's
    device(n);
    walkFields(n);  // devices are Solids: they may hold further devices in their children
  }

  void device(const WbtNode& n) {
    const std::string& t = n.type;
    if (t == "Camera") return add(out_.camera, n, [&] { return camera(n); });
    if (t == "Display") return add(out_.display, n, [&] { return display(n); });
    if (t == "Lidar") return add(out_.lidar, n, [&] { return lidar(n); });
    if (const LidarProto* p = findLidarProto(t)) {
      return add(out_.lidar, n, [&] {
        WebotsLidar l = protoLidar(*p);
        l.name = text(n, "name", l.name);
        l.horizontal_resolution = integer(n, "resolution", p->resolution, 1, kMaxLidarRays);
        l.vertical_field_of_view_rad = l.field_of_view_rad / l.horizontal_resolution;
        l.noise = nonNegative(n, "noise", 0.0);
        l.line = n.line;
        return l;
      });
    }
    if (t == "Compass") return add(out_.compass, n, [&] { return named(n); });
    if (t == "GPS") return add(out_.gps, n, [&] { return named(n); });
    if (isDevice(t)) out_.others.push_back(named(n));
  }

  // The first device of a kind fills its slot; later ones are listed by name only.
  template <class Device, class Read>
  void add(std::optional<Device>& slot, const WbtNode& n, Read read) {
    if (slot)
      out_.others.push_back(named(n));
    else
      slot = read();
  }

  WebotsNamedDevice named(const WbtNode& n) const {
    return {n.type, text(n, "name", defaultDeviceName(n.type)), n.line};
  }

  WebotsCamera camera(const WbtNode& n) const {
    WebotsCamera c;
    c.name = text(n, "name", c.name);
    const std::string sides = "aislebench simulates cameras of " +
                              std::to_string(kMinCameraSide_px) + " to " +
                              std::to_string(kMaxCameraSide_px) + " pixels a side";
    c.width_px = integer(n, "width", c.width_px, kMinCameraSide_px, kMaxCameraSide_px, sides);
    c.height_px = integer(n, "height", c.height_px, kMinCameraSide_px, kMaxCameraSide_px, sides);
    c.field_of_view_rad = numbers(n, "fieldOfView", 1, {c.field_of_view_rad})[0];
    if (!(c.field_of_view_rad > 0.0 && c.field_of_view_rad <= kMaxCameraFov_rad))
      fail(n, "fieldOfView", "must be above 0 and at most 3 rad (the simulated camera's range)");
    if (const WbtNode* r = child(n, "recognition")) {
      c.has_recognition = true;
      c.recognition_max_range_m = nonNegative(*r, "maxRange", c.recognition_max_range_m);
      c.recognition_max_objects = integer(*r, "maxObjects", -1, -1, 1'000'000);
    }
    c.line = n.line;
    return c;
  }

  WebotsDisplay display(const WbtNode& n) const {
    WebotsDisplay d;
    d.name = text(n, "name", d.name);
    d.width_px = integer(n, "width", d.width_px, 1, kMaxDisplaySide_px);
    d.height_px = integer(n, "height", d.height_px, 1, kMaxDisplaySide_px);
    d.line = n.line;
    return d;
  }

  WebotsLidar lidar(const WbtNode& n) const {
    WebotsLidar l;
    l.name = text(n, "name", l.name);
    l.horizontal_resolution =
        integer(n, "horizontalResolution", l.horizontal_resolution, 1, kMaxLidarRays);
    l.field_of_view_rad = numbers(n, "fieldOfView", 1, {l.field_of_view_rad})[0];
    if (!(l.field_of_view_rad > 0.0 && l.field_of_view_rad <= 2.0 * std::numbers::pi))
      fail(n, "fieldOfView", "must be above 0 and at most 2 pi");
    l.vertical_field_of_view_rad = nonNegative(n, "verticalFieldOfView", 0.2);
    l.number_of_layers = integer(n, "numberOfLayers", l.number_of_layers, 1,
                                 static_cast<int>(kMaxLidarPoints / l.horizontal_resolution),
                                 "at most " + std::to_string(kMaxLidarPoints) +
                                     " points (horizontalResolution x numberOfLayers)");
    l.min_range_m = nonNegative(n, "minRange", l.min_range_m);
    l.max_range_m = numbers(n, "maxRange", 1, {l.max_range_m})[0];
    if (!(l.max_range_m > l.min_range_m)) fail(n, "maxRange", "must be above minRange");
    l.noise = nonNegative(n, "noise", 0.0);
    l.line = n.line;
    return l;
  }

  static WebotsLidar protoLidar(const LidarProto& p) {
    WebotsLidar l;
    l.name = std::string(p.name);
    l.type = std::string(p.type);
    l.horizontal_resolution = p.resolution;
    l.field_of_view_rad = p.fov_rad;
    l.vertical_field_of_view_rad = p.fov_rad / p.resolution;  // as the PROTOs compute it
    l.number_of_layers = 1;
    l.min_range_m = p.min_range_m;
    l.max_range_m = p.max_range_m;
    return l;
  }

  // A whole number in [lo, hi] (`why` explains the bounds), or `fallback` when absent.
  int integer(const WbtNode& n, const std::string& field, int fallback, int lo, int hi,
              const std::string& why = "") const {
    const double v = numbers(n, field, 1, {static_cast<double>(fallback)})[0];
    if (v != std::floor(v)) fail(n, field, "must be a whole number");
    if (v < lo || v > hi)
      fail(n, field,
           why.empty() ? "must be in " + std::to_string(lo) + " .. " + std::to_string(hi) : why);
    return static_cast<int>(v);
  }

  double nonNegative(const WbtNode& n, const std::string& field, double fallback) const {
    const double v = numbers(n, field, 1, {fallback})[0];
    if (v < 0.0) fail(n, field, "must not be negative");
    return v;
  }

  WebotsRobotDevices out_;
  std::set<const WbtNode*> seen_;
};

}  // namespace

WebotsRobotDevices readRobotDevices(const WbtNode& robot, const std::string& source) {
  return DeviceReader(source).run(robot);
}

std::string defaultRobotName(const std::string& type) {
  const RobotProto* p = findRobotProto(type);
  return p ? std::string(p->name) : std::string();
}

}  // namespace ab
