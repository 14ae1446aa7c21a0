#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "hvsph/io/bitmap_font.hpp"

namespace hvsph {

//! An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r;
  std::uint8_t g;
  std::uint8_t b;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

//! The background of every picture.
inline constexpr Rgb paper{255, 255, 255};

namespace detail {

//! A white RGB image that discs, lines, rectangles and text are painted on; what falls outside
//! the image is clipped.
struct Canvas {
  int width;
  int height;
  std::vector<std::uint8_t> rgb;

  Canvas(int w, int h)
      : width(w),
        height(h),
        rgb(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 255) {}

  //! Whether pixel (column i, row j from the top) lies in the image.
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < width && j < height; }

  //! The index in `rgb` of pixel (column i, row j from the top), which must lie in the image.
  std::size_t index(int i, int j) const {
    return 3 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(i));
  }

  //! Sets pixel (column i, row j from the top), which must lie in the image.
  void set(int i, int j, Rgb c) {
    const std::size_t k = index(i, j);
    rgb[k] = c.r;
    rgb[k + 1] = c.g;
    rgb[k + 2] = c.b;
  }

  //! Sets pixel (i, j) where it lies in the image.
  void plot(int i, int j, Rgb c) {
    if (inside(i, j)) set(i, j, c);
  }

  //! The colour of pixel (i, j), which must lie in the image.
  Rgb at(int i, int j) const {
    const std::size_t k = index(i, j);
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }

  //! The pixel index in [0, n) that holds coordinate v (pixels), clamped.
  static int pixel(double v, int n) {
    return static_cast<int>(std::clamp(std::floor(v), 0.0, static_cast<double>(n - 1)));
  }

  //! Fills the pixels whose centres lie within `radius` of (x, y), in pixels.
  void fill_disc(double x, double y, double radius, Rgb c) {
    const int i1 = pixel(x + radius, width);
    const int j1 = pixel(y + radius, height);
    for (int j = pixel(y - radius, height); j <= j1; ++j) {
      for (int i = pixel(x - radius, width); i <= i1; ++i) {
        const double dx = i + 0.5 - x;
        const double dy = j + 0.5 - y;
        if (dx * dx + dy * dy <= radius * radius) set(i, j, c);
      }
    }
  }

  //! Fills the pixels of columns [i0, i1] and rows [j0, j1], clipped; none where i1 < i0 or
  //! j1 < j0.
  void fill_rect(int i0, int j0, int i1, int j1, Rgb c) {
    for (int j = std::max(j0, 0); j <= std::min(j1, height - 1); ++j) {
      for (int i = std::max(i0, 0); i <= std::min(i1, width - 1); ++i) set(i, j, c);
    }
  }

  //! Paints the pixels of columns [i0, i1] and rows [j0, j1] that lie outside the box of
  //! columns [left, right] and rows [top, bottom] in `paper`: what was drawn beyond a plot's box
  //! is cleared for its axes and labels.
  void clear_around(int left, int top, int right, int bottom, int i0, int j0, int i1, int j1) {
    fill_rect(i0, j0, i1, top - 1, paper);
    fill_rect(i0, bottom + 1, i1, j1, paper);
    fill_rect(i0, j0, left - 1, j1, paper);
    fill_rect(right + 1, j0, i1, j1, paper);
  }

  //! The one-pixel outline of the rectangle of columns [i0, i1] and rows [j0, j1].
  void stroke_rect(int i0, int j0, int i1, int j1, Rgb c) {
    fill_rect(i0, j0, i1, j0, c);
    fill_rect(i0, j1, i1, j1, c);
    fill_rect(i0, j0, i0, j1, c);
    fill_rect(i1, j0, i1, j1, c);
  }

  //! A line from pixel (i0, j0) to (i1, j1), `thickness` pixels wide (a square pen), by
  //! Bresenham's algorithm (Bresenham 1965, IBM Systems Journal 4(1), 25-30).
  void line(int i0, int j0, int i1, int j1, Rgb c, int thickness = 1) {
    const int di = std::abs(i1 - i0), dj = -std::abs(j1 - j0);
    const int si = i0 < i1 ? 1 : -1, sj = j0 < j1 ? 1 : -1;
    const int lo = -(thickness - 1) / 2, hi = thickness / 2;
    for (int err = di + dj;;) {
      fill_rect(i0 + lo, j0 + lo, i0 + hi, j0 + hi, c);
      if (i0 == i1 && j0 == j1) break;
      const int e2 = 2 * err;
      if (e2 >= dj) {
        err += dj;
        i0 += si;
      }
      if (e2 <= di) {
        err += di;
        j0 += sj;
      }
    }
  }

  //! Draws UTF-8 `text` in the built-in font (hvsph/io/bitmap_font.hpp) at integer `scale`, its
  //! top left corner (the top of the capitals) at pixel (left, top), left to right.
  void text(int left, int top, std::string_view text, int scale, Rgb c) {
    for_each_font_pixel(text, [&](int k, int i, int j) {
      const int x = left + (k * glyph_advance + i) * scale, y = top + j * scale;
      fill_rect(x, y, x + scale - 1, y + scale - 1, c);
    });
  }

  //! Draws `text` as text() does, turned a quarter turn counter-clockwise so that it reads from
  //! the bottom up (the capitals' tops to the left): its box is columns [left, left + 8 scale)
  //! and rows (bottom - text_width(text, scale), bottom].
  void text_up(int left, int bottom, std::string_view text, int scale, Rgb c) {
    for_each_font_pixel(text, [&](int k, int i, int j) {
      const int x = left + j * scale, y = bottom - (k * glyph_advance + i + 1) * scale + 1;
      fill_rect(x, y, x + scale - 1, y + scale - 1, c);
    });
  }

 private:
  //! Calls pixel(k, i, j) for every set font pixel of `text`: character k, column i, row j.
  template <class Pixel>
  static void for_each_font_pixel(std::string_view text, Pixel&& pixel) {
    int k = 0;
    for (const char32_t code : decode_utf8(text)) {
      const Glyph g = glyph(code);
      for (int j = 0; j < glyph_height; ++j) {
        for (int i = 0; i < glyph_width; ++i) {
          if (g.on(i, j)) pixel(k, i, j);
        }
      }
      ++k;
    }
  }
};

}  // namespace detail

}  // namespace hvsph
