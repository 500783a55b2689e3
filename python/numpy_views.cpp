// Views of the project's buffers and checks of arrays from Python.
#include "python/numpy_views.hpp"

#include <cstdint>

namespace mpyr::python {
namespace {

std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::string text = "(";
  for (size_t i = 0; i < shape.size(); ++i)
    text += (i ? ", " : "") + (shape[i] < 0 ? std::string("N") : std::to_string(shape[i]));
  return text + (shape.size() == 1 ? ",)" : ")");
}

std::vector<py::ssize_t> shape_of(const py::array& a) {
  return std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim());
}

std::string type_name(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

py::array read_only(py::array array, bool writeable) {
  if (!writeable) array.attr("setflags")(py::arg("write") = false);
  return array;
}

}  // namespace

py::array float_view(const float* data, std::vector<py::ssize_t> shape, py::handle owner,
                     bool writeable, std::vector<py::ssize_t> strides) {
  if (strides.empty())
    return read_only(py::array(py::dtype::of<float>(), std::move(shape), data, owner), writeable);
  return read_only(
      py::array(py::dtype::of<float>(), std::move(shape), std::move(strides), data, owner),
      writeable);
}

py::array bool_view(const uint8_t* data, std::vector<py::ssize_t> shape, py::handle owner) {
  static_assert(sizeof(bool) == sizeof(uint8_t));
  return read_only(py::array(py::dtype::of<bool>(), std::move(shape), data, owner), false);
}

py::array float_rows(py::handle value, const std::string& what, py::ssize_t rows, py::ssize_t cols,
                     Layout layout) {
  const std::vector<py::ssize_t> expected = {rows, cols};
  if (!py::isinstance<py::array>(value))
    throw py::type_error(what + ": expected a numpy.ndarray of float32 with shape " +
                         shape_text(expected) + ", got " + type_name(value));
  py::array array = py::reinterpret_borrow<py::array>(value);
  if (!array.dtype().equal(py::dtype::of<float>()))
    throw py::type_error(what + ": expected dtype float32, got " +
                         py::str(array.dtype()).cast<std::string>() +
                         " (convert with .astype(numpy.float32))");
  if (array.ndim() != 2 || (rows >= 0 && array.shape(0) != rows) || array.shape(1) != cols ||
      array.shape(0) < 1)
    throw py::value_error(what + ": expected shape " + shape_text(expected) +
                          (rows < 0 ? " with N >= 1" : "") + ", got " +
                          shape_text(shape_of(array)));
  const bool contiguous = (array.flags() & py::array::c_style) != 0 &&
                          reinterpret_cast<uintptr_t>(array.data()) % alignof(float) == 0;
  if (contiguous) return array;
  if (layout == Layout::Require)
    throw py::value_error(
        what +
        ": expected a C-contiguous, aligned array (it is read in place; "
        "numpy.ascontiguousarray makes one), got strides " +
        shape_text(std::vector<py::ssize_t>(array.strides(), array.strides() + array.ndim())));
  return py::module_::import("numpy").attr("array")(array, py::arg("dtype") = "float32",
                                                    py::arg("order") = "C");
}

std::vector<int64_t> int_vector(py::handle value, const std::string& what, py::ssize_t count) {
  const std::vector<py::ssize_t> expected = {count};
  if (!py::isinstance<py::array>(value))
    throw py::type_error(what + ": expected a numpy.ndarray of integers or bools with shape " +
                         shape_text(expected) + ", got " + type_name(value));
  py::array array = py::reinterpret_borrow<py::array>(value);
  const char kind = array.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'b')
    throw py::type_error(what + ": expected an integer or bool dtype, got " +
                         py::str(array.dtype()).cast<std::string>());
  if (array.ndim() != 1 || array.shape(0) != count)
    throw py::value_error(what + ": expected shape " + shape_text(expected) + ", got " +
                          shape_text(shape_of(array)));
  const auto values =
      py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!values) throw py::error_already_set();
  return std::vector<int64_t>(values.data(), values.data() + count);
}

}  // namespace mpyr::python
