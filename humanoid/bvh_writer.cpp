// BVH writer: hierarchy in depth-first order (tab-indented like most exporters), then one line of
// channel values per frame in that same order.
#include "humanoid/bvh_writer.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>

namespace mpyr::humanoid {

namespace {

void require(bool condition, const std::string& detail) {
  if (!condition) throw std::invalid_argument("BVH motion '" + detail);
}

class Writer {
 public:
  Writer(const BvhMotion& motion, const BvhWriteOptions& options) : motion_(motion), options_(options) {
    const std::size_t n = motion.skeleton.joints.size();
    children_.resize(n);
    sites_.resize(n);
    for (std::size_t j = 0; j < n; ++j)
      if (motion.skeleton.joints[j].parent >= 0) children_[static_cast<std::size_t>(motion.skeleton.joints[j].parent)].push_back(j);
    for (std::size_t s = 0; s < motion.skeleton.end_sites.size(); ++s)
      sites_[static_cast<std::size_t>(motion.skeleton.end_sites[s].joint)].push_back(s);
  }

  std::string write() {
    out_ += "HIERARCHY\n";
    for (std::size_t j = 0; j < motion_.skeleton.joints.size(); ++j)
      if (motion_.skeleton.joints[j].parent < 0) write_joint(j, 0);
    out_ += "MOTION\nFrames: " + std::to_string(motion_.frame_count) + "\nFrame Time: ";
    char buffer[32];
    out_.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, motion_.frame_time).ptr);
    out_ += '\n';
    for (int f = 0; f < motion_.frame_count; ++f) {
      const std::span<const double> frame = motion_.frame(f);
      for (std::size_t i = 0; i < order_.size(); ++i) {
        if (i > 0) out_ += ' ';
        append_number(frame[order_[i]]);
      }
      out_ += '\n';
    }
    return std::move(out_);
  }

 private:
  void indent(int depth) { out_.append(static_cast<std::size_t>(depth), '\t'); }

  void append_number(double value) {
    // Values that print as zero are written as positive zero, so files carry no "-0.000000".
    if (std::fabs(value) < 0.5 * std::pow(10.0, -options_.decimals)) value = 0.0;
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, options_.decimals);
    out_.append(buffer, result.ptr);
  }

  void write_offset(const Vec3& offset, int depth) {
    indent(depth);
    out_ += "OFFSET";
    for (const double v : offset) {
      out_ += ' ';
      append_number(v);
    }
    out_ += '\n';
  }

  void write_joint(std::size_t j, int depth) {
    const BvhJoint& joint = motion_.skeleton.joints[j];
    indent(depth);
    out_ += (joint.parent < 0 ? "ROOT " : "JOINT ") + joint.name + "\n";
    indent(depth);
    out_ += "{\n";
    write_offset(joint.offset, depth + 1);
    if (!joint.channels.empty()) {
      indent(depth + 1);
      out_ += "CHANNELS " + std::to_string(joint.channels.size());
      for (std::size_t c = 0; c < joint.channels.size(); ++c) {
        out_ += ' ';
        out_ += to_string(joint.channels[c]);
        order_.push_back(static_cast<std::size_t>(joint.channel_start) + c);
      }
      out_ += '\n';
    }
    for (const std::size_t child : children_[j]) write_joint(child, depth + 1);
    for (const std::size_t s : sites_[j]) {
      indent(depth + 1);
      out_ += "End Site\n";
      indent(depth + 1);
      out_ += "{\n";
      write_offset(motion_.skeleton.end_sites[s].offset, depth + 2);
      indent(depth + 1);
      out_ += "}\n";
    }
    indent(depth);
    out_ += "}\n";
  }

  const BvhMotion& motion_;
  const BvhWriteOptions& options_;
  std::vector<std::vector<std::size_t>> children_, sites_;
  std::vector<std::size_t> order_;  // frame slot of each written channel, in written order
  std::string out_;
};

}  // namespace

void validate_bvh_motion(const BvhMotion& motion) {
  const BvhSkeleton& skeleton = motion.skeleton;
  const std::string& src = motion.source.empty() ? std::string("<unnamed>") : motion.source;
  require(!skeleton.joints.empty(), src + "' has no joints");
  std::set<std::string> names;
  std::vector<bool> slot_used(static_cast<std::size_t>(std::max(0, skeleton.channel_count)), false);
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const BvhJoint& joint = skeleton.joints[j];
    const std::string who = src + "' joint " + std::to_string(j) + " ('" + joint.name + "')";
    require(joint.parent >= -1 && joint.parent < static_cast<int>(j), who + " has parent " + std::to_string(joint.parent) + ", expected -1 or an earlier joint");
    require(!joint.name.empty() && names.insert(joint.name).second, who + " needs a non-empty, unique name");
    for (const char c : joint.name) {
      const auto byte = static_cast<unsigned char>(c);
      require(byte >= 0x20 && byte != 0x7f && c != '{' && c != '}', who + " name has a brace or control character");
    }
    require(joint.name.front() != ' ' && joint.name.back() != ' ', who + " name starts or ends with a space");
    for (const double v : joint.offset) require(std::isfinite(v), who + " has a non-finite OFFSET");
    require(joint.channels.size() <= 6, who + " has more than 6 channels");
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      for (std::size_t d = 0; d < c; ++d) require(joint.channels[c] != joint.channels[d], who + " repeats a channel");
      const long slot = static_cast<long>(joint.channel_start) + static_cast<long>(c);
      require(slot >= 0 && slot < skeleton.channel_count && !slot_used[static_cast<std::size_t>(slot)],
              who + " channel slot " + std::to_string(slot) + " is out of range or shared");
      slot_used[static_cast<std::size_t>(slot)] = true;
    }
  }
  for (const bool used : slot_used) require(used, src + "' has a channel slot that no joint uses");
  for (const BvhEndSite& site : skeleton.end_sites) {
    require(site.joint >= 0 && site.joint < static_cast<int>(skeleton.joints.size()), src + "' has an End Site on a missing joint");
    for (const double v : site.offset) require(std::isfinite(v), src + "' has a non-finite End Site OFFSET");
  }
  require(std::isfinite(motion.frame_time) && motion.frame_time > 0.0, src + "' needs a frame time > 0");
  require(motion.frame_count >= 0 && motion.values.size() == static_cast<std::size_t>(motion.frame_count) *
                                                                 static_cast<std::size_t>(skeleton.channel_count),
          src + "' needs frame_count x channel_count values");
  for (const double v : motion.values) require(std::isfinite(v), src + "' has a non-finite channel value");
}

std::string write_bvh(const BvhMotion& motion, const BvhWriteOptions& options) {
  validate_bvh_motion(motion);
  if (options.decimals < 0 || options.decimals > 17) throw std::invalid_argument("write_bvh: decimals must be 0..17");
  return Writer(motion, options).write();
}

void save_bvh(const std::string& path, const BvhMotion& motion, const BvhWriteOptions& options) {
  const std::string text = write_bvh(motion, options);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file || !file.write(text.data(), static_cast<std::streamsize>(text.size())) || !file.flush())
    throw std::runtime_error(path + ": cannot write the BVH file");
}

}  // namespace mpyr::humanoid
