// Compares the tensors two checkpoints share, for the command-line tests (mpi_train_check.cmake):
//   checkpoint_compare A B [--rtol R] [--prefix P]... [--skip P]...
// Tensors whose names start with a --prefix (every tensor without one) and with no --skip prefix
// must be in both files with the same shape and, per tensor, ||a - b||_2 <= R ||a||_2 (R = 0: the
// same bits). Prints the worst norm-wise relative difference and, beside it, the worst
// max |a - b| / max |a|; exits 1 on a mismatch, 2 on bad usage.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "nn/checkpoint.hpp"

namespace {

bool starts_with_any(const std::string& name, const std::vector<std::string>& prefixes) {
  return std::any_of(prefixes.begin(), prefixes.end(),
                     [&](const std::string& p) { return name.rfind(p, 0) == 0; });
}

std::vector<double> values_of(const mpyr::nn::CheckpointTensor& tensor) {
  const bool wide = tensor.dtype == mpyr::nn::DType::Float64;
  const size_t count = tensor.bytes.size() / (wide ? 8 : 4);
  std::vector<double> values(count);
  for (size_t i = 0; i < count; ++i) {
    if (wide) {
      std::memcpy(&values[i], tensor.bytes.data() + 8 * i, 8);
    } else {
      float v;
      std::memcpy(&v, tensor.bytes.data() + 4 * i, 4);
      values[i] = v;
    }
  }
  return values;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: checkpoint_compare A B [--rtol R] [--prefix P]... [--skip P]...\n");
    return 2;
  }
  double rtol = 0.0;
  std::vector<std::string> prefixes, skips;
  for (int i = 3; i < argc; i += 2) {
    const std::string option = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "checkpoint_compare: %s needs a value\n", option.c_str());
      return 2;
    }
    if (option == "--rtol")
      rtol = std::atof(argv[i + 1]);
    else if (option == "--prefix")
      prefixes.push_back(argv[i + 1]);
    else if (option == "--skip")
      skips.push_back(argv[i + 1]);
    else {
      std::fprintf(stderr, "checkpoint_compare: unknown option %s\n", option.c_str());
      return 2;
    }
  }
  try {
    const mpyr::nn::Checkpoint a = mpyr::nn::Checkpoint::load(argv[1]);
    const mpyr::nn::Checkpoint b = mpyr::nn::Checkpoint::load(argv[2]);
    int compared = 0, failed = 0;
    double worst = 0.0, worst_max = 0.0;
    std::string worst_name = "none", worst_max_name = "none";
    for (const mpyr::nn::CheckpointTensor& ta : a.tensors()) {
      if (!prefixes.empty() && !starts_with_any(ta.name, prefixes)) continue;
      if (starts_with_any(ta.name, skips)) continue;
      if (!b.contains(ta.name)) {
        std::fprintf(stderr, "%s: no tensor %s\n", argv[2], ta.name.c_str());
        ++failed;
        continue;
      }
      const mpyr::nn::CheckpointTensor& tb = b.at(ta.name);
      ++compared;
      if (ta.dtype != tb.dtype || ta.shape != tb.shape) {
        std::fprintf(stderr, "%s: dtype or shape differs\n", ta.name.c_str());
        ++failed;
        continue;
      }
      if (rtol == 0.0) {
        if (ta.bytes != tb.bytes) {
          std::fprintf(stderr, "%s: bits differ\n", ta.name.c_str());
          ++failed;
        }
        continue;
      }
      const std::vector<double> va = values_of(ta), vb = values_of(tb);
      double scale = 0.0, difference = 0.0, norm = 0.0, difference_norm = 0.0;
      for (size_t i = 0; i < va.size(); ++i) {
        scale = std::max(scale, std::fabs(va[i]));
        difference = std::max(difference, std::fabs(va[i] - vb[i]));
        norm += va[i] * va[i];
        difference_norm += (va[i] - vb[i]) * (va[i] - vb[i]);
      }
      norm = std::sqrt(norm);
      difference_norm = std::sqrt(difference_norm);
      const double relative = norm > 0.0 ? difference_norm / norm : difference_norm;
      const double relative_max = scale > 0.0 ? difference / scale : difference;
      if (relative > worst) {
        worst = relative;
        worst_name = ta.name;
      }
      if (relative_max > worst_max) {
        worst_max = relative_max;
        worst_max_name = ta.name;
      }
      if (!(relative <= rtol)) {
        std::fprintf(stderr, "%s: relative difference %.3g above %.3g\n", ta.name.c_str(), relative,
                     rtol);
        ++failed;
      }
    }
    std::printf(
        "compared %d tensors: worst relative difference %.3g (%s; largest element difference %.3g "
        "of the largest element, %s)%s\n",
        compared, worst, worst_name.c_str(), worst_max, worst_max_name.c_str(),
        failed ? "" : ", within tolerance");
    if (compared == 0) {
      std::fprintf(stderr, "checkpoint_compare: no tensor matched\n");
      return 1;
    }
    return failed ? 1 : 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "checkpoint_compare: %s\n", error.what());
    return 1;
  }
}
