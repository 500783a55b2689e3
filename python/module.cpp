// The motionpyramid module (docs/python.md): what each binding file adds, and the exception that
// bad options raise (a ValueError naming the option, as the commands report it).
#include <pybind11/pybind11.h>

#include "apps/cli.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(motionpyramid, m) {
  namespace py = pybind11;
  m.doc() =
      "MotionPyramid from Python: batched humanoid task envs with NumPy views of their "
      "buffers, the pyramid's networks and fused runtime, the replay hash (docs/python.md)";
  py::register_exception<mpyr::cli::UsageError>(m, "UsageError", PyExc_ValueError);
  mpyr::python::bind_vector_env(m);
  mpyr::python::bind_pyramid(m);
  mpyr::python::bind_replay(m);
}
