// Components written in Python: what aislebench.Controller, RobotProgram, Planner and
// BlockDetector subclasses become on the C++ side, and how a Python factory is registered in a
// C++ component table under a name, like a plugin's component.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "robot/api/components.hpp"

namespace ab::python {

// kind: "controller", "program", "planner" or "detector". `factory` is called with the part's
// context (a types.SimpleNamespace) and returns an instance of the kind's base class. Call with
// the GIL held. Throws std::invalid_argument for an unknown kind or a name already taken.
void addPythonComponent(Components& components, const std::string& kind, const std::string& name,
                        const std::string& summary, const std::vector<ParamSpec>& params,
                        pybind11::object factory, const std::string& origin);

}  // namespace ab::python
