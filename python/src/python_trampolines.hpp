// pybind11 trampolines: the C++ component interfaces with every virtual call forwarded to the
// Python subclass's method (step, begin_segment, begin, finished, plan, detect, ...), the GIL
// taken for the call, and a Python exception turned into a C++ one carrying its last line.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "python/src/python_failure.hpp"
#include "robot/api/block_detector.hpp"
#include "robot/api/controller.hpp"
#include "robot/api/planner.hpp"
#include "robot/api/robot_program.hpp"

namespace ab::python {

// A controller's step may return a WheelCommand or any pair of numbers (left, right).
inline WheelCommand wheelCommandOf(const pybind11::object& result) {
  namespace py = pybind11;
  if (py::isinstance<WheelCommand>(result)) return result.cast<WheelCommand>();
  const auto pair = result.cast<std::pair<double, double>>();
  return {pair.first, pair.second};
}

// Calls the Python override `name` of `self`; `fallback` runs when the subclass has none (a
// method the interface gives a default for); nullptr: the method is required.
template <class R, class Self, class Fallback, class... Args>
R callOverride(const Self* self, const char* name, Fallback&& fallback, Args&&... args) {
  namespace py = pybind11;
  py::gil_scoped_acquire gil;
  try {
    py::function f = py::get_override(self, name);
    if (!f) {
      if constexpr (std::is_same_v<std::decay_t<Fallback>, std::nullptr_t>)
        throw std::runtime_error(std::string("the Python component defines no ") + name + "()");
      else
        return fallback();
    }
    py::object result = f(std::forward<Args>(args)...);
    if constexpr (std::is_void_v<R>)
      return;
    else if constexpr (std::is_same_v<R, WheelCommand>)
      return wheelCommandOf(result);
    else
      return result.template cast<R>();
  } catch (py::error_already_set& e) {
    throw pythonFailure(e);
  } catch (const py::cast_error& e) {
    throw std::runtime_error(std::string("Python ") + name +
                             "() returned the wrong type: " + e.what());
  }
}

class PyController : public Controller {
 public:
  WheelCommand step(const ControlInput& in) override {
    return callOverride<WheelCommand>(this, "step", nullptr, in);
  }
  void beginSegment() override {
    callOverride<void>(this, "begin_segment", [] {});
  }
};

class PyRobotProgram : public RobotProgram {
 public:
  void begin(SensorPort& sensors, const RunStart& run) override {
    callOverride<void>(this, "begin", nullptr, &sensors, run);
  }
  void step(SensorPort& sensors, CommandSink& commands) override {
    callOverride<void>(this, "step", nullptr, &sensors, &commands);
  }
  bool finished() const override { return callOverride<bool>(this, "finished", nullptr); }
  // A Python program reports by defining any of odometry_pose(), world_pose() and
  // waypoints_reached() (each optional, as the report's items are); failure() gives up.
  void report(StepReport& out) const override {
    out.odometry_pose = callOverride<std::optional<Pose2>>(this, "odometry_pose",
                                                           [] { return std::optional<Pose2>(); });
    out.world_pose = callOverride<std::optional<Pose2>>(this, "world_pose",
                                                        [] { return std::optional<Pose2>(); });
    out.waypoints_reached = callOverride<std::optional<int>>(this, "waypoints_reached",
                                                             [] { return std::optional<int>(); });
  }
  std::string failure() const override {
    return callOverride<std::string>(this, "failure", [] { return std::string(); });
  }
};

class PyPlanner : public Planner {
 public:
  PlanAttempt plan(const PlanQuery& query) override {
    return callOverride<PlanAttempt>(this, "plan", nullptr, query);
  }
};

class PyBlockDetector : public BlockDetector {
 public:
  std::vector<Blob> detect(const CameraImage& frame) override {
    return callOverride<std::vector<Blob>>(this, "detect", nullptr, &frame);
  }
};

}  // namespace ab::python
