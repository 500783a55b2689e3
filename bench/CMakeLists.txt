# bench/: Google Benchmark suites, one folder per layer (bench/engine, bench/nn, ...).
find_package(benchmark REQUIRED)
foreach(suite engine nn humanoid rl pyramid)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
