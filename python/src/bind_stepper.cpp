// The stepped episode for aislebench.Env: a registry with the agent, the scenario loaded with
// it named (program.name or control.controller = env_agent, among `sets`), and reset/step with
// the GIL released while the episode runs.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "python/src/bindings.hpp"
#include "python/src/loaded_set.hpp"
#include "sim/episode/episode_stepper.hpp"
#include "sim/scenario/scenario.hpp"

namespace py = pybind11;

namespace ab::python {
namespace {

struct Stepped {
  Stepped(Registry r, const std::string& path, std::vector<std::string> sets,
          std::optional<std::uint64_t> seed)
      : registry(std::move(r)),
        stepper(std::make_unique<EpisodeStepper>(registry.plugins->mutableComponents())) {
    loaded = std::make_unique<LoadedSet>(loadSet(registry, path, sets, seed, std::nullopt));
  }
  ~Stepped() {
    py::gil_scoped_release release;
    stepper.reset();  // ends a running episode before the scenario goes
  }
  Registry registry;
  std::unique_ptr<EpisodeStepper> stepper;
  std::unique_ptr<LoadedSet> loaded;
};

py::dict observationOf(const AgentObservation& o) {
  py::dict d;
  if (o.control) {  // the agent as the stack's controller: its input
    const ControlInput& c = *o.control;
    d["pose"] = py::array_t<double>(3, std::array{c.pose.x_m, c.pose.y_m, c.pose.yaw_rad}.data());
    d["segment"] = py::array_t<double>(
        4, std::array{c.segment_start.x_m, c.segment_start.y_m, c.target.x_m, c.target.y_m}.data());
    d["stop_at_target"] = c.stop_at_target;
    d["measured_rad_s"] =
        py::array_t<double>(2, std::array{c.measured.left_rad_s, c.measured.right_rad_s}.data());
    d["dt_s"] = c.dt_s;
    d["new_segment"] = o.new_segment;
    return d;
  }
  d["t_s"] = o.t_s;
  d["wheel_angles_rad"] =
      py::array_t<double>(2, std::array{o.encoders.left_rad, o.encoders.right_rad}.data());
  d["compass_yaw_rad"] = o.compass.yaw_rad;
  d["lidar_ranges_m"] = py::array_t<double>(static_cast<py::ssize_t>(o.lidar_ranges_m.size()),
                                            o.lidar_ranges_m.data());
  d["odometry"] =
      py::array_t<double>(3, std::array{o.odometry.x_m, o.odometry.y_m, o.odometry.yaw_rad}.data());
  return d;
}

}  // namespace

void bindStepper(py::module_& m) {
  py::class_<Stepped>(m, "Stepper")
      .def(py::init<Registry, const std::string&, std::vector<std::string>,
                    std::optional<std::uint64_t>>(),
           py::arg("registry"), py::arg("path"), py::arg("sets"), py::arg("seed"))
      .def_property_readonly(
          "loaded", [](Stepped& s) -> LoadedSet& { return *s.loaded; },
          py::return_value_policy::reference_internal)
      .def(
          "limits",
          [](const Stepped& s, int config) {
            // What the spaces are made of: the wheel speed limit, the lidar's rays and range,
            // the control step and the time limit of the configuration.
            const Scenario& c = s.loaded->set.configs.at(config);
            py::dict d;
            d["max_wheel_speed_rad_s"] = c.robot.base.max_wheel_speed_rad_s;
            d["lidar_rays"] = c.robot.lidar.enabled ? c.robot.lidar.rays : 0;
            d["lidar_range_max_m"] = c.robot.lidar.range_max_m;
            d["control_step_s"] = c.sim.control_step_s;
            d["max_time_s"] = c.sim.max_time_s;
            return d;
          },
          py::arg("config"))
      .def(
          "reset",
          [](Stepped& s, int config, int episode) {
            py::gil_scoped_release release;
            return s.stepper->reset(s.loaded->set, config, episode);
          },
          py::arg("config"), py::arg("episode"))
      .def(
          "step",
          [](Stepped& s, double left, double right) {
            py::gil_scoped_release release;
            return s.stepper->step(WheelCommand{left, right});
          },
          py::arg("left_rad_s"), py::arg("right_rad_s"))
      .def("observation", [](const Stepped& s) { return observationOf(s.stepper->observation()); })
      .def("truth",
           [](const Stepped& s) {
             const AgentObservation& o = s.stepper->observation();
             return py::make_tuple(o.blocks_in_basket, o.collisions);
           })
      .def("row", [](const Stepped& s) -> py::object {
        const std::optional<EpisodeRow>& r = s.stepper->row();
        if (!r) return py::none();
        return py::make_tuple(r->config, r->episode, r->seed, static_cast<int>(r->status),
                              r->message, r->metrics);
      });
}

}  // namespace ab::python
