// Backend entry points behind nn::gemm; only gemm.cpp and the backend files include this.
// Each backend file is compiled only when its library was found (MPYR_NN_HAVE_* macros).
#pragma once

#include "nn/gemm.hpp"

namespace mpyr::nn::detail {

void eigen_sgemm(Trans, Trans, int, int, int, float, const float*, int, const float*, int, float,
                 float*, int);
void eigen_dgemm(Trans, Trans, int, int, int, double, const double*, int, const double*, int,
                 double, double*, int);
void eigen_set_threads(int threads);

#ifdef MPYR_NN_HAVE_OPENBLAS
void openblas_sgemm(Trans, Trans, int, int, int, float, const float*, int, const float*, int, float,
                    float*, int);
void openblas_set_threads(int threads);
#endif
#ifdef MPYR_NN_HAVE_BLIS
void blis_sgemm(Trans, Trans, int, int, int, float, const float*, int, const float*, int, float,
                float*, int);
void blis_set_threads(int threads);
#endif
#ifdef MPYR_NN_HAVE_ONEDNN
void onednn_sgemm(Trans, Trans, int, int, int, float, const float*, int, const float*, int, float,
                  float*, int);
#endif

}  // namespace mpyr::nn::detail
