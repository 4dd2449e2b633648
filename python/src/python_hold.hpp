// Holding Python objects from C++ code that runs on worker threads without the GIL: the last
// reference is dropped with the GIL taken, and a C++ component made in Python keeps its Python
// object (where the subclass's state lives) alive for as long as the episode uses it.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <utility>

namespace ab::python {

using HeldObject = std::shared_ptr<pybind11::object>;

// Call with the GIL held.
inline HeldObject hold(pybind11::object object) {
  return HeldObject(new pybind11::object(std::move(object)), [](pybind11::object* o) {
    pybind11::gil_scoped_acquire gil;
    delete o;
  });
}

}  // namespace ab::python
