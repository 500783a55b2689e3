// Motion set file and library: exact file round trip, every kind of damaged file named with the
// file and the problem, hand-computed sampling (lerp, slerp, finite-difference velocities) of a
// synthetic clip, body frames against the skeleton's own kinematics, and weighted, counter-based
// start sampling.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "humanoid/motion_file_error.hpp"
#include "humanoid/motion_import.hpp"
#include "humanoid/motion_library.hpp"
#include "humanoid/motion_quality.hpp"
#include "humanoid/motion_set_file.hpp"
#include "motion_fixtures.hpp"

namespace mpyr::humanoid {
namespace {

using testing::humanoid_model;
using testing::humanoid_skeleton;

// Three frames at 30 Hz: the root moves 0.1 m along x per frame and turns 0.3 rad about z per
// frame; the left knee (hinge 3, L_Knee_x) bends 0.3 rad per frame; all else at rest.
MotionClip synthetic_clip(const std::string& name = "synthetic", double weight = 1.0) {
  MotionClip c;
  c.name = name;
  c.source = "<synthetic>";
  c.weight = weight;
  c.frame_count = 3;
  const Quat rest = humanoid_skeleton().rest_quat[0];
  for (int f = 0; f < 3; ++f) {
    for (double v : {0.1 * f, 0.0, 0.95}) c.root_position.push_back(v);
    const Quat q = quat_multiply(quat_from_axis_rotation(2, 0.3 * f), rest);
    c.root_rotation.insert(c.root_rotation.end(), q.begin(), q.end());
    for (int h = 0; h < kHingeCount; ++h) c.hinge_angle.push_back(h == 3 ? 0.3 * f : 0.0);
  }
  return c;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("mpyr_motion_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

TEST(MotionSetFile, RoundTripIsExactAndAtomic) {
  MotionSet set;
  set.clips = {synthetic_clip("a", 2.0), synthetic_clip("b", 0.5)};
  const std::string path = temp_path("roundtrip.motionset");
  save_motion_set(path, set);
  save_motion_set(path, set);  // replacing an existing file works too
  const MotionSet back = load_motion_set(path);
  ASSERT_EQ(back.clips.size(), 2u);
  EXPECT_EQ(back.clips[1].name, "b");
  EXPECT_EQ(back.clips[0].weight, 2.0);
  EXPECT_EQ(back.clips[0].hinge_angle, set.clips[0].hinge_angle);
  EXPECT_EQ(back.clips[1].root_rotation, set.clips[1].root_rotation);
  // Nothing but the file itself is left in the directory (the temporary was renamed).
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    EXPECT_EQ(entry.path().string().find(path + ".tmp"), std::string::npos) << entry.path();
  std::filesystem::remove(path);
}

std::string decode_error(const std::vector<unsigned char>& bytes) {
  try {
    decode_motion_set(bytes, "damaged.motionset");
  } catch (const MotionFileError& e) {
    EXPECT_EQ(e.file(), "damaged.motionset");
    return e.what();
  }
  return "no error";
}

TEST(MotionSetFile, DamagedFilesAreNamedWithTheProblem) {
  MotionSet set;
  set.clips = {synthetic_clip()};
  const std::vector<unsigned char> good = encode_motion_set(set);
  EXPECT_EQ(decode_motion_set(good, "x").clips.size(), 1u);

  std::vector<unsigned char> foreign(good);
  foreign[0] = 'P';
  EXPECT_NE(decode_error(foreign).find("expected a motion-set file (magic 'MPYRMSET')"), std::string::npos);
  const std::string text = "HIERARCHY\nROOT Hips\n";
  EXPECT_NE(decode_error({text.begin(), text.end()}).find("magic"), std::string::npos);

  std::vector<unsigned char> version(good);
  version[8] = 7;
  EXPECT_NE(decode_error(version).find("expected motion-set version 1, found 7"), std::string::npos);

  for (const std::size_t keep : {std::size_t{10}, std::size_t{40}, good.size() - 1})
    EXPECT_NE(decode_error({good.begin(), good.begin() + static_cast<long>(keep)}).find("truncated"), std::string::npos) << keep;

  std::vector<unsigned char> trailing(good);
  trailing.push_back(0);
  EXPECT_NE(decode_error(trailing).find("trailing bytes"), std::string::npos);

  std::vector<unsigned char> flipped(good);
  flipped[good.size() - 5] ^= 0x10;  // one bit inside the hinge angles
  EXPECT_NE(decode_error(flipped).find("checksum"), std::string::npos);
  EXPECT_NE(decode_error(flipped).find("corrupt"), std::string::npos);

  EXPECT_THROW(load_motion_set(temp_path("missing.motionset")), MotionFileError);
}

// save_motion_set and load_motion_set stream the file (no whole-file buffer): the file holds
// exactly encode_motion_set's bytes, and reading any damaged file gives decode_motion_set's result
// or error, a checksum mismatch before any decoding error.
TEST(MotionSetFile, StreamingMatchesTheInMemoryCodec) {
  MotionSet set;
  set.clips = {synthetic_clip("a", 2.0), synthetic_clip("b", 0.5)};
  const std::vector<unsigned char> good = encode_motion_set(set);
  const std::string path = temp_path("streaming.motionset");
  save_motion_set(path, set);
  {
    std::ifstream file(path, std::ios::binary);
    const std::vector<unsigned char> saved{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    EXPECT_EQ(saved, good);
  }
  const auto load_or_error = [&](const std::vector<unsigned char>& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    try {
      const MotionSet back = load_motion_set(path);
      return std::to_string(back.clips.size()) + " clips, " + back.clips.back().name;
    } catch (const MotionFileError& e) {
      EXPECT_EQ(e.file(), path);
      return std::string(e.what());
    }
  };
  const auto decode_or_error = [&](const std::vector<unsigned char>& bytes) {
    try {
      const MotionSet back = decode_motion_set(bytes, path);
      return std::to_string(back.clips.size()) + " clips, " + back.clips.back().name;
    } catch (const MotionFileError& e) {
      return std::string(e.what());
    }
  };
  std::vector<std::vector<unsigned char>> variants = {good, {}, {good.begin(), good.begin() + 5}};
  for (const std::size_t keep : {std::size_t{10}, std::size_t{40}, good.size() - 1}) variants.emplace_back(good.begin(), good.begin() + static_cast<long>(keep));
  for (const std::size_t at : {std::size_t{0}, std::size_t{8}, std::size_t{12}, std::size_t{20}, std::size_t{32}, std::size_t{40}, good.size() - 5}) {
    variants.push_back(good);
    variants.back()[at] ^= 0x10;
  }
  variants.push_back(good);
  variants.back().push_back(0);
  MotionSet negative;  // a decoding error under a valid checksum
  negative.clips = {synthetic_clip("a"), synthetic_clip("minus", -1.0)};
  variants.push_back(encode_motion_set(negative));
  std::vector<unsigned char> many_clips = encode_motion_set(negative);
  many_clips[14] = 0x20;  // clip count 2^21 + 2, checksum still valid
  variants.push_back(many_clips);
  for (std::size_t i = 0; i < variants.size(); ++i) EXPECT_EQ(load_or_error(variants[i]), decode_or_error(variants[i])) << "variant " << i;
  EXPECT_EQ(load_or_error(good), "2 clips, b");
  EXPECT_NE(load_or_error(variants[variants.size() - 2]).find("expected a positive weight"), std::string::npos);
  EXPECT_NE(load_or_error(variants.back()).find("at most 2^20 clips"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(MotionLibrary, SamplesHandComputedValues) {
  MotionSet set;
  set.clips = {synthetic_clip()};
  const MotionLibrary library(set, humanoid_model());
  EXPECT_NEAR(library.duration(0), 2.0 / 30.0, 1e-15);
  MotionFrameBatch out;
  // Two envs: halfway between frames 0 and 1, and past the end (clamped to frame 2).
  const std::vector<int> clips = {0, 0};
  const std::vector<double> times = {1.0 / 60.0, 5.0};
  library.sample(clips, times, out);
  EXPECT_NEAR(out.at(out.hinge_angle, 3, 0), 0.15, 1e-12);
  EXPECT_NEAR(out.at(out.hinge_angle, 3, 1), 0.6, 1e-12);
  EXPECT_NEAR(out.at(out.hinge_velocity, 3, 0), 9.0, 1e-9);  // 0.3 rad per 1/30 s, central difference
  EXPECT_NEAR(out.at(out.body_position, 0, 0), 0.05, 1e-12);  // Pelvis x
  EXPECT_NEAR(out.at(out.body_position, 2, 0), 0.95, 1e-12);
  EXPECT_NEAR(out.at(out.body_linear_velocity, 0, 0), 3.0, 1e-9);
  EXPECT_NEAR(out.at(out.body_angular_velocity, 2, 0), 9.0, 1e-9);  // 0.3 rad / (1/30 s) about z
  EXPECT_NEAR(out.at(out.body_angular_velocity, 0, 0), 0.0, 1e-9);
  // Root rotation halfway: 0.15 rad about z on top of the rest rotation (slerp).
  const Quat expected = quat_multiply(quat_from_axis_rotation(2, 0.15), humanoid_skeleton().rest_quat[0]);
  const Quat got = {out.at(out.body_rotation, 0, 0), out.at(out.body_rotation, 1, 0), out.at(out.body_rotation, 2, 0),
                    out.at(out.body_rotation, 3, 0)};
  EXPECT_LT(quat_angle_between(got, expected), 1e-9);
  // At a frame time the body frames are the skeleton's own kinematics of the same pose.
  library.sample(std::vector<int>{0}, std::vector<double>{2.0 / 30.0}, out);
  std::vector<Quat> joints(kSmplJointCount - 1, quat_identity());
  joints[1] = quat_from_axis_rotation(0, 0.6);
  const SmplPose pose = smpl_forward_kinematics(humanoid_skeleton(), {0.2, 0.0, 0.95},
                                                quat_multiply(quat_from_axis_rotation(2, 0.6), humanoid_skeleton().rest_quat[0]), joints);
  for (int b = 0; b < kSmplJointCount; ++b)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(out.at(out.body_position, 3 * b + k, 0), pose.position[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)], 1e-12)
          << b;
  // The ankle below the bent knee moves; its end-frame velocity is the one-sided difference.
  const auto& lib_frames = library.frames(0);
  const double ankle_dx = lib_frames.body_position[(2 * kSmplJointCount + 3) * 3 + 1] - lib_frames.body_position[(1 * kSmplJointCount + 3) * 3 + 1];
  EXPECT_NEAR(out.at(out.body_linear_velocity, 3 * 3 + 1, 0), 30.0 * ankle_dx, 1e-9);
}

// sample() slerps along arcs precomputed per frame pair; it must agree with quat_slerp of the
// two neighbouring frames at times between, on and past the frames; sampling envs one at a time
// into a batch (sample_into) must give the same batch, and sampling the root and hinges only the
// same numbers for those.
TEST(MotionLibrary, SampledRotationsAreTheSlerpOfNeighbouringFrames) {
  const MotionLibrary library(load_motion_set(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu.motionset"), humanoid_model());
  std::vector<int> clips;
  std::vector<double> times;
  for (int c = 0; c < library.clip_count(); ++c) {
    for (double u : {0.0, 0.013, 0.25, 0.5, 0.77, 0.999, 1.0, 1.5}) {
      clips.push_back(c);
      times.push_back(u * library.duration(c));
    }
  }
  MotionFrameBatch out, one;
  library.sample(clips, times, out);
  one.resize(static_cast<int>(clips.size()));
  double worst = 0;
  for (int e = 0; e < out.num_envs; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    library.sample_into(std::vector<int>{e}, std::vector<int>{clips[ue]}, std::vector<double>{times[ue]}, one);
    const MotionLibrary::Frames& fr = library.frames(clips[ue]);
    const int last = fr.clip.frame_count - 1;
    const double at = std::clamp(times[ue] * fr.clip.fps, 0.0, static_cast<double>(last));
    const int i0 = std::min(static_cast<int>(at), last), i1 = std::min(i0 + 1, last);
    for (int b = 0; b < kSmplJointCount; ++b) {
      const auto frame_quat = [&](int f) {
        const double* q = &fr.body_rotation[(static_cast<std::size_t>(f) * kSmplJointCount + static_cast<std::size_t>(b)) * 4];
        return Quat{q[0], q[1], q[2], q[3]};
      };
      const Quat expected = quat_slerp(frame_quat(i0), frame_quat(i1), at - i0);
      for (int k = 0; k < 4; ++k) {
        worst = std::max(worst, std::abs(out.at(out.body_rotation, 4 * b + k, e) - expected[static_cast<std::size_t>(k)]));
        EXPECT_EQ(one.at(one.body_rotation, 4 * b + k, e), out.at(out.body_rotation, 4 * b + k, e));
      }
    }
    for (int c = 0; c < 3 * kSmplJointCount; ++c) EXPECT_EQ(one.at(one.body_position, c, e), out.at(out.body_position, c, e));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(one.body_rotation, out.body_rotation);
  EXPECT_EQ(one.body_angular_velocity, out.body_angular_velocity);
  EXPECT_EQ(one.hinge_velocity, out.hinge_velocity);
  EXPECT_THROW(library.sample_into(std::vector<int>{out.num_envs}, std::vector<int>{0}, std::vector<double>{0.0}, one), std::out_of_range);

  // Only what a reference state needs: hinges and the Pelvis, the same numbers; the rest untouched.
  MotionFrameBatch root;
  root.resize(out.num_envs);
  std::vector<int> envs(clips.size());
  for (int e = 0; e < out.num_envs; ++e) envs[static_cast<std::size_t>(e)] = e;
  library.sample_into(envs, clips, times, root, MotionLibrary::Fields::root_and_hinges);
  EXPECT_EQ(root.hinge_angle, out.hinge_angle);
  EXPECT_EQ(root.hinge_velocity, out.hinge_velocity);
  for (int e = 0; e < out.num_envs; ++e) {
    for (int c = 0; c < 4 * kSmplJointCount; ++c)
      EXPECT_EQ(root.at(root.body_rotation, c, e), c < 4 ? out.at(out.body_rotation, c, e) : 0.0);
    for (int c = 0; c < 3 * kSmplJointCount; ++c) {
      EXPECT_EQ(root.at(root.body_position, c, e), c < 3 ? out.at(out.body_position, c, e) : 0.0);
      EXPECT_EQ(root.at(root.body_linear_velocity, c, e), c < 3 ? out.at(out.body_linear_velocity, c, e) : 0.0);
      EXPECT_EQ(root.at(root.body_angular_velocity, c, e), c < 3 ? out.at(out.body_angular_velocity, c, e) : 0.0);
    }
  }
}

TEST(MotionLibrary, StartsFollowWeightsAndAreCounterBased) {
  MotionSet set;
  set.clips = {synthetic_clip("light", 1.0), synthetic_clip("heavy", 3.0)};
  const MotionLibrary library(set, humanoid_model());
  const int n = 20000;
  std::vector<int> envs(n), clips(n);
  std::vector<std::uint64_t> episodes(n, 4);
  std::vector<double> times(n);
  for (int e = 0; e < n; ++e) envs[static_cast<std::size_t>(e)] = e;
  library.sample_starts(7, envs, episodes, clips, times);
  int heavy = 0;
  for (int e = 0; e < n; ++e) {
    heavy += clips[static_cast<std::size_t>(e)] == 1;
    EXPECT_GE(times[static_cast<std::size_t>(e)], 0.0);
    EXPECT_LT(times[static_cast<std::size_t>(e)], library.duration(clips[static_cast<std::size_t>(e)]));
  }
  EXPECT_NEAR(heavy / static_cast<double>(n), 0.75, 0.015);  // 3 sigma is 0.009
  // Env 123 alone gives what it got in the batch; another episode or seed gives other draws.
  std::vector<int> one_clip(1);
  std::vector<double> one_time(1);
  library.sample_starts(7, std::vector<int>{123}, std::vector<std::uint64_t>{4}, one_clip, one_time);
  EXPECT_EQ(one_clip[0], clips[123]);
  EXPECT_EQ(one_time[0], times[123]);
  library.sample_starts(7, std::vector<int>{123}, std::vector<std::uint64_t>{5}, one_clip, one_time);
  EXPECT_NE(one_time[0], times[123]);

  // Given weights replace the library's: the library's own weights give the same draws, a zero
  // weight is never drawn, and bad weights are refused.
  std::vector<int> reweighted(n);
  std::vector<double> retimed(n);
  library.sample_starts(7, envs, episodes, library.start_weights(std::vector<double>{1.0, 3.0}), reweighted, retimed);
  EXPECT_EQ(reweighted, clips);
  EXPECT_EQ(retimed, times);
  library.sample_starts(7, envs, episodes, library.start_weights(std::vector<double>{2.0, 0.0}), reweighted, retimed);
  EXPECT_EQ(std::count(reweighted.begin(), reweighted.end(), 1), 0);
  for (int e = 0; e < n; ++e) EXPECT_LT(retimed[static_cast<std::size_t>(e)], library.duration(0));
  library.sample_starts(7, envs, episodes, library.start_weights(std::vector<double>{1.0, 1.0}), reweighted, retimed);
  EXPECT_NEAR(std::count(reweighted.begin(), reweighted.end(), 1) / static_cast<double>(n), 0.5, 0.015);
  for (const std::vector<double>& bad :
       {std::vector<double>{1.0}, std::vector<double>{1.0, -1.0}, std::vector<double>{0.0, 0.0},
        std::vector<double>{1.0, std::nan("")}})
    EXPECT_THROW(library.start_weights(bad), std::invalid_argument);
}

TEST(MotionImport, ResamplesToTheCommonRateWithoutExtrapolating) {
  const RetargetedMotion& source = testing::retargeted_clip("07_01");  // 120 Hz
  const RetargetedMotion at30 = resample_motion(source, 30.0);
  const double duration = (source.frame_count - 1) * source.frame_time;
  EXPECT_EQ(at30.frame_count, static_cast<int>(std::floor(duration * 30 + 1e-9)) + 1);
  // Every 4th source frame is an output frame (120 / 30). Not exactly: the file's frame time
  // 0.0083333 s is rounded, so output k lies 4k (1 + 4e-6) frames in, a few 1e-6 rad away; a
  // frame off by one would be ~1e-2 rad away.
  for (int k = 0; k < at30.frame_count; k += 7) {
    EXPECT_LT(quat_angle_between(at30.root_rotation[static_cast<std::size_t>(k)], source.root_rotation[static_cast<std::size_t>(4 * k)]), 1e-4);
    EXPECT_LT(quat_angle_between(at30.joints(k)[1], source.joints(4 * k)[1]), 1e-4);
  }
  const MotionClip clip = clip_from_motion(at30, "07_01");
  EXPECT_DOUBLE_EQ(clip.fps, 30.0);
  EXPECT_EQ(clip.hinge_angle.size(), static_cast<std::size_t>(clip.frame_count) * kHingeCount);
}

// The shipped default set loads, holds every bundled clip, and passes the plausibility
// checks (motion_plausibility_test.cpp runs them on a fresh import; this one catches a stale file).
TEST(BundledMotionSet, LoadsWithoutPenetrationAndWithHumanoidBones) {
  const MotionLibrary library(load_motion_set(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu.motionset"), humanoid_model());
  ASSERT_EQ(library.clip_count(), static_cast<int>(testing::bundled_clip_names().size()));
  for (int c = 0; c < library.clip_count(); ++c) {
    EXPECT_DOUBLE_EQ(library.clip(c).fps, 30.0);
    const ClipQuality q = clip_quality(library, c, humanoid_model());
    EXPECT_GE(q.lowest_point, -0.02) << q.name << ": " << q.lowest_body << " at frame " << q.lowest_frame;
    EXPECT_LT(q.bone_length_error_max, 1e-9) << q.name;
    EXPECT_LE(q.contact_height_max, 0.02) << q.name << ": stance foot above the floor";
    // every clip stands on the floor somewhere; the runs have flight phases (09_03: 18 % of frames)
    EXPECT_GT(q.contact_fraction, 0.15) << q.name;
  }
}

// The quality report flags the glitches data/motions/cmu/README-extra.md lists, at their frames
// (library frame = kept BVH frame - 1: the rest-pose frame 0 is dropped), and none in 132_19,
// which that scan found clean.
TEST(BundledMotionSet, TheQualityReportFlagsTheListedGlitches) {
  const MotionLibrary library(load_motion_set(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu.motionset"), humanoid_model());
  const auto quality_of = [&](const std::string& name) {
    for (int c = 0; c < library.clip_count(); ++c)
      if (library.clip(c).name == name) return clip_quality(library, c, humanoid_model());
    ADD_FAILURE() << "no clip " << name;
    return ClipQuality{};
  };
  struct Glitch {
    const char* clip;
    const char* body;
    int frame;  // the jump from this library frame to the next
  };
  // 16_29 kept frame 27: the LeftFoot flip (51 deg); 16_51 kept frame 32: LeftFoot 31 deg;
  // 16_53 kept frame 4: RightToeBase 38.8 deg; 16_33 kept frames 4-5: the left thumb spike (L_Hand)
  for (const Glitch g : {Glitch{"16_29", "L_Ankle", 25}, Glitch{"16_51", "L_Ankle", 30}, Glitch{"16_53", "R_Toe", 2},
                         Glitch{"16_33", "L_Hand", 3}}) {
    const ClipQuality q = quality_of(g.clip);
    EXPECT_GT(q.rotation_jumps, 0) << g.clip;
    EXPECT_GT(q.rotation_jump_max, kRotationJumpThreshold) << g.clip;
    EXPECT_EQ(q.rotation_jump_body, g.body) << g.clip;
    EXPECT_EQ(q.rotation_jump_frame, g.frame) << g.clip;
  }
  const ClipQuality clean = quality_of("132_19");
  EXPECT_EQ(clean.rotation_jumps, 0);
  EXPECT_LT(clean.rotation_jump_max, kRotationJumpThreshold);
}

}  // namespace
}  // namespace mpyr::humanoid
