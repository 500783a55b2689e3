// Test support: seeded mutation fuzzing of a parser. A Mutator derives inputs from valid seed files
// (byte flips, interesting integers written over fields, cuts, chunk copies, dictionary tokens,
// splices of two seeds); run_fuzz feeds each to the parser under a contract:
//   - the parser accepts the input and the result is consistent (the check returns ""), or
//   - it throws the parser's own error type with a message that names the source,
// and nothing else: any other exception, a crash (ASan in the asan preset), a parse slower than
// the CPU-time limit on three tries, or one that never returns (a watchdog aborts the process
// after a wall-clock limit, printing the input) fails the test.
// The number of inputs comes from MPYR_FUZZ_INPUTS (the long label sets 10^6) or the default.
#pragma once

#include <gtest/gtest.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/temp_files.hpp"

namespace mpyr::testing {

// How many inputs a fuzz test runs: MPYR_FUZZ_INPUTS when set (> 0), else `fallback`.
inline long fuzz_inputs(long fallback) {
  const char* text = std::getenv("MPYR_FUZZ_INPUTS");
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || n <= 0) {
    ADD_FAILURE() << "MPYR_FUZZ_INPUTS='" << text << "' is not a positive integer";
    return fallback;
  }
  return n;
}

// FNV-1a 64 (the checksum of our checkpoint, trajectory and motion-set files), for fix-ups that
// make a mutated file's checksum right again so the mutation reaches the fields behind it.
inline std::uint64_t fuzz_fnv1a64(const char* data, std::size_t size) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

class Mutator {
 public:
  // `tokens`: format words worth inserting (XML tags, keys, section names).
  Mutator(std::uint64_t seed, std::vector<std::string> tokens)
      : rng_(seed), tokens_(std::move(tokens)) {}

  // One input: a seed with 1-4 mutations (a splice with another seed among them).
  std::string mutate(const std::vector<std::string>& seeds) {
    std::string data = seeds[below(seeds.size())];
    const int count = 1 + static_cast<int>(below(4));
    for (int i = 0; i < count; ++i) mutate_once(data, seeds);
    return data;
  }

 private:
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }

  void mutate_once(std::string& d, const std::vector<std::string>& seeds) {
    static const std::uint64_t kIntegers[] = {
        0,          1,          2,      7,          0x7f,       0x80,       0xff,       0x100,
        0x7fff,     0x8000,     0xffff, 0x10000,    0x7fffffff, 0x80000000, 0xffffffff, 1ull << 32,
        1ull << 40, ~0ull >> 1, ~0ull,  1ull << 63, 1000000,    24,         69};
    static const char* const kText[] = {"-1",
                                        "0",
                                        "-0",
                                        "1e308",
                                        "1e999",
                                        "nan",
                                        "-inf",
                                        "inf",
                                        "4294967296",
                                        "2147483648",
                                        "99999999999999999999",
                                        "1e-320",
                                        "",
                                        "0x10",
                                        "1..2",
                                        "--3",
                                        "+",
                                        "3e",
                                        " ",
                                        "\"",
                                        "'",
                                        "\n",
                                        "\t",
                                        "\r\n",
                                        "<",
                                        ">",
                                        "/>",
                                        "&amp;",
                                        "=",
                                        "[",
                                        "]",
                                        "{",
                                        "}",
                                        ",",
                                        "#",
                                        "\\"};
    switch (below(10)) {
      case 0:  // flip one bit
        if (!d.empty()) d[below(d.size())] ^= static_cast<char>(1u << below(8));
        return;
      case 1:  // random byte
        if (!d.empty()) d[below(d.size())] = static_cast<char>(rng_());
        return;
      case 2: {  // an interesting little-endian integer over 1, 2, 4 or 8 bytes
        if (d.empty()) return;
        const std::uint64_t v = kIntegers[below(std::size(kIntegers))];
        const std::size_t width = std::size_t{1} << below(4);
        const std::size_t at = below(d.size());
        std::memcpy(d.data() + at, &v, std::min(width, d.size() - at));
        return;
      }
      case 3:  // cut at a random length
        d.resize(below(d.size() + 1));
        return;
      case 4: {  // erase a chunk
        if (d.empty()) return;
        const std::size_t at = below(d.size());
        d.erase(at, 1 + below(std::min<std::size_t>(64, d.size() - at)));
        return;
      }
      case 5: {  // copy a chunk elsewhere
        if (d.empty()) return;
        const std::size_t from = below(d.size()),
                          length = 1 + below(std::min<std::size_t>(64, d.size() - from));
        const std::string chunk = d.substr(from, length);
        d.insert(below(d.size() + 1), chunk);
        return;
      }
      case 6:  // a format token
        if (!tokens_.empty()) d.insert(below(d.size() + 1), tokens_[below(tokens_.size())]);
        return;
      case 7: {  // replace a run of digits (or insert) with an interesting number text
        const std::string value = kText[below(std::size(kText))];
        if (d.empty()) {
          d = value;
          return;
        }
        std::size_t at = below(d.size());
        while (at < d.size() && !(d[at] >= '0' && d[at] <= '9')) ++at;
        std::size_t end = at;
        while (end < d.size() &&
               ((d[end] >= '0' && d[end] <= '9') || d[end] == '.' || d[end] == 'e'))
          ++end;
        d.replace(std::min(at, d.size()), end - std::min(at, d.size()), value);
        return;
      }
      case 8: {  // splice: the head of this input, the tail of a seed
        const std::string& other = seeds[below(seeds.size())];
        const std::size_t head = below(d.size() + 1), tail = below(other.size() + 1);
        d = d.substr(0, head) + other.substr(tail);
        return;
      }
      default: {  // duplicate (up to 256 bytes of) the line around a position
        if (d.empty()) return;
        const std::size_t at = below(d.size());
        const std::size_t begin =
            d.rfind('\n', at) == std::string::npos ? 0 : d.rfind('\n', at) + 1;
        std::size_t end = d.find('\n', at);
        end = end == std::string::npos ? d.size() : end + 1;
        if (end - begin > 256) end = begin + 256;
        d.insert(begin, d.substr(begin, end - begin));
        return;
      }
    }
  }

  std::mt19937_64 rng_;
  std::vector<std::string> tokens_;
};

struct FuzzSpec {
  std::vector<std::string> seeds;  // valid inputs, each checked to parse first
  std::vector<std::string> tokens;
  std::uint64_t seed = 1;
  long inputs = 20'000;
  // Applied to about half of the inputs after mutation (e.g. a checksum made right again).
  std::function<void(std::string&)> fixup;
  // Parses the input; returns "" when the accepted result is consistent, else what is broken.
  // Throws on rejection.
  std::function<std::string(const std::string&)> parse;
  // Whether an exception is the parser's own rejection (type and message naming the source).
  std::function<bool(const std::exception&)> expected_error;
  double cpu_limit_ms = 250.0;  // per parse, on each of three tries
  double wall_limit_s = 30.0;   // one parse that does not return in this long aborts the run
};

struct FuzzResult {
  long accepted = 0, rejected = 0;
  double slowest_ms = 0.0;
};

namespace fuzz_detail {

inline double thread_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

inline std::string printable(const std::string& data, std::size_t limit = 2000) {
  std::string out;
  for (std::size_t i = 0; i < std::min(data.size(), limit); ++i) {
    const unsigned char c = static_cast<unsigned char>(data[i]);
    if (c == '\n' || (c >= 32 && c < 127)) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (data.size() > limit) out += "... (" + std::to_string(data.size()) + " bytes)";
  return out;
}

// Aborts the process (printing the input) when one parse does not return within the limit.
class Watchdog {
 public:
  explicit Watchdog(double limit_s) : limit_(limit_s), thread_([this] { watch(); }) {}
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  void begin(long index, const std::string* input) {
    std::lock_guard<std::mutex> lock(mutex_);
    index_ = index;
    input_ = input;
    started_ = std::chrono::steady_clock::now();
  }
  void end() {
    std::lock_guard<std::mutex> lock(mutex_);
    input_ = nullptr;
  }

 private:
  void watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
      wake_.wait_for(lock, std::chrono::milliseconds(200));
      if (input_ != nullptr &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >
              limit_) {
        std::fprintf(stderr, "fuzz: input %ld did not return within %.0f s (a hang):\n%s\n", index_,
                     limit_, printable(*input_).c_str());
        std::fflush(stderr);
        std::abort();
      }
    }
  }

  double limit_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  long index_ = -1;
  const std::string* input_ = nullptr;
  std::chrono::steady_clock::time_point started_;
  std::thread thread_;
};

// Writes a failing input where it can be found again.
inline std::string keep_input(const std::string& name, long index, const std::string& input) {
  const std::string path =
      temp_path("mpyr_fuzz", name + "_input_" + std::to_string(index) + ".bin");
  write_bytes(path, input);
  return path;
}

}  // namespace fuzz_detail

// Runs the spec; reports the first broken input through gtest (and keeps it in a file).
inline FuzzResult run_fuzz(const std::string& name, const FuzzSpec& spec) {
  using namespace fuzz_detail;
  FuzzResult result;
  for (std::size_t i = 0; i < spec.seeds.size(); ++i) {
    try {
      const std::string broken = spec.parse(spec.seeds[i]);
      if (!broken.empty()) {
        ADD_FAILURE() << name << ": seed " << i << " parses but is inconsistent: " << broken;
        return result;
      }
    } catch (const std::exception& error) {
      ADD_FAILURE() << name << ": seed " << i << " does not parse: " << error.what();
      return result;
    }
  }
  Mutator mutator(spec.seed, spec.tokens);
  std::mt19937_64 fixups(spec.seed ^ 0x9e3779b97f4a7c15ull);
  Watchdog watchdog(spec.wall_limit_s);
  for (long i = 0; i < spec.inputs; ++i) {
    std::string input = mutator.mutate(spec.seeds);
    if (spec.fixup && (fixups() & 1)) spec.fixup(input);
    double ms = 0.0;
    for (int attempt = 0; attempt < 3; ++attempt) {
      watchdog.begin(i, &input);
      const double t0 = thread_cpu_ms();
      std::string broken;
      bool rejected = false;
      try {
        broken = spec.parse(input);
      } catch (const std::exception& error) {
        if (!spec.expected_error(error)) {
          watchdog.end();
          ADD_FAILURE() << name << ": input " << i << " escaped as " << typeid(error).name() << ": "
                        << error.what() << "\nkept in " << keep_input(name, i, input) << "\n"
                        << printable(input);
          return result;
        }
        rejected = true;
      }
      ms = thread_cpu_ms() - t0;
      watchdog.end();
      if (!broken.empty()) {
        ADD_FAILURE() << name << ": input " << i << " was accepted but is inconsistent: " << broken
                      << "\nkept in " << keep_input(name, i, input) << "\n"
                      << printable(input);
        return result;
      }
      if (attempt == 0) ++(rejected ? result.rejected : result.accepted);
      // A slow parse is timed again: the input is to blame only if it is slow every time.
      if (ms <= spec.cpu_limit_ms) break;
      if (attempt == 2) {
        ADD_FAILURE() << name << ": input " << i << " took " << ms
                      << " ms of CPU on three tries (limit " << spec.cpu_limit_ms << ")\nkept in "
                      << keep_input(name, i, input);
        return result;
      }
    }
    result.slowest_ms = std::max(result.slowest_ms, ms);
  }
  std::printf("%s: %ld inputs, %ld accepted, %ld rejected, slowest parse %.2f ms\n", name.c_str(),
              spec.inputs, result.accepted, result.rejected, result.slowest_ms);
  return result;
}

// An error whose message starts with `source` (every parser here names its input first).
template <class Error>
std::function<bool(const std::exception&)> error_naming(const std::string& source) {
  return [source](const std::exception& error) {
    return dynamic_cast<const Error*>(&error) != nullptr &&
           std::string(error.what()).rfind(source, 0) == 0;
  };
}

}  // namespace mpyr::testing
