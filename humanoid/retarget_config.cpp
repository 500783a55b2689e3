// Retarget configuration: the CMU defaults and the line-based override file.
#include "humanoid/retarget_config.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "humanoid/file_io.hpp"
#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

RetargetConfig cmu_retarget_config() {
  RetargetConfig config;
  // SMPL joint -> cmuconvert joint. Chest takes Spine1, whose children (Neck, shoulders) all sit
  // at its origin. The SMPL Neck takes Neck1, not the zero-length CMU Neck: Neck1 is the joint
  // that turns the segment up to the Head. The hands take the finger base, which rotates the hand.
  const std::array<const char*, kSmplJointCount> names = {
      "Hips",       "LeftUpLeg",  "LeftLeg",   "LeftFoot", "LeftToeBase",   "RightUpLeg", "RightLeg",
      "RightFoot",  "RightToeBase", "LowerBack", "Spine",  "Spine1",        "Neck1",      "Head",
      "LeftShoulder", "LeftArm",  "LeftForeArm", "LeftHand", "LeftFingerBase", "RightShoulder", "RightArm",
      "RightForeArm", "RightHand", "RightFingerBase"};
  for (std::size_t j = 0; j < names.size(); ++j) config.source_joint[j] = names[j];
  config.unit_scale = 0.056444;  // CMU FAQ: 1 unit = 1/0.45 inch
  config.up = {0, 1, 0};
  config.forward = {0, 0, 1};
  config.first_frame = 1;
  return config;
}

namespace {

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

}  // namespace

RetargetConfig parse_retarget_config(const std::string& text, const std::string& source_name, const RetargetConfig& base) {
  RetargetConfig config = base;
  std::istringstream in(text);
  long line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const auto fail = [&](const std::string& detail) { throw MotionFileError(source_name, line_number, detail); };
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const auto space = line.find_first_of(" \t");
    const std::string key = line.substr(0, space);
    const std::string value = space == std::string::npos ? std::string() : trim(line.substr(space));
    const auto number = [&](double low, double high) {
      double v = 0.0;
      const auto result = std::from_chars(value.data(), value.data() + value.size(), v);
      if (value.empty() || result.ec != std::errc() || result.ptr != value.data() + value.size() || !std::isfinite(v) ||
          v < low || v > high)
        fail("expected a number in [" + std::to_string(low) + ", " + std::to_string(high) + "] after " + key +
             ", found " + quote_input(value));
      return v;
    };
    const auto boolean = [&]() {
      if (value == "true") return true;
      if (value == "false") return false;
      fail("expected true or false after " + key + ", found " + quote_input(value));
      return false;  // not reached: fail throws
    };
    const auto axis = [&]() {
      const bool negative = !value.empty() && value[0] == '-';
      const std::string name = !value.empty() && (value[0] == '-' || value[0] == '+') ? value.substr(1) : value;
      if (name != "x" && name != "y" && name != "z")
        fail("expected an axis ([+-]x, y or z) after " + key + ", found " + quote_input(value));
      Vec3 direction{0, 0, 0};
      direction[static_cast<std::size_t>(name[0] - 'x')] = negative ? -1.0 : 1.0;
      return direction;
    };
    if (key == "unit_scale") {
      config.unit_scale = number(1e-9, 1e9);
    } else if (key == "root_scale") {
      config.root_scale = value == "auto" ? 0.0 : number(1e-9, 1e9);
    } else if (key == "up_axis") {
      config.up = axis();
    } else if (key == "forward_axis") {
      config.forward = axis();
    } else if (key == "first_frame") {
      const double v = number(0, 1e9);
      if (v != std::floor(v)) fail("expected a whole frame index after first_frame, found " + quote_input(value));
      config.first_frame = static_cast<int>(v);
    } else if (key == "recentre") {
      config.recentre = boolean();
    } else if (key == "match_feet") {
      config.match_feet = boolean();
    } else if (key == "ground") {
      if (value == "plane") {
        config.ground = Grounding::Plane;
      } else if (value == "lowest") {
        config.ground = Grounding::Lowest;
      } else if (value == "off") {
        config.ground = Grounding::Off;
      } else {
        fail("expected plane, lowest or off after ground, found " + quote_input(value));
      }
    } else if (key == "clear_map") {
      if (!value.empty()) fail("expected nothing after clear_map, found " + quote_input(value));
      config.source_joint.fill({});
    } else if (key == "map") {
      const auto split = value.find_first_of(" \t");
      const std::string smpl = value.substr(0, split);
      const std::string source = split == std::string::npos ? std::string() : trim(value.substr(split));
      const int joint = smpl_joint_index(smpl);
      if (joint < 0) fail("expected an SMPL joint name (Pelvis, L_Hip, ..., R_Hand) after map, found " + quote_input(smpl));
      if (source.empty()) fail("expected a source joint name (or -) after 'map " + smpl + "', found end of line");
      config.source_joint[static_cast<std::size_t>(joint)] = source == "-" ? std::string() : source;
    } else {
      fail("expected a key (unit_scale, up_axis, forward_axis, root_scale, first_frame, recentre, match_feet, ground, "
           "clear_map, map), found " + quote_input(key));
    }
  }
  const double dot = config.up[0] * config.forward[0] + config.up[1] * config.forward[1] + config.up[2] * config.forward[2];
  if (dot != 0.0)
    throw MotionFileError(source_name, 0, "expected up_axis and forward_axis on different axes, found the same axis");
  return config;
}

RetargetConfig load_retarget_config(const std::string& path, const RetargetConfig& base) {
  const std::vector<unsigned char> bytes = read_file_bytes(path, 1 << 20);
  return parse_retarget_config(std::string(bytes.begin(), bytes.end()), path, base);
}

}  // namespace mpyr::humanoid
