// PNG encoding and decoding of Image through libpng's simplified API.
#include "viz/image.hpp"

#include <png.h>

#include <cstring>
#include <stdexcept>

namespace mpyr::viz {

void Image::blit(const Image& cell, int x0, int y0) {
  for (int y = 0; y < cell.height; ++y) {
    const int ty = y0 + y;
    if (ty < 0 || ty >= height) continue;
    for (int x = 0; x < cell.width; ++x) {
      const int tx = x0 + x;
      if (tx >= 0 && tx < width) set(tx, ty, cell.at(x, y));
    }
  }
}

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0) throw std::runtime_error(path + ": cannot write an empty image");
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error(path + ": cannot write PNG: " + why);
  }
}

Image read_png(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw std::runtime_error(path + ": cannot read PNG: " + std::string(png.message));
  }
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height), {0, 0, 0});
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error(path + ": cannot decode PNG: " + why);
  }
  return image;
}

}  // namespace mpyr::viz
