# humanoid benchmarks (Google Benchmark): the motion library and motion-set file at AMASS scale
# (10 vs 10,000 synthetic ~10 s clips, issue 18), and a writer of such sets for timing
# `mpyr eval tracking` over thousands of clips.
add_library(mpyr_bench_motion_sets STATIC synthetic_motion_set.cpp scale_library.cpp process_memory.cpp)
target_link_libraries(mpyr_bench_motion_sets PUBLIC mpyr_options mpyr_humanoid)
add_executable(motion_library_scale_bench motion_library_scale_bench.cpp)
target_link_libraries(motion_library_scale_bench PRIVATE mpyr_bench_motion_sets benchmark::benchmark)
add_executable(write_synthetic_motion_set write_synthetic_motion_set.cpp)
target_link_libraries(write_synthetic_motion_set PRIVATE mpyr_bench_motion_sets)
set_target_properties(motion_library_scale_bench write_synthetic_motion_set PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
