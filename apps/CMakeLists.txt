# apps/: the mpyr command-line program. Every file in commands/ registers one sub-command.
file(GLOB MPYR_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(mpyr main.cpp cli.cpp engine_setup.cpp json_text.cpp provenance.cpp pyramid_setup.cpp task_setup.cpp teacher_setup.cpp tracking_eval.cpp training_run.cpp
               ${MPYR_COMMAND_SOURCES})
set(MPYR_APP_LIBS mpyr_engine)
foreach(lib mpyr_nn mpyr_humanoid mpyr_viz mpyr_rl mpyr_pyramid)
  if(TARGET ${lib})
    list(APPEND MPYR_APP_LIBS ${lib})
  endif()
endforeach()
find_package(PkgConfig)
target_link_libraries(mpyr PRIVATE mpyr_options ${MPYR_APP_LIBS} mujoco)
set_target_properties(mpyr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(mpyr PRIVATE MPYR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
