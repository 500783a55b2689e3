// Seeded mutation fuzzing of the BVH reader: >= 100,000 mutated variants of a small valid file.
// Every input must either parse into a consistent motion (which must also write and re-read) or
// throw MotionFileError; nothing else may escape, and no single parse may take long.
#include <gtest/gtest.h>

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "humanoid/bvh.hpp"
#include "humanoid/bvh_kinematics.hpp"
#include "humanoid/bvh_writer.hpp"
#include "tests/humanoid/bvh_samples.hpp"

namespace mpyr::humanoid {
namespace {

// Two roots, End Sites, spaces in a name, brace on the name line, mixed channel orders and counts.
const char* const kSeed =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
    "  JOINT Left Leg\n"
    "  {\n"
    "    OFFSET 1.5 -2 0.25\n"
    "    CHANNELS 3 Xrotation Zrotation Yrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 -3 0\n"
    "    }\n"
    "  }\n"
    "  JOINT Spine {\n"
    "    OFFSET 0 2 0\n"
    "    CHANNELS 2 Yrotation Xrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 1 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "ROOT Prop\n"
    "{\n"
    "  OFFSET 5 0 5\n"
    "  CHANNELS 1 Yposition\n"
    "}\n"
    "MOTION\n"
    "Frames: 3\n"
    "Frame Time: .0083333\n"
    "0 17 0 0 0 0 0 0 0 0 0 1\n"
    "1.5 17.2 -0.5 10 -20 30 5 6 7 8 9 1.25\n"
    "+2 1.7e1 -1 -90 0 90 45 0 -45 90 -90 0\n";

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::string mutate(std::string text) {
    const int count = 1 + static_cast<int>(below(3));
    for (int i = 0; i < count; ++i) text = mutate_once(std::move(text));
    return text;
  }

 private:
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }

  std::string mutate_once(std::string text) {
    static const char kBytes[] = {' ', '\n', '\r', '\t', '{', '}', '-', '+', '.', 'e', 'E', '0', '9', '\0',
                                  static_cast<char>(0xFF), 'n', 'a', 'i', 'f', ':', 'x'};
    static const char* const kNumbers[] = {"-1", "0", "-0", "1e308", "1e999", "nan", "-inf", "99999999999",
                                           "2147483648", "1e-320", "", "7", "1e7", "10000001", "0x10", "1..2",
                                           "--3", "+", "3e", "6"};
    static const char* const kTokens[] = {"{", "}", "JOINT X", "End Site", "CHANNELS 7", "ROOT", "MOTION",
                                          "Frames: 3", "OFFSET", "CHANNELS 3 Xrotation", "\n", "HIERARCHY", "Site"};
    std::vector<std::string> lines = test::split_lines(text);
    switch (below(9)) {
      case 0:
        if (!text.empty()) text[below(text.size())] ^= static_cast<char>(1u << below(8));
        return text;
      case 1:
        if (!text.empty()) text[below(text.size())] = kBytes[below(sizeof kBytes)];
        return text;
      case 2:
        return text.substr(0, below(text.size() + 1));
      case 3:
        if (!lines.empty()) {
          const std::size_t at = below(lines.size());
          lines.insert(lines.begin() + static_cast<long>(at), lines[at]);
        }
        return test::join_lines(lines);
      case 4:
        if (!lines.empty()) lines.erase(lines.begin() + static_cast<long>(below(lines.size())));
        return test::join_lines(lines);
      case 5:
        if (lines.size() > 1) std::swap(lines[below(lines.size())], lines[below(lines.size())]);
        return test::join_lines(lines);
      case 6: {
        // Replace the n-th number-looking token with an interesting value.
        std::vector<std::pair<std::size_t, std::size_t>> numbers;
        for (std::size_t i = 0; i < text.size();) {
          const char c = text[i];
          if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.') {
            std::size_t end = i;
            while (end < text.size() && text[end] != ' ' && text[end] != '\n') ++end;
            numbers.emplace_back(i, end - i);
            i = end;
          } else {
            ++i;
          }
        }
        if (numbers.empty()) return text;
        const auto [start, length] = numbers[below(numbers.size())];
        return text.replace(start, length, kNumbers[below(std::size(kNumbers))]);
      }
      case 7:
        return text.insert(below(text.size() + 1), std::string(" ") + kTokens[below(std::size(kTokens))] + " ");
      default: {
        if (text.empty()) return text;
        const std::size_t at = below(text.size());
        return text.erase(at, 1 + below(8));
      }
    }
  }

  std::mt19937_64 rng_;
};

// Checks what a successful parse promises; returns an empty string when all holds.
std::string check_parsed(const BvhMotion& m) {
  const BvhSkeleton& s = m.skeleton;
  if (s.joints.empty()) return "no joints";
  if (m.values.size() != static_cast<std::size_t>(m.frame_count) * static_cast<std::size_t>(s.channel_count))
    return "value count";
  int channels = 0;
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    if (s.joints[j].parent < -1 || s.joints[j].parent >= static_cast<int>(j)) return "parent order";
    if (s.joints[j].channel_start != channels) return "channel layout";
    channels += static_cast<int>(s.joints[j].channels.size());
  }
  if (channels != s.channel_count) return "channel count";
  for (const double v : m.values)
    if (!std::isfinite(v)) return "non-finite value";
  if (!(m.frame_time > 0.0)) return "frame time";
  if (m.frame_count > 0) {
    const BvhGlobalPose pose = bvh_forward_kinematics(s, m.frame(0));
    for (const Vec3& p : pose.joint_position)
      for (const double v : p)
        if (!std::isfinite(v)) return "non-finite forward kinematics";
  }
  // Whatever the reader accepts, the writer must write and the reader read back.
  const BvhMotion reread = parse_bvh(write_bvh(m), "<rewritten>");
  if (reread.skeleton.joints.size() != s.joints.size() || reread.frame_count != m.frame_count) return "rewrite";
  return {};
}

// CPU time of this thread, so a parse is not blamed for the time the shared machine preempted it.
double thread_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e3 * static_cast<double>(now.tv_sec) + 1e-6 * static_cast<double>(now.tv_nsec);
}

TEST(BvhFuzz, HundredThousandMutatedInputs) {
  constexpr int kInputs = 100'000;
  ASSERT_NO_THROW(parse_bvh(kSeed, "seed.bvh"));
  Mutator mutator(20240917);
  int parsed = 0, rejected = 0;
  double slowest_ms = 0.0;
  int slowest_input = -1;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kInputs; ++i) {
    const std::string input = mutator.mutate(kSeed);
    const double t0 = thread_cpu_ms();
    try {
      const BvhMotion m = parse_bvh(input, "fuzz.bvh");
      const std::string broken = check_parsed(m);
      ASSERT_TRUE(broken.empty()) << "input " << i << ": " << broken << "\n" << input;
      ++parsed;
    } catch (const MotionFileError& error) {
      const std::string message = error.what();
      ASSERT_EQ(message.rfind("fuzz.bvh:", 0), 0u) << message;
      ASSERT_GE(error.line(), 1) << message;
      ASSERT_NE(message.find("expected"), std::string::npos) << message;
      ++rejected;
    } catch (const std::exception& error) {
      FAIL() << "input " << i << ": escaped " << typeid(error).name() << ": " << error.what() << "\n" << input;
    }
    double ms = thread_cpu_ms() - t0;
    // A slow parse is timed again: the input is to blame only if it is slow every time, not when
    // the shared machine hiccuped once.
    for (int retry = 0; retry < 3 && ms > 2.0; ++retry) {
      const double t1 = thread_cpu_ms();
      try {
        parse_bvh(input, "fuzz.bvh");
      } catch (const MotionFileError&) {
      }
      ms = std::min(ms, thread_cpu_ms() - t1);
    }
    if (ms > slowest_ms) {
      slowest_ms = ms;
      slowest_input = i;
    }
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[fuzz] " << kInputs << " inputs: " << parsed << " parsed, " << rejected << " rejected, "
            << total_s << " s total, slowest parse " << slowest_ms << " ms CPU (input " << slowest_input << ")\n";
  EXPECT_EQ(parsed + rejected, kInputs);
  // Both outcomes must be common, or the mutations are not exercising the reader.
  EXPECT_GT(parsed, kInputs / 100);
  EXPECT_GT(rejected, kInputs / 2);
  // A small input parses in microseconds (tens under sanitizers); a hang or blow-up is far above.
  EXPECT_LT(slowest_ms, 50.0);
}

}  // namespace
}  // namespace mpyr::humanoid
