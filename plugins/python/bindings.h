// The pieces of the compiled module `uavmarl._uavmarl` (module.cpp puts them together);
// uavmarl/__init__.py wraps them into the public API (plugins/python/README.md).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <vector>

namespace uavmarl::python {

namespace py = pybind11;

void bind_config(py::module_& module);
void bind_batch_env(py::module_& module);
void bind_policy(py::module_& module);

// A read-only numpy array over memory OWNER keeps alive (the capsule holds a shared_ptr to
// it), so the array outlives nothing it points into. Read-only because the C++ side
// rewrites these buffers on every step: a caller's write would be lost, or worse, read.
template <typename Owner>
py::array numpy_view(const std::shared_ptr<Owner>& owner, const void* data, py::dtype dtype,
                     std::vector<py::ssize_t> shape) {
  auto* keep = new std::shared_ptr<Owner>(owner);
  py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<Owner>*>(p); });
  py::array view(std::move(dtype), std::move(shape), data, base);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

}  // namespace uavmarl::python
