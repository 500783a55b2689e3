# Engine kernel benchmarks (Google Benchmark). Whole-path figures come from `mpyr bench physics`.
file(GLOB ENGINE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(ENGINE_BENCH_SOURCES)
  add_executable(engine_bench ${ENGINE_BENCH_SOURCES})
  target_link_libraries(engine_bench PRIVATE mpyr_options mpyr_engine benchmark::benchmark benchmark::benchmark_main mujoco fcl)
  set_target_properties(engine_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
