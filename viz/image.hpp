// An 8-bit RGB raster with a depth buffer, and its PNG writer (libpng).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace mpyr::viz {

using Rgb = std::array<std::uint8_t, 3>;

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, top row first
  std::vector<float> depth;       // camera-space distance along the view axis; +inf = nothing drawn

  Image() = default;
  Image(int w, int h, Rgb fill)
      : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3), depth(static_cast<size_t>(w) * h,
                                                                        std::numeric_limits<float>::infinity()) {
    for (size_t i = 0; i < rgb.size(); i += 3) {
      rgb[i] = fill[0];
      rgb[i + 1] = fill[1];
      rgb[i + 2] = fill[2];
    }
  }
  Rgb at(int x, int y) const {
    const size_t i = (static_cast<size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  void set(int x, int y, Rgb c) {
    const size_t i = (static_cast<size_t>(y) * width + x) * 3;
    rgb[i] = c[0];
    rgb[i + 1] = c[1];
    rgb[i + 2] = c[2];
  }
  // Copies `cell` into this image with its top-left corner at (x0, y0).
  void blit(const Image& cell, int x0, int y0);
};

// Writes an 8-bit RGB PNG with fixed settings and no timestamp, so equal images give equal files.
// Throws std::runtime_error naming the path.
void write_png(const Image& image, const std::string& path);
// Reads an 8-bit RGB PNG written by write_png (for tests). Throws std::runtime_error naming the path.
Image read_png(const std::string& path);

}  // namespace mpyr::viz
