# nn benchmarks (Google Benchmark): MLP forward/backward, raw GEMM per backend, the fused level
# pass, fp32 against bf16 GEMMs on the teacher's PPO update (bf16_bench.cpp). The PyTorch
# comparison lives in `mpyr bench nn` with bench/nn/torch_peer.py.
add_executable(nn_bench mlp_bench.cpp gemm_bench.cpp level_pass_bench.cpp bf16_bench.cpp)
target_link_libraries(nn_bench PRIVATE mpyr_options mpyr_nn benchmark::benchmark benchmark::benchmark_main)
set_target_properties(nn_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
