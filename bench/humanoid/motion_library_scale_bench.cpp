// The motion library at the paper's scale (issue 18): per control step of 4096 tracking envs,
// MotionLibrary::sample_starts for the envs that restart and sample_into of one reference frame
// for every env (TrackingTask's per-step use of the library), over synthetic sets of 10 and
// 10,000 clips of ~10 s (10,000 clips: ~28 h, AMASS-sized), each library built once; then the
// 10,000-clip set written to and read back from a motion-set file. The summary after the table
// gives the 10,000 / 10 ratios, also measured side by side (both sets alternately in one loop).
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "bench/humanoid/process_memory.hpp"
#include "bench/humanoid/scale_library.hpp"
#include "bench/humanoid/synthetic_motion_set.hpp"
#include "humanoid/file_io.hpp"
#include "humanoid/motion_set_file.hpp"

namespace mpyr::bench {
namespace {

using humanoid::MotionLibrary;

constexpr int kSets[] = {10, 10000};
constexpr int kLargeSet = 10000;
constexpr int kEnvs = 4096;
// Envs restarting per control step: 1 in 32 (a uniform start in a 10 s clip leaves 5 s, 150
// steps, on average: ~27 restarts per step without failures).
constexpr int kRestarts = 128;
constexpr double kControlDt = 1.0 / 30.0;
constexpr std::uint64_t kSeed = 7;

// ---- per control step ----

// (clip, time) of every env for successive control steps. random: a fresh uniform draw per step
// (every frame read is far from the last); tracking: each env advances by one control step from
// a drawn start and restarts on a new draw when its clip runs out, as TrackingTask's envs do.
class StepPairs {
 public:
  StepPairs(const MotionLibrary& library, bool random)
      : library_(library), random_(random), envs_(kEnvs), episodes_(kEnvs, 0) {
    std::iota(envs_.begin(), envs_.end(), 0);
    clips_.resize(kEnvs);
    times_.resize(kEnvs);
    library_.sample_starts(kSeed, envs_, episodes_, clips_, times_);
  }
  const std::vector<int>& envs() const { return envs_; }
  const std::vector<int>& clips() const { return clips_; }
  const std::vector<double>& times() const { return times_; }
  void advance() {
    if (random_) {
      for (std::uint64_t& episode : episodes_) ++episode;
      library_.sample_starts(kSeed, envs_, episodes_, clips_, times_);
      return;
    }
    for (std::size_t e = 0; e < envs_.size(); ++e) {
      times_[e] += kControlDt;
      if (times_[e] <= library_.duration(clips_[e])) continue;
      ++episodes_[e];
      library_.sample_starts(kSeed, std::span(&envs_[e], 1), std::span(&episodes_[e], 1),
                             std::span(&clips_[e], 1), std::span(&times_[e], 1));
    }
  }

 private:
  const MotionLibrary& library_;
  bool random_;
  std::vector<int> envs_, clips_;
  std::vector<std::uint64_t> episodes_;
  std::vector<double> times_;
};

void BM_BuildLibrary(benchmark::State& state, int clips) {
  const ScaleLibrary& s = scale_library(clips);  // built here on first use, once per process
  for (auto _ : state) state.SetIterationTime(s.build_seconds);
  const LibraryFootprint& f = s.footprint;
  state.counters["hours"] = f.hours;
  state.counters["frames"] = static_cast<double>(f.frames);
  state.counters["clip_B"] = benchmark::Counter(f.clip_bytes, {}, benchmark::Counter::kIs1024);
  state.counters["derived_B"] =
      benchmark::Counter(f.derived_bytes, {}, benchmark::Counter::kIs1024);
  state.counters["B_per_hour"] =
      benchmark::Counter(f.bytes_per_hour(), {}, benchmark::Counter::kIs1024);
  state.counters["rss_growth_B"] =
      benchmark::Counter(s.resident_growth, {}, benchmark::Counter::kIs1024);
}

void BM_SampleStarts(benchmark::State& state, int clips) {
  const MotionLibrary& library = *scale_library(clips).library;
  std::vector<int> envs(kRestarts), clip_out(kRestarts);
  std::vector<std::uint64_t> episodes(kRestarts);
  std::vector<double> time_out(kRestarts);
  constexpr int kSpacing = kEnvs / kRestarts;
  std::uint64_t step = 0;
  for (auto _ : state) {
    // another 1/32 of the envs restarts at every step
    for (int i = 0; i < kRestarts; ++i) {
      envs[static_cast<std::size_t>(i)] = i * kSpacing + static_cast<int>(step % kSpacing);
      episodes[static_cast<std::size_t>(i)] = step / kSpacing;
    }
    library.sample_starts(kSeed, envs, episodes, clip_out, time_out);
    benchmark::DoNotOptimize(clip_out.data());
    benchmark::DoNotOptimize(time_out.data());
    ++step;
  }
  state.counters["restarts"] = kRestarts;
}

void BM_SampleInto(benchmark::State& state, int clips, bool random) {
  const MotionLibrary& library = *scale_library(clips).library;
  StepPairs pairs(library, random);
  humanoid::MotionFrameBatch out;
  out.resize(kEnvs);
  for (auto _ : state) {
    library.sample_into(pairs.envs(), pairs.clips(), pairs.times(), out);
    benchmark::ClobberMemory();
    state.PauseTiming();
    pairs.advance();
    state.ResumeTiming();
  }
  state.counters["envs"] = kEnvs;
}

// Both sets in one loop, alternating which goes first, into the same batch: outside load and
// cache state hit both alike.
void BM_SampleIntoSideBySide(benchmark::State& state, bool random) {
  const MotionLibrary* libraries[] = {scale_library(kSets[0]).library.get(),
                                      scale_library(kSets[1]).library.get()};
  StepPairs pairs[] = {StepPairs(*libraries[0], random), StepPairs(*libraries[1], random)};
  humanoid::MotionFrameBatch out;
  out.resize(kEnvs);
  double seconds[2] = {0.0, 0.0};
  std::int64_t iteration = 0;
  for (auto _ : state) {
    double step_seconds = 0.0;
    for (int k = 0; k < 2; ++k) {
      const auto which = static_cast<std::size_t>((iteration + k) % 2);
      const auto start = std::chrono::steady_clock::now();
      libraries[which]->sample_into(pairs[which].envs(), pairs[which].clips(), pairs[which].times(),
                                    out);
      benchmark::ClobberMemory();
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      seconds[which] += elapsed;
      step_seconds += elapsed;
      pairs[which].advance();
    }
    state.SetIterationTime(step_seconds);
    ++iteration;
  }
  const double steps = static_cast<double>(std::max<std::int64_t>(iteration, 1));
  state.counters["small_us"] = 1e6 * seconds[0] / steps;
  state.counters["large_us"] = 1e6 * seconds[1] / steps;
  state.counters["ratio"] = seconds[0] > 0 ? seconds[1] / seconds[0] : 0.0;
}

// ---- the motion-set file of the 10,000 clips ----

std::string set_path() {
  return (std::filesystem::temp_directory_path() /
          ("mpyr_motion_library_scale_" + std::to_string(kLargeSet) + "_" +
           std::to_string(::getpid()) + ".motionset"))
      .string();
}

void file_counters(benchmark::State& state, std::size_t peak_growth) {
  const auto size = static_cast<std::int64_t>(std::filesystem::file_size(set_path()));
  state.SetBytesProcessed(state.iterations() * size);
  state.counters["file_B"] = benchmark::Counter(size, {}, benchmark::Counter::kIs1024);
  state.counters["peak_growth_B"] =
      benchmark::Counter(peak_growth, {}, benchmark::Counter::kIs1024);
}

// Peak resident memory above the start of `work`, after returning freed heap to the system (so
// that memory an earlier benchmark freed is not reused unseen).
template <class Work>
std::size_t peak_growth(Work&& work) {
  malloc_trim(0);
  reset_peak_resident();
  const std::size_t before = resident_bytes();
  work();
  const std::size_t peak = peak_resident_bytes();
  return peak > before ? peak - before : 0;
}

// whole_buffer: the whole file encoded in memory (encode_motion_set), then written in one go, as
// save_motion_set did before issue 18.
void BM_SaveMotionSet(benchmark::State& state, bool whole_buffer) {
  drop_scale_library(kLargeSet);  // ~14 GB that this benchmark does not need
  const humanoid::MotionSet set = synthetic_motion_set(humanoid_model(), kLargeSet);
  std::size_t growth = 0;
  for (auto _ : state) {
    growth = peak_growth([&] {
      if (!whole_buffer) return humanoid::save_motion_set(set_path(), set);
      const std::vector<unsigned char> bytes = humanoid::encode_motion_set(set);
      std::ofstream(set_path(), std::ios::binary | std::ios::trunc)
          .write(reinterpret_cast<const char*>(bytes.data()),
                 static_cast<std::streamsize>(bytes.size()));
    });
  }
  file_counters(state, growth);
}

// whole_file: the whole file read into memory (read_file_bytes), then decoded, as load_motion_set
// did before issue 18.
void BM_LoadMotionSet(benchmark::State& state, bool whole_file) {
  drop_scale_library(kLargeSet);
  if (!std::filesystem::exists(set_path()))
    humanoid::save_motion_set(set_path(), synthetic_motion_set(humanoid_model(), kLargeSet));
  std::size_t growth = 0;
  for (auto _ : state) {
    humanoid::MotionSet set;
    growth = peak_growth([&] {
      set = whole_file
                ? humanoid::decode_motion_set(
                      humanoid::read_file_bytes(set_path(), std::uint64_t{1} << 32), set_path())
                : humanoid::load_motion_set(set_path());
    });
    benchmark::DoNotOptimize(set.clips.data());
    state.PauseTiming();  // freeing the set is not reading it
    set = {};
    state.ResumeTiming();
  }
  file_counters(state, growth);
}

// ---- registration and summary ----

void register_benchmarks() {
  using benchmark::RegisterBenchmark;
  for (const int n : kSets) {
    const std::string set = "/clips:" + std::to_string(n);
    RegisterBenchmark(("BuildLibrary" + set).c_str(), BM_BuildLibrary, n)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kSecond);
  }
  for (const int n : kSets) {
    const std::string set = "/clips:" + std::to_string(n);
    RegisterBenchmark(("SampleStarts" + set).c_str(), BM_SampleStarts, n)
        ->Unit(benchmark::kMicrosecond);
    RegisterBenchmark(("SampleInto/random" + set).c_str(), BM_SampleInto, n, true)
        ->Unit(benchmark::kMillisecond);
    RegisterBenchmark(("SampleInto/tracking" + set).c_str(), BM_SampleInto, n, false)
        ->Unit(benchmark::kMillisecond);
  }
  RegisterBenchmark("SampleIntoSideBySide/random", BM_SampleIntoSideBySide, true)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  RegisterBenchmark("SampleIntoSideBySide/tracking", BM_SampleIntoSideBySide, false)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  for (const bool whole : {false, true}) {
    RegisterBenchmark(whole ? "SaveMotionSet/whole_buffer" : "SaveMotionSet/streaming",
                      BM_SaveMotionSet, whole)
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
    RegisterBenchmark(whole ? "LoadMotionSet/whole_file" : "LoadMotionSet/streaming",
                      BM_LoadMotionSet, whole)
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  }
}

// The console table, keeping each benchmark's last run (the median with repetitions).
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  SummaryReporter() : ConsoleReporter(OO_Tabular) {}  // no colour codes in logs
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      runs_[run.run_name.function_name] = run;
    }
  }
  bool ran(const std::string& name) const { return runs_.count(name) > 0; }
  // Seconds per iteration of `name`; 0 when it did not run.
  double seconds(const std::string& name) const {
    const auto it = runs_.find(name);
    return it == runs_.end() ? 0.0
                             : it->second.GetAdjustedRealTime() /
                                   benchmark::GetTimeUnitMultiplier(it->second.time_unit);
  }
  double counter(const std::string& name, const std::string& key) const {
    const auto it = runs_.find(name);
    if (it == runs_.end() || !it->second.counters.count(key)) return 0.0;
    return it->second.counters.at(key).value;
  }

 private:
  std::map<std::string, Run> runs_;
};

double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

void print_summary(const SummaryReporter& r) {
  const std::string small = "/clips:" + std::to_string(kSets[0]);
  const std::string large = "/clips:" + std::to_string(kSets[1]);
  for (const char* pairs : {"random", "tracking"}) {
    const std::string name = std::string("SampleInto/") + pairs;
    const std::string side = std::string("SampleIntoSideBySide/") + pairs;
    if (r.ran(name + small) && r.ran(name + large))
      std::printf(
          "summary: sample_into, %d envs, %s pairs: %.3f ms (10 clips) vs %.3f ms (10000 "
          "clips), ratio %.2f\n",
          kEnvs, pairs, 1e3 * r.seconds(name + small), 1e3 * r.seconds(name + large),
          ratio(r.seconds(name + large), r.seconds(name + small)));
    if (r.ran(side))
      std::printf("summary: sample_into side by side, %s pairs: %.3f ms vs %.3f ms, ratio %.2f\n",
                  pairs, 1e-3 * r.counter(side, "small_us"), 1e-3 * r.counter(side, "large_us"),
                  r.counter(side, "ratio"));
  }
  if (r.ran("SampleStarts" + small) && r.ran("SampleStarts" + large))
    std::printf("summary: sample_starts, %d restarting envs: %.2f us vs %.2f us, ratio %.2f\n",
                kRestarts, 1e6 * r.seconds("SampleStarts" + small),
                1e6 * r.seconds("SampleStarts" + large),
                ratio(r.seconds("SampleStarts" + large), r.seconds("SampleStarts" + small)));
  const std::string build = "BuildLibrary" + large;
  const double gib = 1024.0 * 1024.0 * 1024.0;
  if (r.ran(build))
    std::printf(
        "summary: library of 10000 clips: %.1f h, built in %.1f s; clip arrays %.2f GiB + derived "
        "%.2f GiB = %.0f MiB per hour of motion (resident growth %.2f GiB)\n",
        r.counter(build, "hours"), r.seconds(build), r.counter(build, "clip_B") / gib,
        r.counter(build, "derived_B") / gib, r.counter(build, "B_per_hour") / (1024.0 * 1024.0),
        r.counter(build, "rss_growth_B") / gib);
  for (const char* name : {"SaveMotionSet/streaming", "SaveMotionSet/whole_buffer",
                           "LoadMotionSet/streaming", "LoadMotionSet/whole_file"})
    if (r.ran(name))
      std::printf("summary: %s: %.2f s, file %.2f GiB, peak resident growth %.2f GiB\n", name,
                  r.seconds(name), r.counter(name, "file_B") / gib,
                  r.counter(name, "peak_growth_B") / gib);
}

}  // namespace
}  // namespace mpyr::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  mpyr::bench::register_benchmarks();
  mpyr::bench::SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  mpyr::bench::print_summary(reporter);
  std::error_code ignored;
  std::filesystem::remove(mpyr::bench::set_path(), ignored);
  benchmark::Shutdown();
  return 0;
}
