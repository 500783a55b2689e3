// Mutation fuzzing of every parser of an input file (tests/support/fuzz.hpp): MJCF, BVH, AMASS
// .npz and .npy, the motion-set file, checkpoints, trajectories, and the configuration files (PPO,
// distillation, retargeting). Each input is accepted into a consistent result or rejected with the
// parser's own error naming the source; no other exception, crash, sanitizer report or hang.
// The default suite runs 20,000 inputs per parser (MPYR_FUZZ_INPUTS; the long label runs 10^6,
// also under the asan preset).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "engine/mjcf_loader.hpp"
#include "engine/trajectory.hpp"
#include "humanoid/bvh.hpp"
#include "humanoid/motion_file_error.hpp"
#include "humanoid/motion_set_file.hpp"
#include "humanoid/npy.hpp"
#include "humanoid/npz.hpp"
#include "humanoid/retarget_config.hpp"
#include "nn/checkpoint.hpp"
#include "pyramid/distill_config.hpp"
#include "rl/ppo_config.hpp"
#include "tests/humanoid/npz_fixture.hpp"
#include "tests/support/fuzz.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr {
namespace {

using testing::error_naming;
using testing::FuzzSpec;
using testing::run_fuzz;

std::string source_file(const std::string& relative) {
  return testing::read_bytes(std::string(MPYR_SOURCE_DIR) + "/" + relative);
}

std::string as_string(const std::vector<unsigned char>& bytes) {
  return std::string(bytes.begin(), bytes.end());
}

std::span<const unsigned char> as_span(const std::string& bytes) {
  return {reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()};
}

// Overwrites the trailing FNV-1a 64 of everything before it (checkpoint and trajectory files).
void fix_trailing_checksum(std::string& data) {
  if (data.size() < 8) return;
  const std::uint64_t hash = testing::fuzz_fnv1a64(data.data(), data.size() - 8);
  std::memcpy(data.data() + data.size() - 8, &hash, 8);
}

long inputs() { return testing::fuzz_inputs(20'000); }

// ---- MJCF ----------------------------------------------------------------------------------

const char* const kSmallMjcf = R"(<mujoco model="fuzz">
  <compiler angle="degree"/>
  <option timestep="0.00833333" gravity="0 0 -9.81"/>
  <default>
    <joint damping="1" armature="0.01" limited="true" range="-90 90"/>
    <geom density="1000" friction="1 0.005 0.0001" condim="3"/>
    <default class="limb"><geom type="capsule" size="0.04"/><joint user="100 10 0 80"/></default>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1"/>
    <body name="torso" pos="0 0 1" euler="0 0 30">
      <freejoint name="root"/>
      <geom name="chest" type="box" size="0.1 0.15 0.2"/>
      <inertial pos="0 0 0" mass="5" diaginertia="0.1 0.1 0.1"/>
      <body name="arm" childclass="limb" pos="0 0.2 0" quat="1 0 0 0">
        <joint name="shoulder" type="hinge" axis="1 0 0"/>
        <geom fromto="0 0 0 0 0.3 0"/>
        <body name="hand" pos="0 0.35 0">
          <joint name="wrist" axis="0 0 1" range="-45 45"/>
          <geom name="fist" type="sphere" size="0.05" contype="1" conaffinity="1"/>
        </body>
      </body>
    </body>
  </worldbody>
  <contact><exclude body1="torso" body2="arm"/></contact>
  <actuator>
    <motor name="m_shoulder" joint="shoulder" gear="2"/>
    <motor name="m_wrist" joint="wrist"/>
  </actuator>
</mujoco>
)";

std::string check_model(const engine::Model& m) {
  if (m.nbody() < 1) return "no bodies";
  for (int b = 0; b < m.nbody(); ++b)
    if (!std::isfinite(m.body_mass[b]) || m.body_mass[b] < 0.0) return "body mass";
  return {};
}

TEST(ParserFuzz, Mjcf) {
  FuzzSpec spec;
  spec.seeds = {kSmallMjcf, source_file("assets/strike_target.xml")};
  spec.tokens = {"<body>",
                 "</body>",
                 "<geom/>",
                 "<joint/>",
                 "<freejoint/>",
                 "<default>",
                 "</default>",
                 " class=\"limb\"",
                 " type=\"box\"",
                 " size=\"0 0 0\"",
                 " pos=\"1 2\"",
                 " quat=\"0 0 0 0\"",
                 " fromto=\"0 0 0 0 0 0\"",
                 " range=\"1 -1\"",
                 " mass=\"0\"",
                 " axis=\"0 0 0\"",
                 "<include file=\"x\"/>",
                 "<!--",
                 "-->",
                 "<![CDATA[",
                 "&lt;",
                 " childclass=\"none\"",
                 " joint=\"shoulder\""};
  spec.seed = 11;
  spec.inputs = inputs();
  spec.parse = [](const std::string& xml) {
    return check_model(engine::load_mjcf_string(xml, "fuzz.xml"));
  };
  spec.expected_error = error_naming<engine::MjcfError>("fuzz.xml");
  run_fuzz("mjcf", spec);
}

// ---- BVH -----------------------------------------------------------------------------------

const char* const kSmallBvh =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation "
    "Yrotation "
    "Xrotation\n  JOINT Leg\n  {\n    OFFSET 1.5 -2 0.25\n    CHANNELS 3 Xrotation Zrotation "
    "Yrotation\n"
    "    End Site\n    {\n      OFFSET 0 -3 0\n    }\n  }\n}\nMOTION\nFrames: 2\nFrame Time: "
    ".0083333\n"
    "0 17 0 0 0 0 0 0 0\n1.5 17.2 -0.5 10 -20 30 5 6 7\n";

// A real CMU file's hierarchy with only its first `frames` frames.
std::string first_frames(const std::string& bvh, int frames) {
  const std::size_t motion = bvh.find("MOTION");
  std::size_t at = bvh.find("Frame Time:", motion);
  at = bvh.find('\n', at) + 1;
  std::string out =
      bvh.substr(0, motion) + "MOTION\nFrames: " + std::to_string(frames) + "\n" +
      bvh.substr(bvh.find("Frame Time:", motion), at - bvh.find("Frame Time:", motion));
  for (int f = 0; f < frames; ++f) {
    const std::size_t end = bvh.find('\n', at) + 1;
    out += bvh.substr(at, end - at);
    at = end;
  }
  return out;
}

TEST(ParserFuzz, Bvh) {
  FuzzSpec spec;
  spec.seeds = {kSmallBvh, first_frames(source_file("data/motions/cmu/07_01.bvh"), 2)};
  spec.tokens = {
      "JOINT X\n{\n", "}\n",          "End Site\n", "CHANNELS 7 ", "ROOT R\n",   "MOTION\n",
      "Frames: ",     "Frame Time: ", "OFFSET ",    "HIERARCHY\n", "Xrotation ", "Zposition "};
  spec.seed = 12;
  spec.inputs = inputs();
  spec.parse = [](const std::string& text) {
    const humanoid::BvhMotion m = humanoid::parse_bvh(text, "fuzz.bvh");
    if (m.values.size() !=
        static_cast<size_t>(m.frame_count) * static_cast<size_t>(m.skeleton.channel_count))
      return std::string("value count");
    return std::string();
  };
  spec.expected_error = error_naming<humanoid::MotionFileError>("fuzz.bvh");
  run_fuzz("bvh", spec);
}

// ---- AMASS .npz and .npy --------------------------------------------------------------------

TEST(ParserFuzz, Npy) {
  FuzzSpec spec;
  spec.seeds = {
      as_string(humanoid::test::npy("<f8", {3, 4}, humanoid::test::fixture_values(3, 4))),
      as_string(humanoid::test::npy("<f4", {2, 3}, humanoid::test::fixture_values(2, 3), 2)),
      as_string(humanoid::test::npy("<f8", {1}, {120.0}))};
  spec.tokens = {
      "'descr': '<f4', ", "'fortran_order': True, ", "'shape': (), ", "(1, 2, 3)", "{", "}", "'"};
  spec.seed = 13;
  spec.inputs = inputs();
  spec.parse = [](const std::string& bytes) {
    const humanoid::NpyArray a = humanoid::parse_npy(as_span(bytes), "fuzz.npy");
    std::size_t count = 1;
    for (const std::int64_t d : a.shape) count *= static_cast<std::size_t>(d);
    return count == a.data.size() ? std::string() : std::string("element count");
  };
  spec.expected_error = error_naming<humanoid::MotionFileError>("fuzz.npy");
  run_fuzz("npy", spec);
}

TEST(ParserFuzz, AmassNpz) {
  FuzzSpec spec;
  spec.seeds = {
      as_string(humanoid::test::zip(humanoid::test::amass_members(2, 72, "<f4", false, false))),
      as_string(humanoid::test::zip(humanoid::test::amass_members(2, 156, "<f8", true, true)))};
  spec.tokens = {"PK\x03\x04", "PK\x01\x02", "PK\x05\x06", "poses.npy", "trans.npy"};
  spec.seed = 14;
  spec.inputs = inputs();
  spec.parse = [](const std::string& bytes) {
    const humanoid::AmassMotion m = humanoid::parse_amass_npz(
        std::vector<unsigned char>(bytes.begin(), bytes.end()), "fuzz.npz");
    if (m.poses.size() != static_cast<size_t>(m.frame_count) * static_cast<size_t>(m.pose_width))
      return std::string("pose count");
    if (m.trans.size() != static_cast<size_t>(m.frame_count) * 3)
      return std::string("translation count");
    return std::string();
  };
  spec.expected_error = error_naming<humanoid::MotionFileError>("fuzz.npz");
  run_fuzz("npz", spec);
}

// ---- the motion-set file --------------------------------------------------------------------

humanoid::MotionClip small_clip(const std::string& name, int frames) {
  humanoid::MotionClip c;
  c.name = name;
  c.source = name + ".bvh";
  c.frame_count = frames;
  for (int f = 0; f < frames; ++f) {
    c.root_position.insert(c.root_position.end(), {0.01 * f, 0.0, 0.9});
    c.root_rotation.insert(c.root_rotation.end(), {1.0, 0.0, 0.0, 0.0});
    for (int k = 0; k < 69; ++k) c.hinge_angle.push_back(0.001 * (f + k));
  }
  return c;
}

// Makes the header's payload size and checksum right for the (mutated) payload behind it.
void fix_motion_set_header(std::string& data) {
  constexpr std::size_t kHeader = 32;
  if (data.size() < kHeader) return;
  const std::uint64_t size = data.size() - kHeader;
  const std::uint64_t hash = testing::fuzz_fnv1a64(data.data() + kHeader, size);
  std::memcpy(data.data() + 16, &size, 8);
  std::memcpy(data.data() + 24, &hash, 8);
}

TEST(ParserFuzz, MotionSet) {
  humanoid::MotionSet one, two;
  one.clips = {small_clip("a", 3)};
  two.clips = {small_clip("walk", 2), small_clip("run", 4)};
  FuzzSpec spec;
  spec.seeds = {as_string(humanoid::encode_motion_set(one)),
                as_string(humanoid::encode_motion_set(two))};
  spec.tokens = {"MPYRMSET", std::string(8, '\xff'), std::string(4, '\0')};
  spec.seed = 15;
  spec.inputs = inputs();
  spec.fixup = fix_motion_set_header;
  spec.parse = [](const std::string& bytes) {
    const humanoid::MotionSet set = humanoid::decode_motion_set(
        std::vector<unsigned char>(bytes.begin(), bytes.end()), "fuzz.mset");
    for (const humanoid::MotionClip& c : set.clips) {
      const auto frames = static_cast<size_t>(c.frame_count);
      if (c.root_position.size() != 3 * frames || c.root_rotation.size() != 4 * frames ||
          c.hinge_angle.size() != 69 * frames)
        return "clip " + c.name + ": array sizes do not match " + std::to_string(c.frame_count) +
               " frames";
    }
    return std::string();
  };
  spec.expected_error = error_naming<humanoid::MotionFileError>("fuzz.mset");
  run_fuzz("motion_set", spec);
}

// ---- checkpoints ----------------------------------------------------------------------------

std::string small_checkpoint() {
  nn::Checkpoint c;
  const std::vector<float> w = {1, 2, 3, 4, 5, 6};
  const std::vector<double> s = {0.5};
  c.put("actor.0.weight", {2, 3}, std::span<const float>(w));
  c.put("step", {1}, std::span<const double>(s));
  c.put("empty", {0, 4}, std::span<const float>());
  const std::vector<std::byte> bytes = c.to_bytes();
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

TEST(ParserFuzz, Checkpoint) {
  FuzzSpec spec;
  spec.seeds = {small_checkpoint()};
  spec.tokens = {"MPYRCKPT", std::string(8, '\xff'), std::string(4, '\0')};
  spec.seed = 16;
  spec.inputs = inputs();
  spec.fixup = fix_trailing_checksum;
  spec.parse = [](const std::string& bytes) {
    std::vector<std::byte> data(bytes.size());
    if (!bytes.empty()) std::memcpy(data.data(), bytes.data(), bytes.size());
    const nn::Checkpoint c = nn::Checkpoint::from_bytes(data, "fuzz.ckpt");
    for (const nn::CheckpointTensor& t : c.tensors()) {
      std::size_t count = 1;
      for (const std::int64_t d : t.shape) count *= static_cast<std::size_t>(d);
      const std::size_t width = t.dtype == nn::DType::Float32 ? 4 : 8;
      if (t.bytes.size() != count * width)
        return "tensor " + t.name + ": bytes do not match its shape";
    }
    return std::string();
  };
  spec.expected_error = [](const std::exception& error) {
    return dynamic_cast<const nn::CheckpointError*>(&error) != nullptr &&
           std::string(error.what()).find("fuzz.ckpt") != std::string::npos;
  };
  run_fuzz("checkpoint", spec);
}

// ---- trajectories ---------------------------------------------------------------------------

engine::Trajectory small_trajectory(bool version2) {
  engine::Trajectory t;
  t.frame_dt = 1.0 / 30.0;
  t.body_name = {"root", "arm"};
  t.body_parent = {-1, 0};
  engine::TrajectoryGeom g;
  g.name = "chest";
  g.type = engine::GeomType::Box;
  g.size = {0.1f, 0.2f, 0.3f};
  t.geoms = {g};
  t.env_count = 2;
  t.frame_count = 3;
  t.poses.assign(3 * 2 * 2 * 7, 0.5f);
  if (version2) {
    t.label = "fuzz";
    t.env_labels = {"a", "b"};
    t.objects.push_back({"target",
                         engine::GeomType::Sphere,
                         {0.1f, 0, 0},
                         {1, 0, 0, 1},
                         std::vector<float>(3 * 2 * 7, 0.25f)});
    t.channels.push_back({"reward", std::vector<float>(3 * 2, 1.0f)});
    t.references.push_back({"clip", std::vector<float>(3 * 2 * 2 * 7, 0.75f)});
  }
  return t;
}

std::string trajectory_bytes(bool version2) {
  const std::string path =
      testing::temp_path("mpyr_parsers_fuzz", version2 ? "seed_v2.traj" : "seed_v1.traj");
  engine::write_trajectory(small_trajectory(version2), path);
  return testing::read_bytes(path);
}

TEST(ParserFuzz, Trajectory) {
  FuzzSpec spec;
  spec.seeds = {trajectory_bytes(false), trajectory_bytes(true)};
  spec.tokens = {std::string(4, '\xff'), std::string(4, '\0'), std::string("\x02\0\0\0", 4)};
  spec.seed = 17;
  spec.inputs = inputs();
  spec.fixup = fix_trailing_checksum;
  spec.parse = [](const std::string& bytes) {
    const engine::Trajectory t = engine::parse_trajectory(bytes, "fuzz.traj");
    try {
      engine::validate_trajectory(t, "fuzz.traj");
    } catch (const std::exception& error) {
      return std::string("accepted but invalid: ") + error.what();
    }
    return std::string();
  };
  spec.expected_error = error_naming<std::runtime_error>("fuzz.traj");
  run_fuzz("trajectory", spec);
}

// ---- configuration files --------------------------------------------------------------------

const std::vector<std::string> kTomlTokens = {"= ",
                                              "[",
                                              "]",
                                              "[[a]]\n",
                                              "\"",
                                              "'''",
                                              "\n",
                                              "# c\n",
                                              "x = 1\n",
                                              "= [",
                                              ",",
                                              "{",
                                              "}",
                                              "true",
                                              "1e400",
                                              "0x7fffffffffffffff",
                                              "\"cosine:1e-3:5e-5:10\"",
                                              "\"linear:\"",
                                              "1979-05-27T07:32:00Z"};

TEST(ParserFuzz, PpoConfig) {
  FuzzSpec spec;
  spec.seeds = {source_file("configs/teacher.toml"), source_file("configs/downstream.toml")};
  spec.tokens = kTomlTokens;
  spec.seed = 18;
  spec.inputs = inputs();
  spec.parse = [](const std::string& text) {
    rl::parse_ppo_config(text, "fuzz.toml");
    return std::string();
  };
  spec.expected_error = error_naming<rl::ConfigError>("fuzz.toml");
  run_fuzz("ppo_config", spec);
}

TEST(ParserFuzz, DistillConfig) {
  FuzzSpec spec;
  spec.seeds = {source_file("configs/pyramid_level1.toml"),
                source_file("configs/pyramid_level2.toml"),
                source_file("configs/pyramid_level3.toml")};
  spec.tokens = kTomlTokens;
  spec.seed = 19;
  spec.inputs = inputs();
  spec.parse = [](const std::string& text) {
    // `mpyr train pyramid` starts from the defaults of its --level; here the level the text names.
    const std::size_t at = text.find("level = ");
    const char digit = at == std::string::npos || at + 8 >= text.size() ? '1' : text[at + 8];
    const int level = digit == '2' ? 2 : digit == '3' ? 3 : 1;
    pyramid::parse_distill_config(text, "fuzz.toml", pyramid::defaults_for(level));
    return std::string();
  };
  spec.expected_error = error_naming<rl::ConfigError>("fuzz.toml");
  run_fuzz("distill_config", spec);
}

TEST(ParserFuzz, RetargetConfig) {
  FuzzSpec spec;
  spec.seeds = {
      "# tweak\nmap L_Hand -\nmap Head Head Top  \nup_axis -z\nforward_axis y\nroot_scale 1.5\n"};
  spec.tokens = {"map ", "up_axis ", "forward_axis ", "root_scale ", "-x", "Pelvis", "\n", " -"};
  spec.seed = 20;
  spec.inputs = inputs();
  spec.parse = [](const std::string& text) {
    humanoid::parse_retarget_config(text, "fuzz.cfg");
    return std::string();
  };
  spec.expected_error = error_naming<humanoid::MotionFileError>("fuzz.cfg");
  run_fuzz("retarget_config", spec);
}

}  // namespace
}  // namespace mpyr
