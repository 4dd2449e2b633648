// Readings as numpy arrays over the C++ buffers, without copies: the lidar's ranges and the
// camera's H x W x 3 uint8 image. A view is valid while the reading is (the current control
// step); a component that keeps one beyond that copies it (numpy's .copy()).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <vector>

namespace ab::python {

// `owner` keeps the buffer's Python object alive as long as the array; it must not be None
// (numpy would copy then).
inline pybind11::array viewOf(const std::vector<double>& values, pybind11::handle owner) {
  pybind11::array_t<double> a({static_cast<pybind11::ssize_t>(values.size())}, {sizeof(double)},
                              values.data(), owner);
  pybind11::detail::array_proxy(a.ptr())->flags &= ~pybind11::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;  // moved: C++20 moves a local into a return of its base class
}

inline pybind11::array imageViewOf(const std::vector<std::uint8_t>& rgb, int height, int width,
                                   pybind11::handle owner) {
  const pybind11::ssize_t h = height, w = width;
  pybind11::array_t<std::uint8_t> a({h, w, pybind11::ssize_t{3}},
                                    {w * 3, pybind11::ssize_t{3}, pybind11::ssize_t{1}}, rgb.data(),
                                    owner);
  pybind11::detail::array_proxy(a.ptr())->flags &= ~pybind11::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;  // moved: C++20 moves a local into a return of its base class
}

}  // namespace ab::python
