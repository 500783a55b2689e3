# tests/: GoogleTest suites, one folder per layer. Tests labelled `long` are skipped by the
# default command (scripts/test.sh); run them with `ctest -L long`.
find_package(GTest REQUIRED)
include(GoogleTest)

# mpyr_add_test(<name> SOURCES ... LIBS ... [LABELS ...]) builds one test executable.
function(mpyr_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE mpyr_options ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MPYR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             MPYR_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(labels ${T_LABELS})
  if(NOT labels)
    set(labels unit)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

add_test(NAME layering_check
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.cmake)
set_tests_properties(layering_check PROPERTIES LABELS unit)

foreach(suite engine nn humanoid viz viewer rl pyramid apps python fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
