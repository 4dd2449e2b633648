// The Webots importer's robot devices (webots_robot_devices.hpp): the reference world's
// TiagoSteel with its cameraSlot and lidarSlot, Webots' defaults for fields left out, the TIAGo
// PROTO's default lidar, a generic Robot's nested devices, bad values, and the scenario YAML that
// carries the camera's and lidar's numbers into the episode.
#include <gtest/gtest.h>

#include <string>

#include "robot/api/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "webots/importer/webots_import.hpp"
#include "webots/importer/webots_yaml.hpp"

namespace ab {
namespace {

WebotsImport import(const std::string& body) {
  return importWebotsWorld("#VRML_SIM R2023a utf8\nFloor { size 30 16.1 }\n" + body, "d.wbt");
}

// The reference world's robot as its world file gives it: the camera (fieldOfView 2, 240 x 135,
// Recognition) and the display in cameraSlot; the basket, a Compass, a GPS and the Hokuyo in
// lidarSlot.
const char* kReferenceTiago =
    "TiagoSteel {\n"
    "  translation -5 0 0.095\n"
    "  controller \"grocery_shopper\"\n"
    "  cameraSlot [\n"
    "    Camera {\n"
    "      translation 0.05 0 0\n"
    "      fieldOfView 2\n"
    "      width 240\n"
    "      height 135\n"
    "      recognition Recognition {\n"
    "      }\n"
    "    }\n"
    "    Display {\n"
    "      width 360\n"
    "      height 360\n"
    "    }\n"
    "  ]\n"
    "  lidarSlot [\n"
    "    Solid {\n"
    "      translation -0.3 0 0.2\n"
    "      children [ Shape { geometry Box { size 0.6 0.4 0.2 } } ]\n"
    "      name \"plastic crate\"\n"
    "      boundingObject Box { size 0.6 0.4 0.2 }\n"
    "      physics Physics { mass 0.1 }\n"
    "    }\n"
    "    Compass {\n"
    "    }\n"
    "    GPS {\n"
    "    }\n"
    "    HokuyoUrg04lxug01 {\n"
    "    }\n"
    "  ]\n"
    "}\n";

TEST(WebotsDevices, TheReferenceTiagoCarriesItsSlotsDevices) {
  const WebotsImport in = import(kReferenceTiago);
  const WebotsRobotDevices& d = in.robot_devices;
  EXPECT_EQ(in.robot_name, "TIAGo Steel");  // the PROTO's default name
  ASSERT_TRUE(d.camera);
  EXPECT_EQ(d.camera->name, "camera");
  EXPECT_EQ(d.camera->width_px, 240);
  EXPECT_EQ(d.camera->height_px, 135);
  EXPECT_EQ(d.camera->field_of_view_rad, 2.0);
  EXPECT_TRUE(d.camera->has_recognition);
  EXPECT_EQ(d.camera->recognition_max_range_m, 100.0);  // Recognition's default
  EXPECT_EQ(d.camera->recognition_max_objects, -1);
  EXPECT_EQ(d.camera->line, 7);
  ASSERT_TRUE(d.display);
  EXPECT_EQ(d.display->name, "display");
  EXPECT_EQ(d.display->width_px, 360);
  EXPECT_EQ(d.display->height_px, 360);
  ASSERT_TRUE(d.lidar);
  EXPECT_EQ(d.lidar->name, "Hokuyo URG-04LX-UG01");
  EXPECT_EQ(d.lidar->type, "HokuyoUrg04lxug01");
  EXPECT_EQ(d.lidar->horizontal_resolution, 667);
  EXPECT_EQ(d.lidar->number_of_layers, 1);
  EXPECT_NEAR(d.lidar->field_of_view_rad, 4.18879, 1e-12);  // 240 degrees
  EXPECT_EQ(d.lidar->min_range_m, 0.2);
  EXPECT_EQ(d.lidar->max_range_m, 5.6);
  EXPECT_FALSE(d.lidar->from_proto_slot);
  ASSERT_TRUE(d.compass);
  EXPECT_EQ(d.compass->name, "compass");
  ASSERT_TRUE(d.gps);
  EXPECT_EQ(d.gps->name, "gps");
  EXPECT_TRUE(d.others.empty());
  // The basket on the robot is no store object.
  EXPECT_TRUE(in.world.items.empty());
}

TEST(WebotsDevices, TheScenarioCarriesTheCameraAndLidarNumbers) {
  const std::string world = std::string(kReferenceTiago);
  // The same robot with a camera and a lidar of other sizes than the built-in store's.
  std::string other = world;
  other.replace(other.find("width 240"), 9, "width 320");
  other.replace(other.find("HokuyoUrg04lxug01 {\n    }"), 25,
                "Lidar { name \"front lidar\" horizontalResolution 181 fieldOfView 3.14159 "
                "numberOfLayers 1 minRange 0.05 maxRange 8 }");
  const WebotsImport in = import(other);
  const std::string yaml = webotsScenarioYaml(in, "t", "d.wbt");
  const Scenario s = loadScenarioText(yaml, "t.yaml").configs[0];
  EXPECT_TRUE(s.robot.camera.enabled);
  EXPECT_EQ(s.robot.camera.width_px, 320);
  EXPECT_EQ(s.robot.camera.height_px, 135);
  EXPECT_EQ(s.robot.camera.hfov_rad, 2.0);
  EXPECT_TRUE(s.robot.lidar.enabled);
  EXPECT_EQ(s.robot.lidar.rays, 181);
  EXPECT_EQ(s.robot.lidar.fov_rad, 3.14159);
  EXPECT_EQ(s.robot.lidar.range_min_m, 0.05);
  EXPECT_EQ(s.robot.lidar.range_max_m, 8.0);
  // A half turn of view: the body mask keeps every ray.
  EXPECT_EQ(s.robot.lidar.mask_first, 0);
  EXPECT_EQ(s.robot.lidar.mask_last, 180);
  // What the file does not give stays the built-in store's (the maps merge key by key).
  EXPECT_EQ(s.robot.lidar.noise_std_m, 0.01);
  EXPECT_EQ(s.robot.lidar.mount_x_m, 0.202);
  EXPECT_NE(yaml.find("Lidar \"front lidar\""), std::string::npos) << yaml;

  // The reference robot: its Hokuyo keeps the reference project's [83:-83] front rays.
  const Scenario r =
      loadScenarioText(webotsScenarioYaml(import(world), "r", "d.wbt"), "r.yaml").configs[0];
  EXPECT_EQ(r.robot.lidar.rays, 667);
  EXPECT_EQ(r.robot.lidar.range_min_m, 0.2);
  EXPECT_EQ(r.robot.lidar.mask_first, 83);
  EXPECT_EQ(r.robot.lidar.mask_last, 583);
  EXPECT_EQ(r.robot.camera.width_px, 240);
}

TEST(WebotsDevices, FieldsLeftOutTakeWebotsDefaults) {
  const WebotsImport in =
      import("Robot {\n  children [\n    Camera { }\n    Display { }\n    Lidar { }\n  ]\n}\n");
  const WebotsRobotDevices& d = in.robot_devices;
  EXPECT_EQ(in.robot_name, "robot");
  ASSERT_TRUE(d.camera);
  EXPECT_EQ(d.camera->width_px, 64);
  EXPECT_EQ(d.camera->height_px, 64);
  EXPECT_EQ(d.camera->field_of_view_rad, 0.7854);
  EXPECT_FALSE(d.camera->has_recognition);
  ASSERT_TRUE(d.display);
  EXPECT_EQ(d.display->width_px, 64);
  EXPECT_EQ(d.display->height_px, 64);
  ASSERT_TRUE(d.lidar);
  EXPECT_EQ(d.lidar->name, "lidar");
  EXPECT_EQ(d.lidar->horizontal_resolution, 512);
  EXPECT_EQ(d.lidar->field_of_view_rad, 1.5708);
  EXPECT_EQ(d.lidar->number_of_layers, 4);
  EXPECT_EQ(d.lidar->min_range_m, 0.01);
  EXPECT_EQ(d.lidar->max_range_m, 1.0);
  EXPECT_FALSE(d.compass);
  EXPECT_FALSE(d.gps);
  // Recognition's own fields, and a Hokuyo PROTO's resolution field.
  const WebotsImport r = import(
      "TiagoSteel { cameraSlot [ Camera { recognition Recognition { maxRange 3.5 maxObjects 8 } "
      "} ] lidarSlot [ HokuyoUrg04lxug01 { name \"laser\" resolution 333 } ] }\n");
  EXPECT_EQ(r.robot_devices.camera->recognition_max_range_m, 3.5);
  EXPECT_EQ(r.robot_devices.camera->recognition_max_objects, 8);
  EXPECT_EQ(r.robot_devices.lidar->name, "laser");
  EXPECT_EQ(r.robot_devices.lidar->horizontal_resolution, 333);
  EXPECT_EQ(r.robot_devices.lidar->max_range_m, 5.6);
}

TEST(WebotsDevices, ARobotWithoutACameraHasNone) {
  // TiagoSteel's cameraSlot is empty by default and its lidarSlot holds the Hokuyo.
  const WebotsImport tiago = import("TiagoSteel { translation -5 0 0.095 name \"shopper\" }\n");
  const WebotsRobotDevices& d = tiago.robot_devices;
  EXPECT_EQ(tiago.robot_name, "shopper");
  EXPECT_FALSE(d.camera);
  EXPECT_FALSE(d.display);
  EXPECT_FALSE(d.compass);
  EXPECT_FALSE(d.gps);
  ASSERT_TRUE(d.lidar);
  EXPECT_TRUE(d.lidar->from_proto_slot);
  EXPECT_EQ(d.lidar->name, "Hokuyo URG-04LX-UG01");
  EXPECT_EQ(d.lidar->horizontal_resolution, 667);
  // An empty lidarSlot given in the file: no lidar at all.
  const WebotsImport bare = import("TiagoSteel { lidarSlot [ ] }\nCamera { }\n");
  EXPECT_FALSE(bare.robot_devices.lidar);
  EXPECT_FALSE(bare.robot_devices.camera);  // a Camera outside the robot is not the robot's
  // The YAML still loads: the built-in store TIAGo's camera and lidar stay, and it says so.
  const std::string yaml = webotsScenarioYaml(bare, "b", "b.wbt");
  const Scenario s = loadScenarioText(yaml, "b.yaml").configs[0];
  EXPECT_TRUE(s.robot.camera.enabled);
  EXPECT_NE(yaml.find("No camera on the robot"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("No lidar on the robot"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("devices: none"), std::string::npos) << yaml;
}

TEST(WebotsDevices, NestedDevicesDefUseAndOthers) {
  // A Robot's devices deep in its tree: a HingeJoint's motor and sensor, a camera on the joint's
  // end point, the same DEF'd GPS used twice (one device), a second camera listed by name.
  const WebotsImport in = import(
      "Robot {\n"
      "  children [\n"
      "    DEF G GPS { name \"gps0\" }\n"
      "    Pose { children [ USE G ] }\n"
      "    HingeJoint {\n"
      "      device [ RotationalMotor { name \"pan\" } PositionSensor { } ]\n"
      "      endPoint Solid { children [ Group { children [\n"
      "        Camera { name \"head\" width 32 height 24 fieldOfView 1 }\n"
      "      ] } ] }\n"
      "    }\n"
      "    Camera { name \"rear\" }\n"
      "    Accelerometer { }\n"
      "  ]\n"
      "  name \"rover\"\n"
      "}\n");
  const WebotsRobotDevices& d = in.robot_devices;
  ASSERT_TRUE(d.gps);
  EXPECT_EQ(d.gps->name, "gps0");
  ASSERT_TRUE(d.camera);
  EXPECT_EQ(d.camera->name, "head");
  EXPECT_EQ(d.camera->width_px, 32);
  EXPECT_EQ(d.camera->line, 10);
  ASSERT_EQ(d.others.size(), 4u);
  EXPECT_EQ(d.others[0].type, "RotationalMotor");
  EXPECT_EQ(d.others[0].name, "pan");
  EXPECT_EQ(d.others[1].name, "position sensor");
  EXPECT_EQ(d.others[2].type, "Camera");
  EXPECT_EQ(d.others[2].name, "rear");
  EXPECT_EQ(d.others[3].name, "accelerometer");
  EXPECT_FALSE(d.lidar);  // a plain Robot has no PROTO slot defaults
}

TEST(WebotsDevices, ValuesTheSimulatorCannotTakeNameTheLine) {
  const auto error = [](const std::string& robot) -> std::string {
    try {
      import(robot);
    } catch (const InputError& e) {
      return std::to_string(e.line()) + " " + e.key();
    }
    return "accepted";
  };
  EXPECT_EQ(error("TiagoSteel { cameraSlot [\nCamera { width 4 } ] }"), "4 Camera.width");
  EXPECT_EQ(error("TiagoSteel { cameraSlot [\nCamera { height 100.5 } ] }"), "4 Camera.height");
  EXPECT_EQ(error("TiagoSteel { cameraSlot [\nCamera { fieldOfView 3.1 } ] }"),
            "4 Camera.fieldOfView");
  EXPECT_EQ(error("Robot { children [\nLidar { minRange 2 maxRange 1 } ] }"), "4 Lidar.maxRange");
  EXPECT_EQ(error("Robot { children [\nLidar { horizontalResolution 0 } ] }"),
            "4 Lidar.horizontalResolution");
  EXPECT_EQ(error("Robot { children [\nDisplay { width 0 } ] }"), "4 Display.width");
  EXPECT_EQ(error("Robot { children [\nHokuyoUrg04lxug01 { resolution -3 } ] }"),
            "4 HokuyoUrg04lxug01.resolution");
  // Only the devices the episode is built from are checked: a second camera may be anything.
  EXPECT_EQ(error("Robot { children [ Camera { } Camera { width 1 } ] }"), "accepted");
}

TEST(WebotsDevices, EveryAcceptedDeviceGivesALoadableScenario) {
  // Values at the edges of what the simulator takes: the importer either refuses the world
  // (naming the line) or writes a scenario the loader accepts with the same numbers.
  struct Camera {
    std::string fields;
    bool ok;
  };
  const Camera cameras[] = {{"width 8 height 4096 fieldOfView 3", true},
                            {"width 4096 height 8 fieldOfView 1e-9", true},
                            {"width 7", false},
                            {"height 4097", false},
                            {"fieldOfView 3.0000001", false},
                            {"fieldOfView 0", false}};
  struct Lidar {
    std::string fields;
    bool ok;
  };
  const Lidar lidars[] = {
      {"horizontalResolution 1 fieldOfView 6.283185307179586 minRange 0 maxRange 1e-9", true},
      {"horizontalResolution 2 fieldOfView 1e-9 minRange 0.1234561 maxRange 0.1234562", true},
      {"horizontalResolution 100000 numberOfLayers 100 fieldOfView 4.18879", true},
      {"horizontalResolution 3 fieldOfView 3.2 minRange 5 maxRange 1e300", true},
      {"horizontalResolution 100001", false},
      {"horizontalResolution 1000 numberOfLayers 10001", false},
      {"fieldOfView 6.3", false},
      {"minRange -1", false},
      {"minRange 2 maxRange 2", false},
  };
  int loaded = 0;
  for (const Camera& c : cameras)
    for (const Lidar& l : lidars) {
      const std::string robot =
          "Robot { children [ Camera { " + c.fields + " } Lidar { " + l.fields + " } ] }\n";
      SCOPED_TRACE(robot);
      if (!(c.ok && l.ok)) {
        EXPECT_THROW(import(robot), InputError);
        continue;
      }
      const WebotsImport in = import(robot);
      const Scenario s =
          loadScenarioText(webotsScenarioYaml(in, "e", "e.wbt"), "e.yaml").configs[0];
      EXPECT_EQ(s.robot.camera.width_px, in.robot_devices.camera->width_px);
      EXPECT_EQ(s.robot.camera.hfov_rad, in.robot_devices.camera->field_of_view_rad);
      EXPECT_EQ(s.robot.lidar.rays, in.robot_devices.lidar->horizontal_resolution);
      EXPECT_EQ(s.robot.lidar.fov_rad, in.robot_devices.lidar->field_of_view_rad);
      EXPECT_EQ(s.robot.lidar.range_min_m, in.robot_devices.lidar->min_range_m);
      EXPECT_EQ(s.robot.lidar.range_max_m, in.robot_devices.lidar->max_range_m);
      EXPECT_LE(s.robot.lidar.mask_first, s.robot.lidar.mask_last);
      EXPECT_LT(s.robot.lidar.mask_last, s.robot.lidar.rays);
      ++loaded;
    }
  EXPECT_EQ(loaded, 8);  // two cameras x four lidars
}

}  // namespace
}  // namespace ab
