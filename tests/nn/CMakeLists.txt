# tests/nn: unit tests of the nn library (gradient checks in double, optimiser, checkpoints, ...).
mpyr_add_test(nn_tests
  SOURCES
    test_bf16.cpp
    test_checkpoint.cpp
    test_distributions.cpp
    test_gemm.cpp
    test_layers.cpp
    test_level_pass.cpp
    test_losses.cpp
    test_mlp.cpp
    test_normalizer.cpp
    test_optim.cpp
    test_rank_reduce.cpp
  LIBS mpyr_nn)

# Its own executable: it replaces global operator new to count allocations.
mpyr_add_test(nn_no_allocation_tests SOURCES test_no_allocation.cpp LIBS mpyr_nn)

# The export writers (zip, npz, PyTorch state dicts, protobuf, ONNX), read back by the humanoid
# layer's zip and npy readers.
mpyr_add_test(nn_export_formats_test SOURCES test_export_formats.cpp LIBS mpyr_nn mpyr_humanoid)
