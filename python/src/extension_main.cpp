// The extension module's entry point (`import _aislebench`, done by the aislebench package).
#include "python/src/bindings.hpp"

PYBIND11_MODULE(_aislebench, m) { ab::python::defineModule(m); }
