# python/: the motionpyramid Python module (pybind11; docs/python.md): the batched task envs with
# NumPy views of their buffers, the pyramid's networks and its fused pass, the replay hash. The top
# layer: it builds envs and pyramids through the commands' shared setup (apps/, mpyr_app).
if(NOT MPYR_PYTHON)
  return()
endif()
file(GLOB MPYR_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation across the module's files (nor stripping), so the module's
# code is compiled like the rest of the project; pybind11 still hides the module's symbols.
pybind11_add_module(motionpyramid NO_EXTRAS ${MPYR_PYTHON_SOURCES})
target_link_libraries(motionpyramid PRIVATE mpyr_options mpyr_app)
# build/<preset>/python/motionpyramid.*.so: PYTHONPATH=build/<preset>/python imports it.
set_target_properties(motionpyramid PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
