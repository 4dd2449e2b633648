// One episode stepped from Python (aislebench.Env): not built yet.
#include "python/src/bindings.hpp"

namespace ab::python {

void bindStepper(pybind11::module_&) {}

}  // namespace ab::python
