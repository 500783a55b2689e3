# tests/nn: unit tests of the nn library (gradient checks in double, optimiser, checkpoints, ...).
mpyr_add_test(nn_tests
  SOURCES
    test_gemm.cpp
    test_layers.cpp
    test_mlp.cpp
  LIBS mpyr_nn)
