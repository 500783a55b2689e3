# nn/: tensors, layers, MLP, losses, distributions, Adam, normaliser, checkpoints, fused level pass.
# GEMM backends are optional Debian packages; each one found is compiled in so benchmarks can
# compare them, and MPYR_NN_GEMM names the one nn::gemm uses (see docs/nn.md for the measurement).
set(MPYR_NN_GEMM "onednn" CACHE STRING "GEMM backend of nn::gemm (eigen, openblas, blis, onednn)")

add_library(mpyr_nn
  activation.cpp adam.cpp categorical.cpp checkpoint.cpp communicator.cpp gaussian.cpp gemm.cpp gemm_bf16.cpp
  gemm_eigen.cpp grad_clip.cpp level_pass.cpp linear.cpp mlp.cpp mse.cpp normalizer.cpp rank_checkpoint.cpp
  rank_reduce.cpp schedule.cpp smoothness.cpp state_io.cpp
  # export formats (docs/export.md): zip, .npz, PyTorch state dicts, protobuf, ONNX
  binary_file.cpp export_layers.cpp npz_writer.cpp onnx_model.cpp protobuf_writer.cpp torch_state_dict.cpp
  zip_writer.cpp
)
find_package(ZLIB REQUIRED)  # crc32 of zip entries
target_link_libraries(mpyr_nn PUBLIC mpyr_options OpenMP::OpenMP_CXX PRIVATE Eigen3::Eigen ZLIB::ZLIB)
target_compile_definitions(mpyr_nn PRIVATE MPYR_NN_DEFAULT_GEMM="${MPYR_NN_GEMM}")

# OpenBLAS is linked before BLIS: both export cblas_sgemm, and the first one loaded wins.
find_library(MPYR_OPENBLAS_LIBRARY NAMES openblas)
find_path(MPYR_OPENBLAS_INCLUDE NAMES cblas-openblas.h)
if(MPYR_OPENBLAS_LIBRARY AND MPYR_OPENBLAS_INCLUDE)
  target_sources(mpyr_nn PRIVATE gemm_openblas.cpp)
  target_link_libraries(mpyr_nn PRIVATE ${MPYR_OPENBLAS_LIBRARY})
  target_compile_definitions(mpyr_nn PUBLIC MPYR_NN_HAVE_OPENBLAS)
endif()
find_library(MPYR_BLIS_LIBRARY NAMES blis)
find_path(MPYR_BLIS_INCLUDE NAMES blis.h)
if(MPYR_BLIS_LIBRARY AND MPYR_BLIS_INCLUDE)
  target_sources(mpyr_nn PRIVATE gemm_blis.cpp)
  target_link_libraries(mpyr_nn PRIVATE ${MPYR_BLIS_LIBRARY})
  target_compile_definitions(mpyr_nn PUBLIC MPYR_NN_HAVE_BLIS)
endif()
# Not find_package(dnnl): Debian's dnnl-config requires OpenCL headers that the CPU path never uses.
find_library(MPYR_DNNL_LIBRARY NAMES dnnl)
find_path(MPYR_DNNL_INCLUDE NAMES oneapi/dnnl/dnnl.h)
if(MPYR_DNNL_LIBRARY AND MPYR_DNNL_INCLUDE)
  target_sources(mpyr_nn PRIVATE gemm_onednn.cpp)
  target_link_libraries(mpyr_nn PRIVATE ${MPYR_DNNL_LIBRARY})
  target_compile_definitions(mpyr_nn PUBLIC MPYR_NN_HAVE_ONEDNN)
endif()

# The MPI communicator (nn/mpi_communicator.hpp) is a library of its own, linked by apps/ alone: the
# learners see nn::Communicator and never MPI's headers.
if(MPYR_MPI)
  add_library(mpyr_mpi STATIC mpi_communicator.cpp)
  target_link_libraries(mpyr_mpi PUBLIC mpyr_options mpyr_nn PRIVATE MPI::MPI_CXX)
endif()

# GCC 12 reports a false maybe-uninitialized inside its own AVX-512 intrinsics when inlining
# Eigen's packet code; the warning is about the compiler's header, not our code.
set_source_files_properties(gemm_eigen.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# nn never relies on floating-point traps, and without them GCC may vectorise rounding and
# conversions; on AVX-512 machines the element-wise loops run twice as wide with 512-bit vectors.
target_compile_options(mpyr_nn PRIVATE -fno-trapping-math)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mprefer-vector-width=512 MPYR_HAVE_PREFER_512)
if(MPYR_NATIVE AND MPYR_HAVE_PREFER_512)
  target_compile_options(mpyr_nn PRIVATE -mprefer-vector-width=512)
endif()
