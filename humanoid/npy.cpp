// .npy parsing: magic and version, the Python-literal header dict ({'descr': ..., 'fortran_order':
// ..., 'shape': (...)}) read by a tiny parser, then a size check before any element is converted.
#include "humanoid/npy.hpp"

#include <bit>
#include <cstring>
#include <algorithm>

#include "humanoid/file_io.hpp"
#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

namespace {

class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& file, const std::string& where)
      : text_(text), file_(file), where_(where) {}

  void parse(NpyArray& array, bool& fortran_order) {
    skip_space();
    expect('{', "'{' opening the header dictionary");
    bool seen_descr = false, seen_order = false, seen_shape = false;
    for (;;) {
      skip_space();
      if (peek() == '}') break;
      const std::string key = parse_string("a quoted key of the header dictionary");
      skip_space();
      expect(':', "':' after key '" + key + "'");
      skip_space();
      if (key == "descr") {
        if (peek() == '[') fail("expected a simple dtype for 'descr', found a structured dtype");
        array.descr = parse_string("a quoted dtype for 'descr'");
        seen_descr = true;
      } else if (key == "fortran_order") {
        fortran_order = parse_bool();
        seen_order = true;
      } else if (key == "shape") {
        array.shape = parse_shape();
        seen_shape = true;
      } else {
        fail("expected only the keys 'descr', 'fortran_order' and 'shape', found " + quote_input(key));
      }
      skip_space();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      skip_space();
      if (peek() != '}') fail("expected ',' or '}' in the header dictionary, found " + quote_input(text_.substr(pos_, 10)));
    }
    if (!seen_descr || !seen_order || !seen_shape)
      fail("expected the header keys 'descr', 'fortran_order' and 'shape', found " +
           std::string(seen_descr ? "" : "no 'descr' ") + (seen_order ? "" : "no 'fortran_order' ") +
           (seen_shape ? "" : "no 'shape'"));
  }

 private:
  [[noreturn]] void fail(const std::string& detail) const {
    throw MotionFileError(file_, 0, (where_.empty() ? "" : where_ + ": ") + "npy header: " + detail);
  }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n')) ++pos_;
  }
  void expect(char c, const std::string& what) {
    if (peek() != c) fail("expected " + what + ", found " + quote_input(text_.substr(pos_, 10)));
    ++pos_;
  }
  std::string parse_string(const std::string& what) {
    const char quote = peek();
    if (quote != '\'' && quote != '"') fail("expected " + what + ", found " + quote_input(text_.substr(pos_, 10)));
    const std::size_t end = text_.find(quote, pos_ + 1);
    if (end == std::string_view::npos) fail("expected a closing quote for " + what + ", found the header's end");
    std::string value(text_.substr(pos_ + 1, end - pos_ - 1));
    pos_ = end + 1;
    return value;
  }
  bool parse_bool() {
    if (text_.substr(pos_, 4) == "True") {
      pos_ += 4;
      return true;
    }
    if (text_.substr(pos_, 5) == "False") {
      pos_ += 5;
      return false;
    }
    fail("expected True or False for 'fortran_order', found " + quote_input(text_.substr(pos_, 10)));
  }
  std::vector<std::int64_t> parse_shape() {
    expect('(', "'(' opening the 'shape' tuple");
    std::vector<std::int64_t> shape;
    for (;;) {
      skip_space();
      if (peek() == ')') break;
      if (peek() < '0' || peek() > '9') fail("expected a dimension >= 0 in 'shape', found " + quote_input(text_.substr(pos_, 10)));
      std::int64_t dimension = 0;
      while (peek() >= '0' && peek() <= '9') {
        if (dimension > (std::int64_t{1} << 40)) fail("expected a dimension below 2^40 in 'shape', found a larger one");
        dimension = dimension * 10 + (text_[pos_++] - '0');
      }
      shape.push_back(dimension);
      if (shape.size() > 32) fail("expected at most 32 dimensions in 'shape', found more");
      skip_space();
      if (peek() == ',') {
        ++pos_;
      } else if (peek() != ')') {
        fail("expected ',' or ')' in 'shape', found " + quote_input(text_.substr(pos_, 10)));
      }
    }
    ++pos_;
    return shape;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  const std::string& file_;
  const std::string& where_;
};

std::uint64_t little_endian(const unsigned char* p, int width) {
  std::uint64_t value = 0;
  for (int i = width - 1; i >= 0; --i) value = (value << 8) | p[i];
  return value;
}

}  // namespace

NpyArray parse_npy(std::span<const unsigned char> bytes, const std::string& file, const std::string& where,
                   std::uint64_t max_elements) {
  const std::string prefix = where.empty() ? "" : where + ": ";
  const auto fail = [&](const std::string& detail) { throw MotionFileError(file, 0, prefix + detail); };
  static constexpr unsigned char kMagic[6] = {0x93, 'N', 'U', 'M', 'P', 'Y'};
  if (bytes.size() < 10 || std::memcmp(bytes.data(), kMagic, 6) != 0)
    fail("expected the .npy magic \\x93NUMPY, found " +
         quote_input(std::string_view(reinterpret_cast<const char*>(bytes.data()), std::min<std::size_t>(bytes.size(), 6))));
  const int major = bytes[6];
  if (major < 1 || major > 3) fail("expected .npy format version 1, 2 or 3, found " + std::to_string(major));
  const std::size_t preamble = major == 1 ? 10 : 12;
  if (bytes.size() < preamble) fail("expected a " + std::to_string(preamble) + "-byte .npy preamble, found the data ending");
  const std::uint64_t header_length = little_endian(bytes.data() + 8, major == 1 ? 2 : 4);
  if (header_length > bytes.size() - preamble)
    fail("expected a header of " + std::to_string(header_length) + " bytes, found " + std::to_string(bytes.size() - preamble) +
         " bytes left (truncated)");
  const std::string_view header(reinterpret_cast<const char*>(bytes.data() + preamble), header_length);
  if (header.empty() || header.back() != '\n') fail("expected the npy header to end with a newline, found none");

  NpyArray array;
  bool fortran_order = false;
  HeaderParser(header, file, where).parse(array, fortran_order);
  if (fortran_order)
    fail("expected fortran_order False (C order), found True; save with np.ascontiguousarray() first");
  int item_size = 0;
  if (array.descr == "<f4") item_size = 4;
  if (array.descr == "<f8") item_size = 8;
  if (item_size == 0) {
    const bool big_endian = !array.descr.empty() && array.descr[0] == '>';
    fail("expected dtype '<f4' or '<f8' (little-endian float32/float64), found " + quote_input(array.descr) +
         (big_endian ? " (big-endian)" : ""));
  }
  std::uint64_t count = 1;
  for (const std::int64_t dimension : array.shape) {
    const auto d = static_cast<std::uint64_t>(dimension);
    if (d != 0 && count > max_elements / d)
      fail("expected at most " + std::to_string(max_elements) + " elements, found a larger shape");
    count *= d;
  }
  if (count > max_elements) fail("expected at most " + std::to_string(max_elements) + " elements, found " + std::to_string(count));
  const std::uint64_t data_bytes = bytes.size() - preamble - header_length;
  if (data_bytes != count * static_cast<std::uint64_t>(item_size))
    fail("expected " + std::to_string(count * static_cast<std::uint64_t>(item_size)) + " data bytes for " +
         std::to_string(count) + " elements of " + array.descr + ", found " + std::to_string(data_bytes));
  array.data.resize(static_cast<std::size_t>(count));
  const unsigned char* p = bytes.data() + preamble + header_length;
  for (std::size_t i = 0; i < array.data.size(); ++i, p += item_size) {
    // Assembled byte by byte, so the result does not depend on the host's byte order.
    if (item_size == 4) {
      array.data[i] = std::bit_cast<float>(static_cast<std::uint32_t>(little_endian(p, 4)));
    } else {
      array.data[i] = std::bit_cast<double>(little_endian(p, 8));
    }
  }
  return array;
}

NpyArray load_npy(const std::string& path) {
  const std::vector<unsigned char> bytes = read_file_bytes(path, std::uint64_t{1} << 31);
  return parse_npy(bytes, path);
}

}  // namespace mpyr::humanoid
