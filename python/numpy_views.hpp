// NumPy arrays over the project's own buffers (no copies), and the checks of arrays handed in from
// Python: a wrong type or dtype raises TypeError, a wrong shape or layout ValueError, each naming
// what was expected and what came.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <vector>

namespace mpyr::python {

namespace py = pybind11;

// An array over data with `shape` (C order, or `strides` in bytes when given) that keeps `owner`
// alive as its base; read-only unless `writeable`. bool arrays view uint8 buffers of 0 and 1.
py::array float_view(const float* data, std::vector<py::ssize_t> shape, py::handle owner,
                     bool writeable = false, std::vector<py::ssize_t> strides = {});
py::array bool_view(const uint8_t* data, std::vector<py::ssize_t> shape, py::handle owner);

// What to do with a float32 array that is not C-contiguous and aligned.
enum class Layout { Require, CopyIfNeeded };

// `value` as a float32 array of shape [rows, cols] (rows < 0: any number of at least 1). `what`
// names the argument in messages (e.g. "VectorEnv.step: actions"). Never converts the dtype; with
// Layout::Require the array itself is returned (its buffer is read in place), else a C-contiguous
// copy where needed.
py::array float_rows(py::handle value, const std::string& what, py::ssize_t rows, py::ssize_t cols,
                     Layout layout);
// `value` as `count` integers (an integer or bool array of shape [count]), copied.
std::vector<int64_t> int_vector(py::handle value, const std::string& what, py::ssize_t count);

}  // namespace mpyr::python
