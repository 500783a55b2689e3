// write_synthetic_motion_set --clips N --out FILE [--seed S] [--grounded 0|1]: writes
// synthetic_motion_set(N) as a motion-set file (grounded by default), e.g. for timing
// `mpyr eval tracking --motions FILE` over thousands of clips.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "bench/humanoid/synthetic_motion_set.hpp"
#include "humanoid/motion_set_file.hpp"

int main(int argc, char** argv) {
  int clips = 0;
  std::string out;
  std::uint64_t seed = mpyr::bench::kSyntheticSeed;
  bool grounded = true;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i], value = argv[i + 1];
    if (option == "--clips")
      clips = std::atoi(value.c_str());
    else if (option == "--out")
      out = value;
    else if (option == "--seed")
      seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (option == "--grounded")
      grounded = value != "0";
    else
      clips = 0, out.clear(), i = argc;
  }
  if (clips < 1 || out.empty() || argc % 2 == 0) {
    std::fprintf(stderr, "usage: %s --clips N --out FILE [--seed S (%llu)] [--grounded 0|1 (1)]\n",
                 argv[0], static_cast<unsigned long long>(mpyr::bench::kSyntheticSeed));
    return 2;
  }
  try {
    const mpyr::humanoid::MotionSet set =
        mpyr::bench::synthetic_motion_set(mpyr::bench::humanoid_model(), clips, seed, grounded);
    double seconds = 0.0;
    for (const mpyr::humanoid::MotionClip& clip : set.clips) seconds += clip.duration();
    mpyr::humanoid::save_motion_set(out, set);
    std::printf("%s: %d clips, %.2f h of motion, %llu bytes\n", out.c_str(), clips,
                seconds / 3600.0, static_cast<unsigned long long>(std::filesystem::file_size(out)));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_synthetic_motion_set: %s\n", e.what());
    return 1;
  }
  return 0;
}
