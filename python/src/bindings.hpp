// The pieces of the `_aislebench` module, one concept per source file; defineModule calls them
// all. Shared by the extension module (extension_main.cpp) and the tool's embedded interpreter
// (python_host.cpp), so a Python plugin sees the same types in both.
#pragma once

#include <pybind11/pybind11.h>

namespace ab::python {

void bindTypes(pybind11::module_& m);       // poses, commands, readings, sensor port, plans
void bindComponents(pybind11::module_& m);  // Controller, RobotProgram, Planner, BlockDetector
void bindBatch(pybind11::module_& m);       // registry, scenario, batch rows, CSV, manifest
void bindCompare(pybind11::module_& m);     // compare two result CSVs
void bindStepper(pybind11::module_& m);     // one episode stepped from Python (Env)

void defineModule(pybind11::module_& m);

}  // namespace ab::python
