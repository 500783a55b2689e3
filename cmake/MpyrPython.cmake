# The Python module's toolchain (python/, docs/python.md): Debian's python3-dev and python3-pybind11,
# which scripts/setup.sh installs. MPYR_PYTHON defaults to ON where both are found, except in
# sanitizer builds (an instrumented module does not load into an uninstrumented interpreter). The
# module is a shared object, so with it every static library is built position-independent.

# Debian's interpreter first: python3-numpy and python3-pytest belong to /usr/bin/python3, and a
# pyenv or virtualenv python3 earlier in PATH may lack them. -DPython3_EXECUTABLE=... overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()

set(mpyr_python_default OFF)
if(pybind11_FOUND AND NOT MPYR_SANITIZE)
  set(mpyr_python_default ON)
endif()
option(MPYR_PYTHON "Build the motionpyramid Python module (python/)" ${mpyr_python_default})
if(MPYR_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "MPYR_PYTHON is ON but pybind11 was not found (Debian: python3-pybind11 "
                        "python3-dev, see scripts/setup.sh); configure with -DMPYR_PYTHON=OFF")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Without this, -fPIC stops GCC from inlining a TU's own exported functions (they could be
  # interposed at load time), so code generation, and with it -ffp-contract=fast's contractions,
  # would depend on the option; with it the libraries inline as they do without the module (the
  # replay hash and the pyramid's tracking table of `mpyr` are the same in both builds).
  target_compile_options(mpyr_options INTERFACE -fno-semantic-interposition)
  message(STATUS "motionpyramid Python module: ON (${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION})")
else()
  message(STATUS "motionpyramid Python module: OFF")
endif()
