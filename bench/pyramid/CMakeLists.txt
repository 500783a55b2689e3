# pyramid benchmarks (Google Benchmark): the fused runtime's decoder pass per control step against
# every decoder over all envs. The whole-path comparison with the per-env chain and the sgemm peak
# is `mpyr bench pyramid`.
add_executable(pyramid_bench runtime_bench.cpp)
target_link_libraries(pyramid_bench PRIVATE mpyr_options mpyr_pyramid benchmark::benchmark benchmark::benchmark_main)
set_target_properties(pyramid_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
