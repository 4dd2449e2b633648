// The component base classes a Python user subclasses (aislebench.Controller, RobotProgram,
// Planner, BlockDetector), and registering a Python factory in a C++ component table: the
// episode gets a C++ component that holds the Python object and forwards to it.
#include <pybind11/numpy.h>

#include <memory>

#include "python/src/bindings.hpp"
#include "python/src/python_components.hpp"
#include "python/src/python_hold.hpp"
#include "python/src/python_trampolines.hpp"
#include "robot/stack/stack_settings.hpp"

namespace py = pybind11;

namespace ab::python {
namespace {

// The C++ component an episode owns: the Python object (kept alive, released with the GIL) and
// the C++ base inside it, to which every call goes (its trampoline takes the GIL).
template <class Base>
struct Held {
  HeldObject object;
  Base* impl = nullptr;
};

class HeldController final : public Controller {
 public:
  explicit HeldController(Held<Controller> h) : h_(std::move(h)) {}
  WheelCommand step(const ControlInput& in) override { return h_.impl->step(in); }
  void beginSegment() override { h_.impl->beginSegment(); }

 private:
  Held<Controller> h_;
};

class HeldProgram final : public RobotProgram {
 public:
  explicit HeldProgram(Held<RobotProgram> h) : h_(std::move(h)) {}
  void begin(SensorPort& s, const RunStart& r) override { h_.impl->begin(s, r); }
  void step(SensorPort& s, CommandSink& c) override { h_.impl->step(s, c); }
  bool finished() const override { return h_.impl->finished(); }
  void report(StepReport& out) const override { h_.impl->report(out); }
  void reportBeliefs(BeliefReport& out) const override { h_.impl->reportBeliefs(out); }
  std::string failure() const override { return h_.impl->failure(); }

 private:
  Held<RobotProgram> h_;
};

class HeldPlanner final : public Planner {
 public:
  explicit HeldPlanner(Held<Planner> h) : h_(std::move(h)) {}
  PlanAttempt plan(const PlanQuery& q) override { return h_.impl->plan(q); }

 private:
  Held<Planner> h_;
};

class HeldDetector final : public BlockDetector {
 public:
  explicit HeldDetector(Held<BlockDetector> h) : h_(std::move(h)) {}
  std::vector<Blob> detect(const CameraImage& f) override { return h_.impl->detect(f); }

 private:
  Held<BlockDetector> h_;
};

py::dict paramsDict(const ComponentParams& params) {
  py::dict d;
  for (const auto& [name, value] : params.values()) d[py::str(name)] = value;
  return d;
}

py::object ns(py::dict fields) {
  return py::module_::import("types").attr("SimpleNamespace")(**fields);
}

// A controller's `control`: the control section the built-in stack hands every controller it
// makes as settings (the defaults for one made without them).
py::object contextOf(const ControllerContext& k) {
  py::dict f;
  f["control"] = k.params.settingsOrDefaults<ControlParams>();
  f["odometry"] = k.odometry;
  f["params"] = paramsDict(k.params);
  return ns(f);
}

py::object contextOf(const ProgramContext& k) {
  py::dict f;
  const RobotKnowledge& r = k.knowledge;
  f["start"] = r.start;
  f["control_step_s"] = r.control_step_s;
  f["control"] = k.params.settingsOrDefaults<StackSettings>().control;  // as the episode gives it
  f["odometry"] = r.robot.odometry;
  py::list waypoints;
  for (const Waypoint& w : r.mission.waypoints)
    waypoints.append(py::make_tuple(w.x_m, w.y_m, w.action,
                                    w.heading_rad ? py::cast(*w.heading_rad) : py::none()));
  f["waypoints"] = waypoints;
  f["params"] = paramsDict(k.params);
  const RandomStreams random = k.random;
  f["stream_seed"] =
      py::cpp_function([random](const std::string& name) { return random.seed(name); });
  f["keep_trace"] = k.keep_trace;
  return ns(f);
}

py::object contextOf(const PlannerContext& k) {
  py::dict f;
  const GridGeometry& g = k.cspace.geometry;
  f["origin_x_m"] = g.origin_x_m;
  f["origin_y_m"] = g.origin_y_m;
  f["resolution_m"] = g.resolution_m;
  // The configuration space (1 = blocked), rows y = 0 .. height-1; a copy the planner may keep.
  py::array_t<std::uint8_t> cells({g.height, g.width});
  std::copy(k.cspace.occupied.begin(), k.cspace.occupied.end(), cells.mutable_data());
  f["cspace"] = cells;
  f["max_iterations"] = k.budget.max_iterations;
  f["max_collision_checks"] = k.budget.max_collision_checks;
  f["params"] = paramsDict(k.params);
  return ns(f);
}

py::object contextOf(const BlockDetectorContext& k) {
  py::dict f;
  f["width_px"] = k.camera.width_px;
  f["height_px"] = k.camera.height_px;
  f["hfov_rad"] = k.camera.hfov_rad;
  f["params"] = paramsDict(k.params);
  return ns(f);
}

// A factory for table entries of type Made whose Held<Base> wrapper is Wrapper.
template <class Made, class Wrapper, class Context>
std::function<std::unique_ptr<Made>(const Context&)> pythonFactory(HeldObject factory) {
  return [factory](const Context& k) -> std::unique_ptr<Made> {
    py::gil_scoped_acquire gil;
    try {
      py::object made = (*factory)(contextOf(k));
      Made* impl = nullptr;
      try {
        impl = made.cast<Made*>();
      } catch (const py::cast_error&) {
        throw std::runtime_error("the Python factory returned a " +
                                 std::string(py::str(py::type::of(made).attr("__name__"))) +
                                 ", not an instance of the component's aislebench base class");
      }
      return std::make_unique<Wrapper>(Held<Made>{hold(made), impl});
    } catch (py::error_already_set& e) {
      throw pythonFailure(e);
    }
  };
}

}  // namespace

void addPythonComponent(Components& c, const std::string& kind, const std::string& name,
                        const std::string& summary, const std::vector<ParamSpec>& params,
                        py::object factory, const std::string& origin) {
  HeldObject f = hold(std::move(factory));
  if (kind == "controller")
    c.controllers.add({name, summary, params,
                       pythonFactory<Controller, HeldController, ControllerContext>(f), origin});
  else if (kind == "program")
    c.programs.add({name, summary, params,
                    pythonFactory<RobotProgram, HeldProgram, ProgramContext>(f), origin});
  else if (kind == "planner")
    c.planners.add(
        {name, summary, params, pythonFactory<Planner, HeldPlanner, PlannerContext>(f), origin});
  else if (kind == "detector")
    c.detectors.add({name, summary, params,
                     pythonFactory<BlockDetector, HeldDetector, BlockDetectorContext>(f), origin});
  else
    throw std::invalid_argument("unknown component kind '" + kind +
                                "' (controller, program, planner, detector)");
}

void bindComponents(py::module_& m) {
  py::class_<Controller, PyController>(m, "Controller")
      .def(py::init<>())
      .def("step", &Controller::step, py::arg("input"))
      .def("begin_segment", &Controller::beginSegment);
  py::class_<RobotProgram, PyRobotProgram>(m, "RobotProgram")
      .def(py::init<>())
      .def("begin", &RobotProgram::begin, py::arg("sensors"), py::arg("run"))
      .def("step", &RobotProgram::step, py::arg("sensors"), py::arg("commands"))
      .def("finished", &RobotProgram::finished)
      .def("failure", &RobotProgram::failure);
  py::class_<Planner, PyPlanner>(m, "Planner")
      .def(py::init<>())
      .def("plan", &Planner::plan, py::arg("query"));
  py::class_<BlockDetector, PyBlockDetector>(m, "BlockDetector")
      .def(py::init<>())
      .def("detect", &BlockDetector::detect, py::arg("frame"));
}

}  // namespace ab::python
