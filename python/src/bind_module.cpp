// The `_aislebench` module: every binding in one place, in dependency order.
#include "python/src/bindings.hpp"

namespace ab::python {

void defineModule(pybind11::module_& m) {
  m.doc() = "aislebench's C++ core: scenarios, batches, compare and component interfaces";
  bindTypes(m);
  bindComponents(m);
  bindBatch(m);
  bindCompare(m);
  bindStepper(m);
}

}  // namespace ab::python
