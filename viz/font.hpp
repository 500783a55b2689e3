// A built-in 5x7 bitmap font for cell labels (digits, letters shown upper case, common symbols).
#pragma once

#include <string>

#include "viz/image.hpp"

namespace mpyr::viz {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;  // pixels at scale 1

// Width in pixels of `text` drawn at `scale`.
inline int text_width(const std::string& text, int scale) {
  return text.empty() ? 0 : (static_cast<int>(text.size()) * kGlyphAdvance - 1) * scale;
}
// Draws `text` with its top-left corner at (x, y); pixels outside the image are skipped.
// Characters without a glyph are drawn as '?'.
void draw_text(Image& image, int x, int y, const std::string& text, Rgb color, int scale);
// Fills the rectangle [x, x+w) x [y, y+h), clipped to the image.
void fill_rect(Image& image, int x, int y, int w, int h, Rgb color);

}  // namespace mpyr::viz
