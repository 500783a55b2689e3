// What each binding file adds to the motionpyramid module (python/module.cpp calls them in turn).
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace mpyr::python {

namespace py = pybind11;

void bind_vector_env(py::module_& m);  // VectorEnv (python/vector_env_binding.cpp)
void bind_pyramid(py::module_& m);     // Pyramid, PyramidLevel, PyramidRuntime
void bind_replay(py::module_& m);      // replay_hash, set_num_threads, default paths

// Keyword arguments as the command-line words of the same options: name_with_underscores=value
// -> --name-with-underscores value; True -> the flag alone; False and None -> nothing.
std::vector<std::string> option_words(const py::kwargs& options);

}  // namespace mpyr::python
