// `mpyr bench nn`: times our MLP forward and forward+backward on the paper's network shapes,
// the best raw GEMM backend on the same GEMM shapes, and PyTorch (bench/nn/torch_peer.py run as
// a co-process) in the same run, interleaved round by round so machine noise hits all alike.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/cli.hpp"
#include "nn/gemm.hpp"
#include "nn/mlp.hpp"
#include "nn/random.hpp"
#include "nn/tensor.hpp"
#include "rl/stopwatch.hpp"

namespace {

using mpyr::nn::Trans;

struct Network {
  std::string name;
  std::vector<int> sizes;
};

// The paper's downstream actor, first decoder's action head, and a compact actor.
const std::vector<Network> kNetworks = {
    {"actor", {358, 2048, 1024, 512, 32}},
    {"decoder", {390, 3096, 2048, 1024, 69}},
    {"compact", {358, 512, 256, 32}},
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ',')) parts.push_back(part);
  return parts;
}

std::vector<int> split_ints(const std::string& option, const std::string& text, int low, int high) {
  std::vector<int> values;
  for (const std::string& part : split(text)) {
    size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || value < low || value > high)
      throw mpyr::cli::UsageError("--" + option + ": '" + part + "' is not an integer in [" +
                                  std::to_string(low) + ", " + std::to_string(high) + "]");
    values.push_back(value);
  }
  return values;
}

// The PyTorch peer: one long-lived python process answering one JSON line per case.
class TorchPeer {
 public:
  TorchPeer(const std::string& python, const std::string& script) {
    int to_child[2], from_child[2];
    if (pipe(to_child) != 0 || pipe(from_child) != 0) throw std::runtime_error("pipe failed");
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      dup2(to_child[0], STDIN_FILENO);
      dup2(from_child[1], STDOUT_FILENO);
      close(to_child[1]);
      close(from_child[0]);
      execl(python.c_str(), python.c_str(), script.c_str(), static_cast<char*>(nullptr));
      std::perror(("mpyr bench nn: cannot run " + python).c_str());
      _exit(127);
    }
    close(to_child[0]);
    close(from_child[1]);
    to_ = fdopen(to_child[1], "w");
    from_ = fdopen(from_child[0], "r");
  }
  ~TorchPeer() {
    if (to_ != nullptr) fclose(to_);
    if (from_ != nullptr) fclose(from_);
    if (pid_ > 0) waitpid(pid_, nullptr, 0);
  }
  TorchPeer(const TorchPeer&) = delete;
  TorchPeer& operator=(const TorchPeer&) = delete;

  // Returns the peer's JSON reply line, or an empty string when the peer died.
  std::string ask(const std::string& request) {
    if (std::fputs((request + "\n").c_str(), to_) < 0 || std::fflush(to_) != 0) return "";
    std::string line;
    int c;
    while ((c = std::fgetc(from_)) != EOF && c != '\n') line.push_back(static_cast<char>(c));
    return line;
  }

 private:
  pid_t pid_ = -1;
  FILE* to_ = nullptr;
  FILE* from_ = nullptr;
};

// A member of the peer's JSON reply as text ("" when absent or when the reply is not JSON).
std::string json_field(const std::string& json, const std::string& key) {
  const nlohmann::json reply = nlohmann::json::parse(json, nullptr, false);
  if (!reply.is_object()) return "";
  const auto member = reply.find(key);
  if (member == reply.end() || member->is_null()) return "";
  return member->is_string() ? member->get<std::string>() : member->dump();
}

std::string find_peer_script(const std::string& explicit_path) {
  if (!explicit_path.empty()) return explicit_path;
  std::error_code error;
  std::filesystem::path directory = std::filesystem::read_symlink("/proc/self/exe", error);
  // The build tree sits inside (or beside) the source tree; walk up until bench/nn appears.
  for (; !error && directory.has_relative_path(); directory = directory.parent_path()) {
    const std::filesystem::path candidate = directory / "bench/nn/torch_peer.py";
    if (std::filesystem::exists(candidate)) return candidate.string();
  }
  if (std::filesystem::exists("bench/nn/torch_peer.py")) return "bench/nn/torch_peer.py";
  return "";
}

struct Case {
  const Network* network = nullptr;
  bool backward = false;
  int batch = 0;
  int threads = 1;
  double ours_ms = std::numeric_limits<double>::infinity();
  double torch_ms = std::numeric_limits<double>::infinity();
  double peak_ms = std::numeric_limits<double>::infinity();
  std::string peak_backend;
  double flops = 0;
  std::string torch_error;
};

// Buffers for one network at one batch: our MLP, and raw GEMM operands of the same shapes.
struct Workbench {
  mpyr::nn::Mlp<float> mlp;
  std::vector<float> input, d_output;
  std::vector<mpyr::nn::Tensor<float>> activations, weights;
  mpyr::nn::Tensor<float> scratch;

  Workbench(const Network& network, int batch) : mlp({network.sizes}) {
    mlp.init(1);
    mlp.reserve(batch);
    mpyr::nn::Random random(2);
    input.resize(static_cast<size_t>(batch) * network.sizes.front());
    d_output.resize(static_cast<size_t>(batch) * network.sizes.back());
    for (float& v : input) v = static_cast<float>(random.normal());
    for (float& v : d_output) v = static_cast<float>(random.normal());
    int widest = 0;
    for (size_t l = 0; l < network.sizes.size(); ++l) {
      activations.emplace_back(batch, network.sizes[l], 0.01f);
      widest = std::max(widest, network.sizes[l]);
      if (l + 1 < network.sizes.size())
        weights.emplace_back(network.sizes[l], network.sizes[l + 1], 0.01f);
    }
    scratch = mpyr::nn::Tensor<float>(std::max<int64_t>(batch, widest), widest, 0.0f);
  }

  // Forward alone is inference (PyTorch's side runs it under no_grad); forward+backward is a
  // training step that overwrites the gradients (PyTorch's side sets them to None first).
  void ours(int batch, bool backward) {
    if (!backward) {
      mlp.infer(input.data(), batch);
      return;
    }
    mlp.forward(input.data(), batch);
    mlp.backward(d_output.data(), nullptr, false);
  }

  // Exactly the GEMMs ours() issues, with no element-wise work: the backend's ceiling.
  void raw_gemms(int batch, bool backward) {
    const int layers = static_cast<int>(weights.size());
    for (int l = 0; l < layers; ++l) {
      const int in = static_cast<int>(weights[static_cast<size_t>(l)].rows());
      const int out = static_cast<int>(weights[static_cast<size_t>(l)].cols());
      mpyr::nn::gemm(Trans::No, Trans::No, batch, out, in, 1.0f,
                     activations[static_cast<size_t>(l)].data(), in,
                     weights[static_cast<size_t>(l)].data(), out, 0.0f,
                     activations[static_cast<size_t>(l) + 1].data(), out);
    }
    if (!backward) return;
    for (int l = layers - 1; l >= 0; --l) {
      const int in = static_cast<int>(weights[static_cast<size_t>(l)].rows());
      const int out = static_cast<int>(weights[static_cast<size_t>(l)].cols());
      mpyr::nn::gemm(
          Trans::Yes, Trans::No, in, out, batch, 1.0f, activations[static_cast<size_t>(l)].data(),
          in, activations[static_cast<size_t>(l) + 1].data(), out, 0.0f, scratch.data(), out);
      if (l > 0)
        mpyr::nn::gemm(Trans::No, Trans::Yes, batch, in, out, 1.0f,
                       activations[static_cast<size_t>(l) + 1].data(), out,
                       weights[static_cast<size_t>(l)].data(), out, 0.0f,
                       activations[static_cast<size_t>(l)].data(), in);
    }
  }
};

template <class F>
double time_ms(F&& run, int iterations) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < iterations; ++i) run();
  return 1e3 * mpyr::rl::seconds_since(start) / iterations;
}

std::string case_name(const Case& c) {
  return c.network->name + (c.backward ? "/forward_backward" : "/forward") + "/b" +
         std::to_string(c.batch) + "/t" + std::to_string(c.threads);
}

struct BenchOptions {
  bool json = false;
  std::string threads = "1,2", batches = "512,1024,4096", nets = "actor,decoder,compact";
  std::string modes = "both";
  int rounds = 3;
  double min_seconds = 0.2;
  bool no_torch = false;
  std::string python = "/usr/bin/python3";
  std::string torch_script;
  std::string gemm = std::string(mpyr::nn::gemm_backend().name);
};

int run_bench_nn(const BenchOptions& o) {
  const bool json = o.json;
  const std::vector<int> threads = split_ints("threads", o.threads, 1, 256);
  const std::vector<int> batches = split_ints("batches", o.batches, 1, 1 << 20);
  const std::vector<std::string> nets = split(o.nets);
  const std::string& modes = o.modes;
  const int rounds = o.rounds;
  const double min_seconds = o.min_seconds;
  const bool use_torch = !o.no_torch;
  const std::string& python = o.python;
  const std::string script = find_peer_script(o.torch_script);
  mpyr::nn::set_gemm_backend(o.gemm);

  std::vector<const Network*> networks;
  for (const std::string& name : nets) {
    auto found = std::find_if(kNetworks.begin(), kNetworks.end(),
                              [&](const Network& n) { return n.name == name; });
    if (found == kNetworks.end())
      throw mpyr::cli::UsageError("--nets: unknown network '" + name +
                                  "', expected actor, decoder or compact");
    networks.push_back(&*found);
  }
  if (use_torch && script.empty())
    throw std::runtime_error(
        "cannot find bench/nn/torch_peer.py above the executable; pass "
        "--torch-script PATH or --no-torch");
  std::unique_ptr<TorchPeer> peer;
  if (use_torch) peer = std::make_unique<TorchPeer>(python, script);

  const std::string chosen_backend(mpyr::nn::gemm_backend().name);
  std::vector<Case> cases;
  std::string torch_version, torch_blas;
  for (int thread_count : threads) {
    for (const Network* network : networks) {
      for (int batch : batches) {
        Workbench bench(*network, batch);
        for (bool backward : {false, true}) {
          if ((modes == "forward" && backward) || (modes == "forward_backward" && !backward))
            continue;
          Case c;
          c.network = network;
          c.backward = backward;
          c.batch = batch;
          c.threads = thread_count;
          c.flops = bench.mlp.forward_flops(batch) +
                    (backward ? bench.mlp.backward_flops(batch, false) : 0.0);
          mpyr::nn::set_num_threads(thread_count);
          mpyr::nn::set_gemm_backend(chosen_backend);
          // Warm-up call also sizes the iteration count to about min_seconds per measurement.
          const auto start = std::chrono::steady_clock::now();
          bench.ours(batch, backward);
          const double once = std::max(mpyr::rl::seconds_since(start), 1e-6);
          const int iterations = std::max(2, static_cast<int>(min_seconds / once));
          for (int round = 0; round < rounds; ++round) {
            mpyr::nn::set_gemm_backend(chosen_backend);
            c.ours_ms =
                std::min(c.ours_ms, time_ms([&] { bench.ours(batch, backward); }, iterations));
            if (peer) {
              const nlohmann::json request = {{"sizes", network->sizes},
                                              {"mode", backward ? "forward_backward" : "forward"},
                                              {"batch", batch},
                                              {"threads", thread_count},
                                              {"iterations", iterations}};
              const std::string reply = peer->ask(request.dump());
              const std::string ms = json_field(reply, "ms");
              if (!ms.empty()) {
                c.torch_ms = std::min(c.torch_ms, std::stod(ms));
                torch_version = json_field(reply, "torch");
                torch_blas = json_field(reply, "blas");
              } else {
                c.torch_error = reply.empty() ? "peer exited" : json_field(reply, "error");
              }
            }
            for (const mpyr::nn::GemmBackend& backend : mpyr::nn::gemm_backends()) {
              mpyr::nn::set_gemm_backend(backend.name);
              bench.raw_gemms(batch, backward);  // first call per backend pays JIT / packing setup
              const double ms = time_ms([&] { bench.raw_gemms(batch, backward); }, iterations);
              if (ms < c.peak_ms) {
                c.peak_ms = ms;
                c.peak_backend = std::string(backend.name);
              }
            }
          }
          mpyr::nn::set_gemm_backend(chosen_backend);
          if (!json) {
            std::printf(
                "%-34s ours %9.2f ms %6.1f GF/s | gemm peak %6.1f GF/s (%s) | torch %9.2f ms | "
                "torch/ours %.2f\n",
                case_name(c).c_str(), c.ours_ms, c.flops / c.ours_ms * 1e-6,
                c.flops / c.peak_ms * 1e-6, c.peak_backend.c_str(), c.torch_ms,
                c.torch_ms / c.ours_ms);
            std::fflush(stdout);
          }
          cases.push_back(c);
        }
      }
    }
  }
  mpyr::nn::set_num_threads(1);

  if (json) {
    std::ostringstream out;
    out.precision(6);
    out << "{\"gemm_backend\": \"" << chosen_backend << "\", \"rounds\": " << rounds
        << ", \"torch\": \"" << torch_version << "\", \"torch_blas\": \"" << torch_blas
        << "\", \"cases\": [";
    for (size_t i = 0; i < cases.size(); ++i) {
      const Case& c = cases[i];
      const bool has_torch = c.torch_ms != std::numeric_limits<double>::infinity();
      out << (i ? ",\n  " : "\n  ") << "{\"name\": \"" << case_name(c) << "\", \"network\": \""
          << c.network->name << "\", \"mode\": \"" << (c.backward ? "forward_backward" : "forward")
          << "\", \"batch\": " << c.batch << ", \"threads\": " << c.threads
          << ", \"ours_ms\": " << c.ours_ms << ", \"ours_gflops\": " << c.flops / c.ours_ms * 1e-6
          << ", \"gemm_peak_gflops\": " << c.flops / c.peak_ms * 1e-6
          << ", \"gemm_peak_backend\": \"" << c.peak_backend << "\", \"torch_ms\": ";
      if (has_torch)
        out << c.torch_ms << ", \"torch_over_ours\": " << c.torch_ms / c.ours_ms;
      else
        out << "null";
      if (!c.torch_error.empty()) out << ", \"torch_error\": \"" << c.torch_error << "\"";
      out << "}";
    }
    out << "\n]}\n";
    std::cout << out.str();
  }
  return 0;
}

mpyr::cli::Run setup(CLI::App& app) {
  namespace cli = mpyr::cli;
  auto o = std::make_shared<BenchOptions>();
  std::vector<std::string> backends;
  for (const auto& backend : mpyr::nn::gemm_backends()) backends.emplace_back(backend.name);
  cli::add_flag(app, "json", o->json, "print the results as one JSON object");
  cli::add_string(app, "threads", o->threads, "thread counts, each in [1, 256]", "N,...");
  cli::add_string(app, "batches", o->batches, "batch sizes, each in [1, 1048576]", "N,...");
  cli::add_string(app, "nets", o->nets, "networks: actor, decoder, compact", "NAME,...");
  cli::add_choice(app, "modes", o->modes, {"forward", "forward_backward", "both"},
                  "the passes timed");
  cli::add_int(app, "rounds", o->rounds, 1, 100, "interleaved rounds (the best counts)");
  cli::add_number(app, "min-time", o->min_seconds, 0.0, 60.0,
                  "seconds a measurement lasts at least");
  cli::add_flag(app, "no-torch", o->no_torch, "time no PyTorch peer");
  cli::add_string(app, "python", o->python, "the PyTorch peer's Python", "FILE");
  cli::default_text(
      cli::add_string(app, "torch-script", o->torch_script, "the peer script", "FILE"),
      "bench/nn/torch_peer.py above the executable");
  cli::add_choice(app, "gemm", o->gemm, backends, "the GEMM backend of our MLP");
  return [o](const cli::Invocation&) { return run_bench_nn(*o); };
}

const mpyr::cli::Registrar registrar(
    {"bench nn",
     "time nn MLP forward/backward against the best raw GEMM and PyTorch in the same run", setup});

}  // namespace
