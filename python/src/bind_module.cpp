// The `_aislebench` module: every binding in one place, in dependency order.
#include "python/src/bindings.hpp"
#include "sim/camera/llvmpipe_settings.hpp"

namespace ab::python {

void defineModule(pybind11::module_& m) {
  m.doc() = "aislebench's C++ core: scenarios, batches, compare and component interfaces";
  // The camera renderer's deterministic llvmpipe settings, as the tool's main() sets them: at
  // import, before any batch starts a renderer. (In the tool the settings are in place already.)
  applyLlvmpipeSettings();
  bindTypes(m);
  bindComponents(m);
  bindBatch(m);
  bindCompare(m);
  bindStepper(m);
}

}  // namespace ab::python
