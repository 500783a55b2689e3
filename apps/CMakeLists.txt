# apps/: the mpyr command-line program. Every file in commands/ registers one sub-command, which
# declares its options on a CLI11 app (cli.hpp).
# mpyr_app holds what the commands share (options, models, tasks, pyramids, runs, evaluation
# tables), so that the Python module (python/) sets things up exactly as the commands do.
set(MPYR_APP_LIBS mpyr_engine)
foreach(lib mpyr_nn mpyr_humanoid mpyr_viz mpyr_rl mpyr_pyramid)
  if(TARGET ${lib})
    list(APPEND MPYR_APP_LIBS ${lib})
  endif()
endforeach()
add_library(mpyr_app STATIC cli.cpp engine_setup.cpp json_text.cpp provenance.cpp pyramid_setup.cpp
            replay.cpp task_setup.cpp teacher_setup.cpp tracking_eval.cpp training_run.cpp)
target_link_libraries(mpyr_app PUBLIC mpyr_options ${MPYR_APP_LIBS} PRIVATE nlohmann_json::nlohmann_json
                      CLI11::CLI11)
target_compile_definitions(mpyr_app PRIVATE MPYR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB MPYR_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
# The PyTorch module `export pyramid --format torch` writes beside its state dicts, compiled in
# from export/pyramid_torch.py (as a raw string literal) so the program needs no source tree.
set(MPYR_TORCH_MODULE ${CMAKE_CURRENT_SOURCE_DIR}/export/pyramid_torch.py)
file(READ ${MPYR_TORCH_MODULE} MPYR_TORCH_MODULE_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MPYR_TORCH_MODULE})
configure_file(export/pyramid_torch_module.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/pyramid_torch_module.cpp @ONLY)
add_executable(mpyr main.cpp parallel.cpp pyramid_formats.cpp ${CMAKE_CURRENT_BINARY_DIR}/pyramid_torch_module.cpp
               ${MPYR_COMMAND_SOURCES})
find_package(PkgConfig)
target_link_libraries(mpyr PRIVATE mpyr_options mpyr_app mujoco nlohmann_json::nlohmann_json CLI11::CLI11)
if(MPYR_MPI)
  target_link_libraries(mpyr PRIVATE mpyr_mpi)
  set_source_files_properties(parallel.cpp PROPERTIES COMPILE_DEFINITIONS MPYR_HAVE_MPI)
endif()
set_target_properties(mpyr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(mpyr PRIVATE MPYR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
