// BVH reader: a recursive-descent parser over whitespace-separated tokens for the HIERARCHY and a
// line-based reader for MOTION (one frame per line, so a short or long frame is caught on its line).
#include "humanoid/bvh.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <unordered_map>

#include "humanoid/file_io.hpp"

namespace mpyr::humanoid {

const char* to_string(BvhChannel channel) {
  switch (channel) {
    case BvhChannel::Xposition: return "Xposition";
    case BvhChannel::Yposition: return "Yposition";
    case BvhChannel::Zposition: return "Zposition";
    case BvhChannel::Xrotation: return "Xrotation";
    case BvhChannel::Yrotation: return "Yrotation";
    case BvhChannel::Zrotation: return "Zrotation";
  }
  return "?";
}

int BvhSkeleton::find_joint(std::string_view name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

std::span<const double> BvhMotion::frame(int f) const {
  const auto width = static_cast<std::size_t>(skeleton.channel_count);
  return {values.data() + static_cast<std::size_t>(f) * width, width};
}

std::span<double> BvhMotion::frame(int f) {
  const auto width = static_cast<std::size_t>(skeleton.channel_count);
  return {values.data() + static_cast<std::size_t>(f) * width, width};
}

namespace {

constexpr bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

bool iequals(std::string_view a, std::string_view b) {
  const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

// Limits print as integers where they are whole ("10000000", not "1e+07").
std::string format_value(double value) {
  if (value == std::floor(value) && std::fabs(value) < 1e15) return std::to_string(static_cast<long long>(value));
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& source, const BvhLimits& limits)
      : text_(text), source_(source), limits_(limits) {}

  BvhMotion parse() {
    motion_.source = source_;
    if (text_.size() > limits_.max_file_bytes)
      fail(0, "expected at most " + std::to_string(limits_.max_file_bytes) + " bytes, found " +
                  std::to_string(text_.size()));
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte-order mark
    const Token header = next();
    if (!iequals(header.text, "HIERARCHY")) expected(header, "HIERARCHY at the start of the file");
    Token keyword = next();
    if (!iequals(keyword.text, "ROOT")) expected(keyword, "ROOT after HIERARCHY");
    while (iequals(keyword.text, "ROOT")) {
      parse_joint(-1, 1, keyword);
      keyword = next();
      if (!iequals(keyword.text, "ROOT") && !iequals(keyword.text, "MOTION"))
        expected(keyword, "ROOT or MOTION after the closing '}' of a ROOT");
    }
    parse_motion();
    return std::move(motion_);
  }

 private:
  struct Token {
    std::string_view text;
    long line;
  };

  [[noreturn]] void fail(long line, const std::string& detail) const { throw MotionFileError(source_, line, detail); }
  [[noreturn]] void expected(const Token& found, const std::string& what) const {
    fail(found.line, "expected " + what + ", found " + quote_input(found.text));
  }

  void skip_whitespace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
      } else if (!is_blank(c)) {
        return;
      }
      ++pos_;
    }
  }

  Token next() {
    skip_whitespace();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_blank(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    return {text_.substr(start, pos_ - start), start == text_.size() ? eof_line() : line_};
  }

  // The end of a file that ends with a newline is reported on its last line, not the empty one after.
  long eof_line() const { return (line_ > 1 && !text_.empty() && text_.back() == '\n') ? line_ - 1 : line_; }

  Token peek() {
    const std::size_t saved_pos = pos_;
    const long saved_line = line_;
    const Token token = next();
    pos_ = saved_pos;
    line_ = saved_line;
    return token;
  }

  // The rest of the current line, without the newline (not consumed), trimmed.
  std::string_view rest_of_line() {
    while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    std::size_t end = pos_;
    while (end > start && is_blank(text_[end - 1])) --end;
    return text_.substr(start, end - start);
  }

  double parse_number(const Token& token, const std::string& what) const {
    std::string_view digits = token.text;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || result.ec == std::errc::invalid_argument || result.ptr != digits.data() + digits.size())
      expected(token, "a number (" + what + ")");
    if (result.ec == std::errc::result_out_of_range || !std::isfinite(value))
      expected(token, "a finite number (" + what + ")");
    if (std::fabs(value) > limits_.max_abs_value)
      expected(token, "a number of magnitude <= " + format_value(limits_.max_abs_value) + " (" + what + ")");
    return value;
  }

  std::int64_t parse_count(const Token& token, const std::string& what, std::int64_t max_value) const {
    std::string_view digits = token.text;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    std::int64_t value = 0;
    const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || result.ec == std::errc::invalid_argument || result.ptr != digits.data() + digits.size())
      expected(token, "an integer " + what);
    if (result.ec == std::errc::result_out_of_range || value > max_value)
      expected(token, what + " <= " + std::to_string(max_value));
    if (value < 0) expected(token, what + " >= 0");
    return value;
  }

  Vec3 parse_offset(const std::string& owner) {
    Vec3 offset{};
    static constexpr const char* kAxis[3] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis)
      offset[axis] = parse_number(next(), std::string(kAxis[axis]) + " of the OFFSET of " + owner);
    return offset;
  }

  // Reads the name after ROOT/JOINT; returns true when the line also held the opening '{'.
  bool parse_name(const Token& keyword, std::string& name) {
    std::string_view rest = rest_of_line();
    bool brace = false;
    if (!rest.empty() && rest.back() == '{') {
      brace = true;
      rest.remove_suffix(1);
      while (!rest.empty() && is_blank(rest.back())) rest.remove_suffix(1);
    }
    const std::string what = "a joint name after " + std::string(keyword.text);
    if (rest.empty()) expected({brace ? std::string_view("{") : peek().text, keyword.line}, what + " on the same line");
    if (rest.size() > limits_.max_name_length)
      expected({rest, line_}, what + " of at most " + std::to_string(limits_.max_name_length) + " characters");
    for (const char c : rest) {
      const auto byte = static_cast<unsigned char>(c);
      if (byte < 0x20 || byte == 0x7f || c == '{' || c == '}')
        expected({rest, line_}, what + " without braces or control characters");
    }
    name.assign(rest);
    return brace;
  }

  void expect_open_brace(const std::string& owner) {
    const Token token = next();
    if (token.text != "{") expected(token, "'{' opening " + owner);
  }

  void parse_channels(int joint_index) {
    const std::string owner = "joint '" + motion_.skeleton.joints[joint_index].name + "'";
    const Token count_token = next();
    const auto count = static_cast<int>(parse_count(count_token, "CHANNELS count of " + owner, 6));
    std::vector<BvhChannel> channels;
    for (int i = 0; i < count; ++i) {
      const Token token = next();
      int found = -1;
      for (int c = 0; c < 6; ++c)
        if (iequals(token.text, to_string(static_cast<BvhChannel>(c)))) found = c;
      if (found < 0)
        expected(token, "channel " + std::to_string(i + 1) + " of " + std::to_string(count) + " of " + owner +
                            " (Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)");
      const auto channel = static_cast<BvhChannel>(found);
      if (std::find(channels.begin(), channels.end(), channel) != channels.end())
        expected(token, "each channel at most once in " + owner);
      channels.push_back(channel);
    }
    BvhJoint& joint = motion_.skeleton.joints[joint_index];
    joint.channels = std::move(channels);
    joint.channel_start = motion_.skeleton.channel_count;
    motion_.skeleton.channel_count += count;
  }

  void parse_end_site(int joint_index, const Token& end_keyword) {
    const Token site = next();
    if (!iequals(site.text, "Site")) expected(site, "'Site' after 'End'");
    const std::string owner = "the End Site of joint '" + motion_.skeleton.joints[joint_index].name + "'";
    expect_open_brace(owner);
    const Token offset = next();
    if (!iequals(offset.text, "OFFSET")) expected(offset, "OFFSET in " + owner);
    motion_.skeleton.end_sites.push_back({joint_index, parse_offset(owner)});
    const Token close = next();
    if (close.text != "}")
      expected(close, "'}' closing " + owner + " (opened at line " + std::to_string(end_keyword.line) + ")");
  }

  void parse_joint(int parent, int depth, const Token& keyword) {
    if (depth > limits_.max_depth)
      fail(keyword.line, "expected a hierarchy at most " + std::to_string(limits_.max_depth) + " joints deep, found deeper");
    if (static_cast<int>(motion_.skeleton.joints.size()) >= limits_.max_joints)
      fail(keyword.line, "expected at most " + std::to_string(limits_.max_joints) + " joints, found more");
    std::string name;
    const bool brace = parse_name(keyword, name);
    const std::string owner = "joint '" + name + "'";
    const auto [previous, inserted] = names_.emplace(name, keyword.line);
    if (!inserted)
      fail(keyword.line, "expected a unique joint name, found " + quote_input(name) + " again (first at line " +
                             std::to_string(previous->second) + ")");
    if (!brace) expect_open_brace(owner);

    const int index = static_cast<int>(motion_.skeleton.joints.size());
    motion_.skeleton.joints.push_back({name, parent, {}, {}, motion_.skeleton.channel_count});
    const Token offset = next();
    if (!iequals(offset.text, "OFFSET")) expected(offset, "OFFSET as the first entry of " + owner);
    motion_.skeleton.joints[index].offset = parse_offset(owner);
    if (iequals(peek().text, "CHANNELS")) {
      next();
      parse_channels(index);
    }
    for (;;) {
      const Token token = next();
      if (token.text == "}") return;
      if (iequals(token.text, "JOINT")) {
        parse_joint(index, depth + 1, token);
      } else if (iequals(token.text, "End")) {
        parse_end_site(index, token);
      } else {
        expected(token, "JOINT, End Site or '}' closing " + owner + " (opened at line " + std::to_string(keyword.line) + ")");
      }
    }
  }

  void parse_motion() {
    const Token frames_keyword = next();
    if (!iequals(frames_keyword.text, "Frames:")) expected(frames_keyword, "'Frames:' after MOTION");
    const Token frames_token = next();
    const std::int64_t frames =
        parse_count(frames_token, "frame count", std::min<std::int64_t>(limits_.max_frames, 2'000'000'000));
    const Token frame_keyword = next();
    if (!iequals(frame_keyword.text, "Frame")) expected(frame_keyword, "'Frame Time:' after the frame count");
    const Token time_keyword = next();
    if (!iequals(time_keyword.text, "Time:")) expected(time_keyword, "'Frame Time:' after the frame count");
    const Token time_token = next();
    const double frame_time = parse_number(time_token, "Frame Time in seconds");
    if (!(frame_time > 0.0) || frame_time > limits_.max_frame_time)
      expected(time_token, "a Frame Time > 0 and <= " + format_value(limits_.max_frame_time) + " s");
    const std::string_view trailing = rest_of_line();
    if (!trailing.empty()) expected({trailing, line_}, "end of line after the Frame Time");

    const std::int64_t width = motion_.skeleton.channel_count;
    if (width > 0 && frames > limits_.max_values / width)
      fail(frames_token.line, "expected at most " + std::to_string(limits_.max_values) + " values (frames x " +
                                  std::to_string(width) + " channels), found Frames: " + std::to_string(frames));
    motion_.frame_time = frame_time;
    motion_.frame_count = static_cast<int>(frames);
    // A hostile frame count must not reserve memory the file cannot fill: each value needs at
    // least two bytes (a digit and a separator).
    const std::size_t remaining = text_.size() - pos_;
    motion_.values.reserve(std::min<std::size_t>(static_cast<std::size_t>(frames * width), remaining / 2 + 1));

    for (std::int64_t f = 0; f < frames && width > 0; ++f) read_frame(f, frames, width, frames_token.line);
    skip_whitespace();
    if (pos_ < text_.size())
      expected(next(), "end of file after " + std::to_string(frames) + " frames (Frames: at line " +
                           std::to_string(frames_token.line) + ")");
  }

  void read_frame(std::int64_t f, std::int64_t frames, std::int64_t width, long frames_line) {
    // Blank lines between frames carry no values and are skipped.
    for (;;) {
      if (pos_ < text_.size() && text_[pos_] == '\n') {
        ++pos_;
        ++line_;
      }
      const std::size_t saved = pos_;
      if (!rest_of_line().empty()) {
        pos_ = saved;
        break;
      }
      if (pos_ >= text_.size())
        fail(eof_line(), "expected " + std::to_string(frames) + " frames (Frames: at line " + std::to_string(frames_line) +
                        "), found " + std::to_string(f) + " before the end of the file");
    }
    const std::string what = "channel value of frame " + std::to_string(f);
    std::int64_t count = 0;
    for (;;) {
      while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
      if (pos_ >= text_.size() || text_[pos_] == '\n') break;
      const std::size_t start = pos_;
      while (pos_ < text_.size() && !is_blank(text_[pos_]) && text_[pos_] != '\n') ++pos_;
      const Token token{text_.substr(start, pos_ - start), line_};
      if (count == width)
        expected(token, std::to_string(width) + " values in frame " + std::to_string(f) + ", one per channel (no more)");
      motion_.values.push_back(parse_number(token, what));
      ++count;
    }
    if (count < width)
      fail(line_, "expected " + std::to_string(width) + " values in frame " + std::to_string(f) + ", found " +
                      std::to_string(count));
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  long line_ = 1;
  const std::string& source_;
  const BvhLimits& limits_;
  BvhMotion motion_;
  std::unordered_map<std::string, long> names_;
};

}  // namespace

BvhMotion parse_bvh(std::string_view text, const std::string& source_name, const BvhLimits& limits) {
  return Parser(text, source_name, limits).parse();
}

BvhMotion load_bvh(const std::string& path, const BvhLimits& limits) {
  const std::vector<unsigned char> bytes = read_file_bytes(path, limits.max_file_bytes);
  return parse_bvh(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path, limits);
}

}  // namespace mpyr::humanoid
