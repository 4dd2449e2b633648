// The plain data a Python component reads and writes: poses, wheel commands, the controller's
// input and settings, sensor readings (lidar ranges and camera pixels as numpy views), the
// sensor port and command sink a program is stepped with, plan queries and blobs.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "robot/api/block_detector.hpp"
#include "robot/api/controller.hpp"
#include "robot/api/planner.hpp"
#include "robot/api/robot_program.hpp"
#include "robot/stack/control_params.hpp"  // the control section a Python controller is handed
#include "python/src/bindings.hpp"
#include "python/src/numpy_views.hpp"

namespace py = pybind11;

namespace ab::python {
namespace {

void bindGeometry(py::module_& m) {
  py::class_<Pose2>(m, "Pose2")
      .def(py::init([](double x, double y, double yaw) {
             return Pose2{x, y, yaw};
           }),
           py::arg("x_m") = 0.0, py::arg("y_m") = 0.0, py::arg("yaw_rad") = 0.0)
      .def_readwrite("x_m", &Pose2::x_m)
      .def_readwrite("y_m", &Pose2::y_m)
      .def_readwrite("yaw_rad", &Pose2::yaw_rad)
      .def("__repr__", [](const Pose2& p) {
        return "Pose2(" + std::to_string(p.x_m) + ", " + std::to_string(p.y_m) + ", " +
               std::to_string(p.yaw_rad) + ")";
      });
  py::class_<Point2>(m, "Point2")
      .def(py::init([](double x, double y) {
             return Point2{x, y};
           }),
           py::arg("x_m") = 0.0, py::arg("y_m") = 0.0)
      .def_readwrite("x_m", &Point2::x_m)
      .def_readwrite("y_m", &Point2::y_m);
  m.def("wrap_angle", &wrapAngle, py::arg("a_rad"), "Wraps an angle to (-pi, pi]");
}

void bindControl(py::module_& m) {
  py::class_<WheelSpeeds>(m, "WheelSpeeds")
      .def(py::init([](double l, double r) {
             return WheelSpeeds{l, r};
           }),
           py::arg("left_rad_s") = 0.0, py::arg("right_rad_s") = 0.0)
      .def_readwrite("left_rad_s", &WheelSpeeds::left_rad_s)
      .def_readwrite("right_rad_s", &WheelSpeeds::right_rad_s);
  py::class_<WheelCommand>(m, "WheelCommand")
      .def(py::init([](double l, double r) {
             return WheelCommand{l, r};
           }),
           py::arg("left_rad_s") = 0.0, py::arg("right_rad_s") = 0.0)
      .def_readwrite("left_rad_s", &WheelCommand::left_rad_s)
      .def_readwrite("right_rad_s", &WheelCommand::right_rad_s);
  py::class_<ControlInput>(m, "ControlInput")
      .def(py::init<>())
      .def_readwrite("pose", &ControlInput::pose)
      .def_readwrite("segment_start", &ControlInput::segment_start)
      .def_readwrite("target", &ControlInput::target)
      .def_readwrite("stop_at_target", &ControlInput::stop_at_target)
      .def_readwrite("measured", &ControlInput::measured)
      .def_readwrite("dt_s", &ControlInput::dt_s);
  py::class_<ControlParams>(m, "ControlParams")
      .def_readonly("controller", &ControlParams::controller)
      .def_readonly("velocity_matching", &ControlParams::velocity_matching)
      .def_readonly("matching_tolerance_rad_s", &ControlParams::matching_tolerance_rad_s)
      .def_readonly("matching_offset_rad_s", &ControlParams::matching_offset_rad_s)
      .def_readonly("drive_speed_rad_s", &ControlParams::drive_speed_rad_s)
      .def_readonly("turn_speed_rad_s", &ControlParams::turn_speed_rad_s)
      .def_readonly("bearing_tolerance_rad", &ControlParams::bearing_tolerance_rad)
      .def_readonly("bearing_retry_rad", &ControlParams::bearing_retry_rad)
      .def_readonly("goal_tolerance_m", &ControlParams::goal_tolerance_m)
      .def_readonly("lookahead_m", &ControlParams::lookahead_m)
      .def_readonly("heading_kp", &ControlParams::heading_kp)
      .def_readonly("max_accel_m_s2", &ControlParams::max_accel_m_s2);
  py::class_<OdometryParams>(m, "OdometryParams")
      .def_readonly("wheel_radius_m", &OdometryParams::wheel_radius_m)
      .def_readonly("track_m", &OdometryParams::track_m)
      .def_readonly("left_gain", &OdometryParams::left_gain)
      .def_readonly("right_gain", &OdometryParams::right_gain);
}

void bindReadings(py::module_& m) {
  py::class_<EncoderReading>(m, "EncoderReading")
      .def_readonly("t_s", &EncoderReading::t_s)
      .def_readonly("left_rad", &EncoderReading::left_rad)
      .def_readonly("right_rad", &EncoderReading::right_rad);
  py::class_<CompassReading>(m, "CompassReading")
      .def_readonly("t_s", &CompassReading::t_s)
      .def_readonly("yaw_rad", &CompassReading::yaw_rad);
  py::class_<LidarScan>(m, "LidarScan")
      .def_readonly("t_s", &LidarScan::t_s)
      .def_readonly("angle_min_rad", &LidarScan::angle_min_rad)
      .def_readonly("angle_increment_rad", &LidarScan::angle_increment_rad)
      .def_readonly("range_min_m", &LidarScan::range_min_m)
      .def_readonly("range_max_m", &LidarScan::range_max_m)
      .def_readonly("mount_x_m", &LidarScan::mount_x_m)
      .def_readonly("mount_y_m", &LidarScan::mount_y_m)
      .def_property_readonly("ranges_m", [](py::object self) {
        return viewOf(self.cast<const LidarScan&>().ranges_m, self);
      });
  py::class_<CameraImage>(m, "CameraImage")
      .def_readonly("t_s", &CameraImage::t_s)
      .def_readonly("head_pan_rad", &CameraImage::head_pan_rad)
      .def_readonly("head_tilt_rad", &CameraImage::head_tilt_rad)
      .def_readonly("width_px", &CameraImage::width_px)
      .def_readonly("height_px", &CameraImage::height_px)
      .def_property_readonly("rgb", [](py::object self) {
        const CameraImage& c = self.cast<const CameraImage&>();
        return imageViewOf(c.rgb, c.height_px, c.width_px, self);
      });
  py::class_<ArmReading>(m, "ArmReading")
      .def_readonly("t_s", &ArmReading::t_s)
      .def_readonly("joints", &ArmReading::joints);
}

void bindProgramIo(py::module_& m) {
  py::enum_<Sensor>(m, "Sensor")
      .value("ENCODERS", Sensor::Encoders)
      .value("COMPASS", Sensor::Compass)
      .value("LIDAR", Sensor::Lidar)
      .value("CAMERA", Sensor::Camera);
  // The readings a port returns by pointer are handed out as references: valid for this step.
  py::class_<SensorPort>(m, "SensorPort")
      .def("enable", &SensorPort::enable, py::arg("sensor"), py::arg("period_s"))
      .def("disable", &SensorPort::disable, py::arg("sensor"))
      .def("limit_lidar_range", &SensorPort::limitLidarRange, py::arg("range_m"))
      .def("time_s", &SensorPort::time_s)
      .def("encoders", &SensorPort::encoders)
      .def("compass", &SensorPort::compass)
      .def("lidar", &SensorPort::lidar, py::return_value_policy::reference)
      .def("camera", &SensorPort::camera, py::return_value_policy::reference)
      .def("arm", &SensorPort::arm);
  py::class_<CommandSink>(m, "CommandSink")
      .def("set_wheels", &CommandSink::setWheels, py::arg("wheels"))
      .def(
          "set_wheels",
          [](CommandSink& s, double l, double r) {
            s.setWheels(WheelCommand{l, r});
          },
          py::arg("left_rad_s"), py::arg("right_rad_s"))
      .def(
          "set_head",
          [](CommandSink& s, double pan, double tilt) {
            s.setHead(HeadCommand{pan, tilt});
          },
          py::arg("pan_rad"), py::arg("tilt_rad"))
      .def(
          "set_arm",
          [](CommandSink& s, const ArmJointArray& joints, double finger_m) {
            ArmCommand arm;
            arm.joints = joints;
            arm.finger_m = finger_m;
            s.setArm(arm);
          },
          py::arg("joints"), py::arg("finger_m"))
      .def("log", &CommandSink::log, py::arg("event"));
  py::class_<RunStart>(m, "RunStart")
      .def_readonly("index", &RunStart::index)
      .def_readonly("count", &RunStart::count);
}

void bindPlanning(py::module_& m) {
  py::class_<PlanQuery>(m, "PlanQuery")
      .def_readonly("start_m", &PlanQuery::start_m)
      .def_readonly("goal_m", &PlanQuery::goal_m)
      .def_readonly("seed", &PlanQuery::seed)
      .def_readonly("collect_graph", &PlanQuery::collect_graph);
  py::class_<PlanAttempt>(m, "PlanAttempt")
      .def(py::init<>())
      .def_readwrite("solved", &PlanAttempt::solved)
      .def_readwrite("status", &PlanAttempt::status)
      .def_readwrite("status_code", &PlanAttempt::status_code)
      .def_readwrite("path_m", &PlanAttempt::path_m)
      .def_readwrite("iterations", &PlanAttempt::iterations)
      .def_readwrite("collision_checks", &PlanAttempt::collision_checks);
  py::class_<PixelBox>(m, "PixelBox")
      .def(py::init([](int x, int y, int w, int h) {
             return PixelBox{x, y, w, h};
           }),
           py::arg("x"), py::arg("y"), py::arg("width"), py::arg("height"))
      .def_readwrite("x", &PixelBox::x)
      .def_readwrite("y", &PixelBox::y)
      .def_readwrite("width", &PixelBox::width)
      .def_readwrite("height", &PixelBox::height);
  py::class_<Blob>(m, "Blob")
      .def(py::init([](double u, double v, int pixels, PixelBox box) {
             return Blob{u, v, pixels, box};
           }),
           py::arg("u_px"), py::arg("v_px"), py::arg("pixels"), py::arg("box"))
      .def_readwrite("u_px", &Blob::u_px)
      .def_readwrite("v_px", &Blob::v_px)
      .def_readwrite("pixels", &Blob::pixels)
      .def_readwrite("box", &Blob::box);
}

}  // namespace

void bindTypes(py::module_& m) {
  bindGeometry(m);
  bindControl(m);
  bindReadings(m);
  bindProgramIo(m);
  bindPlanning(m);
}

}  // namespace ab::python
