#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <tuple>
#include <filesystem>
#include <fstream>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "hvsph/concepts.hpp"
#include "hvsph/detail/checks.hpp"
#include "hvsph/io/canvas.hpp"
#include "hvsph/io/output_file.hpp"
#include "hvsph/io/plot_axes.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

namespace detail {

//! Table of the byte-wise CRC-32 (reflected polynomial 0xEDB88320).
constexpr std::array<std::uint32_t, 256> make_crc32_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}

//! The CRC-32 table, computed at compile time.
inline constexpr std::array<std::uint32_t, 256> crc32_table = make_crc32_table();

//! CRC-32 of PNG chunks and zip (ISO 3309): of `bytes`, or of the bytes that gave `previous`
//! followed by `bytes`.
constexpr std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t previous = 0) {
  std::uint32_t c = ~previous;
  for (const std::uint8_t b : bytes) c = crc32_table[(c ^ b) & 0xFFu] ^ (c >> 8);
  return ~c;
}

//! Adler-32 checksum of zlib streams (RFC 1950): of `bytes`, or of the bytes that gave
//! `previous` followed by `bytes`.
constexpr std::uint32_t adler32(std::span<const std::uint8_t> bytes, std::uint32_t previous = 1) {
  constexpr std::uint32_t modulus = 65521;
  std::uint32_t a = previous & 0xFFFFu;
  std::uint32_t b = previous >> 16;
  for (const std::uint8_t byte : bytes) {
    a = (a + byte) % modulus;
    b = (b + a) % modulus;
  }
  return (b << 16) | a;
}

//! Appends `value` to `out` in big-endian (network) order.
inline void append_big_endian(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) {
    out.push_back(static_cast<std::uint8_t>(value >> shift));
  }
}

//! Bits into bytes, least significant first, as a deflate stream holds them (RFC 1951 §3.1.1).
class DeflateBits {
 public:
  explicit DeflateBits(std::vector<std::uint8_t>& out) : out_(out) {}
  //! The n low bits of `value`, its least significant first.
  void put(std::uint32_t value, int n) {
    buffer_ |= static_cast<std::uint64_t>(value) << count_;
    count_ += n;
    for (; count_ >= 8; count_ -= 8, buffer_ >>= 8) {
      out_.push_back(static_cast<std::uint8_t>(buffer_ & 0xFFu));
    }
  }
  //! A Huffman code of n bits, its most significant bit first (RFC 1951 §3.1.1).
  void put_code(std::uint32_t code, int n) {
    std::uint32_t reversed = 0;
    for (int k = 0; k < n; ++k) reversed |= ((code >> k) & 1u) << (n - 1 - k);
    put(reversed, n);
  }
  //! Pads the last byte with zeros.
  void flush() {
    if (count_ > 0) out_.push_back(static_cast<std::uint8_t>(buffer_ & 0xFFu));
    buffer_ = 0;
    count_ = 0;
  }

 private:
  std::vector<std::uint8_t>& out_;
  std::uint64_t buffer_ = 0;
  int count_ = 0;
};

//! Literal/length symbol 0-287 in deflate's fixed Huffman code (RFC 1951 §3.2.6).
inline void put_fixed_symbol(DeflateBits& bits, int symbol) {
  const auto s = static_cast<std::uint32_t>(symbol);
  if (symbol < 144) {
    bits.put_code(0x30u + s, 8);
  } else if (symbol < 256) {
    bits.put_code(0x190u + s - 144u, 9);
  } else if (symbol < 280) {
    bits.put_code(s - 256u, 7);
  } else {
    bits.put_code(0xC0u + s - 280u, 8);
  }
}

//! A match of `length` (3-258) bytes at distance 1, the byte before it repeated: its length
//! code and extra bits (RFC 1951 §3.2.5), then distance code 0 (5 bits, fixed code).
inline void put_repeat(DeflateBits& bits, int length) {
  static constexpr std::array<int, 29> base{3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                            15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                            67, 83, 99, 115, 131, 163, 195, 227, 258};
  static constexpr std::array<int, 29> extra{0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                             2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  std::size_t k = base.size() - 1;
  while (base[k] > length) --k;
  put_fixed_symbol(bits, 257 + static_cast<int>(k));
  bits.put(static_cast<std::uint32_t>(length - base[k]), extra[k]);
  bits.put_code(0, 5);
}

//! A zlib stream (RFC 1950) of `data` in one deflate block of fixed Huffman codes (RFC 1951
//! §3.2.6) whose only matches repeat the byte before: runs of equal bytes, which PNG's Sub
//! filter makes of an image's flat colours, cost about 15 bits per 258 bytes.
inline std::vector<std::uint8_t> zlib_runs(std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> out{0x78, 0x01};  // deflate, 32 KiB window, no dictionary
  DeflateBits bits(out);
  bits.put(1, 1);  // BFINAL
  bits.put(1, 2);  // BTYPE 01: fixed Huffman codes
  for (std::size_t i = 0; i < data.size();) {
    std::size_t run = 0;
    if (i > 0) {
      while (i + run < data.size() && run < 258 && data[i + run] == data[i - 1]) ++run;
    }
    if (run >= 3) {
      put_repeat(bits, static_cast<int>(run));
      i += run;
    } else {
      put_fixed_symbol(bits, data[i]);
      ++i;
    }
  }
  put_fixed_symbol(bits, 256);  // end of block
  bits.flush();
  append_big_endian(out, adler32(data));
  return out;
}

//! Writes one PNG chunk: length, type, data, CRC-32 of type and data.
inline void write_png_chunk(std::ofstream& out, const char (&type)[5],
                            std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> chunk;
  chunk.reserve(data.size() + 12);
  append_big_endian(chunk, static_cast<std::uint32_t>(data.size()));
  chunk.insert(chunk.end(), type, type + 4);
  chunk.insert(chunk.end(), data.begin(), data.end());
  append_big_endian(chunk, crc32(std::span(chunk).subspan(4)));
  out.write(reinterpret_cast<const char*>(chunk.data()),
            static_cast<std::streamsize>(chunk.size()));
}

}  // namespace detail

//! Writes an 8-bit RGB PNG of `width` × `height` pixels, `rgb` row by row from the top, three
//! bytes a pixel: the Sub filter on every row (each byte less the one a pixel before, PNG
//! §9.2), compressed as detail::zlib_runs does.
//! Throws std::invalid_argument naming width, height or rgb.size(), std::runtime_error naming
//! the file if it cannot be written.
inline void write_png(const std::filesystem::path& file, int width, int height,
                      std::span<const std::uint8_t> rgb) {
  detail::require(width > 0, "write_png", "width", "> 0", width);
  detail::require(height > 0, "write_png", "height", "> 0", height);
  const auto row = 3 * static_cast<std::size_t>(width);
  const std::size_t expected = row * static_cast<std::size_t>(height);
  detail::require(rgb.size() == expected, "write_png", "rgb.size()",
                  "3 * width * height = " + std::to_string(expected), rgb.size());

  std::vector<std::uint8_t> filtered;
  filtered.reserve(expected + static_cast<std::size_t>(height));
  for (std::size_t r = 0; r < static_cast<std::size_t>(height); ++r) {
    filtered.push_back(1);  // filter type Sub
    const std::uint8_t* line = rgb.data() + r * row;
    for (std::size_t k = 0; k < row; ++k) {
      filtered.push_back(static_cast<std::uint8_t>(line[k] - (k >= 3 ? line[k - 3] : 0)));
    }
  }
  std::vector<std::uint8_t> header;
  detail::append_big_endian(header, static_cast<std::uint32_t>(width));
  detail::append_big_endian(header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // depth 8, RGB, deflate, filter 0, no interlace
  const std::vector<std::uint8_t> stream = detail::zlib_runs(filtered);

  std::ofstream out = detail::open_output(file, "write_png", std::ios::binary);
  constexpr std::uint8_t signature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  out.write(reinterpret_cast<const char*>(signature), sizeof signature);
  detail::write_png_chunk(out, "IHDR", header);
  constexpr std::size_t idat_size = std::size_t{1} << 20;
  for (std::size_t offset = 0; offset < stream.size(); offset += idat_size) {
    const std::size_t length = std::min(idat_size, stream.size() - offset);
    detail::write_png_chunk(out, "IDAT", std::span(stream).subspan(offset, length));
  }
  detail::write_png_chunk(out, "IEND", {});
  detail::close_output(out, file, "write_png");
}

//! Colour of a material in side views: 0 (projectile) dark red, 1 (plate) steel blue, then
//! goldenrod, forest green, dark violet, dark orange, teal and grey, repeating.
inline Rgb material_colour(std::uint16_t material) {
  static constexpr std::array<Rgb, 8> palette{{{150, 20, 30},
                                               {70, 130, 180},
                                               {218, 165, 32},
                                               {34, 139, 34},
                                               {110, 50, 160},
                                               {230, 120, 0},
                                               {0, 128, 128},
                                               {100, 100, 100}}};
  return palette[material % palette.size()];
}

//! Image size, framing and annotation of write_side_view_png.
struct SideViewStyle {
  int width = 1200;               //!< image width, pixels
  int height = 800;               //!< image height, pixels
  double margin_fraction = 0.05;  //!< blank margin on each side, a fraction of the plot area
  bool mirror_axis = false;       //!< also draw each particle at -x[1] (RZ mirrored in the axis)
  //! The region shown, {x0_min, x0_max, x1_min, x1_max}; default: every particle's disc.
  std::optional<std::array<double, 4>> window{};
  bool axes = true;  //!< a frame with ticks, tick labels and axis names around the plot area
  std::string length_unit = "mm";  //!< unit of the axes' names, "z (mm)"; empty: none
  //! Names of coordinates 0 and 1 on the axes; empty: z and r in RZ, x and y otherwise.
  std::string x_name{}, y_name{};
  std::optional<double> time{};  //!< "t = 7.2 us" above the plot where given
  std::string time_unit = "us";  //!< unit of the time label
  //! Legend names of materials 0, 1, ... (an empty name is left out); no legend when empty.
  std::vector<std::string> material_names{};
  int text_scale = 0;  //!< pixels per font pixel; 0: detail::text_scale_for(width, height)
};

namespace detail {

//! The text scale of `style`.
inline int side_view_text_scale(const SideViewStyle& style) {
  return style.text_scale > 0 ? style.text_scale : text_scale_for(style.width, style.height);
}

//! Whether a side view in `style` has a band above the plot (time label or legend).
inline bool side_view_has_header(const SideViewStyle& style) {
  return style.time || std::any_of(style.material_names.begin(), style.material_names.end(),
                                   [](const std::string& n) { return !n.empty(); });
}

}  // namespace detail

//! The frame of a side view in `style` of the region `bounds` = {x0_min, x0_max, x1_min,
//! x1_max} (style.window replaces it where given): the plot area, the image without the bands
//! of the axes and of the time label and legend, shows the region's centre at its centre at
//! equal scale on both axes, the region fitted within style.margin_fraction of the plot area on
//! each side. A degenerate region is shown at one pixel per unit. A test can place a coordinate
//! at its pixel with the frame's column() and row().
inline PlotFrame side_view_frame(const SideViewStyle& style, std::array<double, 4> bounds) {
  if (style.window) bounds = *style.window;
  const int scale = detail::side_view_text_scale(style);
  PlotFrame f;
  f.left = 0;
  f.top = 0;
  f.right = style.width - 1;
  f.bottom = style.height - 1;
  if (style.axes) {
    f.top = detail::side_view_has_header(style) ? detail::header_band(scale)
                                                : detail::bare_top_band(scale);
    f.bottom = style.height - 1 - detail::axes_bottom_band(scale);
    f.right = style.width - 1 - detail::axes_right_band(scale);
  } else if (detail::side_view_has_header(style)) {
    f.top = detail::header_band(scale);
  }
  const auto [x_min, x_max, y_min, y_max] = bounds;
  const double x_centre = 0.5 * (x_min + x_max);
  const double y_centre = 0.5 * (y_min + y_max);
  const double inner = 1.0 - 2.0 * style.margin_fraction;
  // The left band holds the widest y tick label, which depends on the scale: two passes.
  for (int pass = 0; pass < (style.axes ? 2 : 1); ++pass) {
    if (style.axes) {
      const int label = pass == 0 ? text_width("-00.0", scale) : detail::widest_y_label(f, scale);
      f.left = detail::axes_left_band(scale) + label;
    }
    const int w = std::max(1, f.right + 1 - f.left);
    const int h = std::max(1, f.bottom + 1 - f.top);
    f.right = f.left + w - 1;
    f.bottom = f.top + h - 1;
    const double scale_x =
        x_max > x_min ? inner * w / (x_max - x_min) : std::numeric_limits<double>::infinity();
    const double scale_y =
        y_max > y_min ? inner * h / (y_max - y_min) : std::numeric_limits<double>::infinity();
    const double s = std::isfinite(std::min(scale_x, scale_y)) ? std::min(scale_x, scale_y) : 1.0;
    f.x_lo = x_centre - 0.5 * w / s;
    f.x_hi = x_centre + 0.5 * w / s;
    f.y_lo = y_centre - 0.5 * h / s;
    f.y_hi = y_centre + 0.5 * h / s;
  }
  return f;
}

//! Writes a side view of the particles as a PNG: coordinate 0 (z, the impact direction) to the
//! right, coordinate 1 (r in RZ, y in 2D and 3D) up, at equal scale on both axes, the discs'
//! bounding box (or style.window) fitted within the margins of the plot area (side_view_frame).
//! Each particle is a disc of radius h/2 (at least one pixel, at most twice the median's) in its
//! material_colour on white; in 3D only the section |x[2]| < h/2 is drawn. With mirror_axis every
//! particle is drawn also at -x[1], and a one-pixel black line marks r = 0. With style.axes a
//! frame with outward ticks at nice steps (nice_ticks), their labels and the axes' names in
//! style.length_unit; above the plot the time label (style.time) at the left and the legend of
//! style.material_names at the right.
//! Throws std::invalid_argument for a bad style or particle field, std::runtime_error naming the
//! file if it cannot be written.
template <Dimension D>
requires(D::dims >= 2) void write_side_view_png(const std::filesystem::path& file,
                                                const Particles<D>& particles,
                                                const SideViewStyle& style = {}) {
  const char* where = "write_side_view_png";
  detail::require_positive(where, "style.width", style.width);
  detail::require_positive(where, "style.height", style.height);
  detail::require(style.margin_fraction >= 0.0 && style.margin_fraction < 0.5, where,
                  "style.margin_fraction", "in [0, 0.5)", style.margin_fraction);
  detail::require(style.text_scale >= 0, where, "style.text_scale", ">= 0", style.text_scale);
  if (style.time) {
    detail::require(std::isfinite(*style.time), where, "style.time", "finite", *style.time);
  }
  if (style.window) {
    const auto [x0, x1, y0, y1] = *style.window;
    detail::require(std::isfinite(x0) && std::isfinite(x1) && x1 > x0, where, "style.window[1]",
                    "finite and > style.window[0] = " + detail::to_text(x0), x1);
    detail::require(std::isfinite(y0) && std::isfinite(y1) && y1 > y0, where, "style.window[3]",
                    "finite and > style.window[2] = " + detail::to_text(y0), y1);
  }
  const std::size_t n = particles.size();
  const std::string rule = "== particles.size() = " + std::to_string(n);
  detail::require(particles.h.size() == n, where, "particles.h.size()", rule, particles.h.size());
  detail::require(particles.material.size() == n, where, "particles.material.size()", rule,
                  particles.material.size());

  struct Disc {
    double x, y, radius;
    Rgb colour;
  };
  // A particle is drawn with radius h/2, at most twice the median's, so that the few far
  // expanded particles of a debris cloud (huge h) do not paint over the picture.
  std::vector<double> sorted_h(particles.h.begin(), particles.h.end());
  std::nth_element(sorted_h.begin(), sorted_h.begin() + static_cast<std::ptrdiff_t>(n / 2),
                   sorted_h.end());
  const double largest_radius = n > 0 ? sorted_h[n / 2] : 0.0;
  std::vector<Disc> discs;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& x = particles.x[i];
    const double radius = std::min(0.5 * particles.h[i], largest_radius);
    for (int d = 0; d < D::dims; ++d) {
      detail::require(std::isfinite(x[d]), where, "particles.x[" + std::to_string(i) + "]",
                      "finite", x[d]);
    }
    detail::require(std::isfinite(radius) && radius >= 0.0, where,
                    "particles.h[" + std::to_string(i) + "]", "finite and >= 0", particles.h[i]);
    if constexpr (D::dims >= 3) {
      if (std::abs(x[2]) >= radius) continue;
    }
    const Rgb colour = material_colour(particles.material[i]);
    discs.push_back({x[0], x[1], radius, colour});
    if (style.mirror_axis) discs.push_back({x[0], -x[1], radius, colour});
  }

  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  for (std::size_t k = 0; k < discs.size(); ++k) {
    const Disc& c = discs[k];
    x_min = k == 0 ? c.x - c.radius : std::min(x_min, c.x - c.radius);
    x_max = k == 0 ? c.x + c.radius : std::max(x_max, c.x + c.radius);
    y_min = k == 0 ? c.y - c.radius : std::min(y_min, c.y - c.radius);
    y_max = k == 0 ? c.y + c.radius : std::max(y_max, c.y + c.radius);
  }
  const PlotFrame f = side_view_frame(style, {x_min, x_max, y_min, y_max});
  const double scale = (f.right + 1 - f.left) / (f.x_hi - f.x_lo);  // pixels per unit length

  detail::Canvas canvas(style.width, style.height);
  for (const Disc& c : discs) {
    canvas.fill_disc(f.column(c.x), f.row(c.y), std::max(1.0, c.radius * scale), c.colour);
  }
  if (style.mirror_axis) {
    const double axis = f.row(0.0);
    if (axis >= f.top && axis < f.bottom + 1) {
      const int j = detail::Canvas::pixel(axis, style.height);
      canvas.fill_rect(f.left, j, f.right, j, detail::ink);
    }
  }
  // What lies outside the plot area is cleared for the axes, the time label and the legend.
  canvas.clear_around(f.left, f.top, f.right, f.bottom, 0, 0, style.width - 1, style.height - 1);
  const int text_scale = detail::side_view_text_scale(style);
  if (style.axes) {
    const std::string x_name = !style.x_name.empty() ? style.x_name : D::has_axis ? "z" : "x";
    const std::string y_name = !style.y_name.empty() ? style.y_name : D::has_axis ? "r" : "y";
    detail::draw_axes(canvas, f, detail::axis_name(x_name, style.length_unit),
                      detail::axis_name(y_name, style.length_unit), 3 * text_scale, text_scale);
  }
  const int header_top = 5 * text_scale;
  if (style.time) {
    canvas.text(f.left, header_top, detail::time_label(*style.time, style.time_unit), text_scale,
                detail::ink);
  }
  std::vector<detail::LegendEntry> legend;
  for (std::size_t k = 0; k < style.material_names.size(); ++k) {
    if (style.material_names[k].empty()) continue;
    legend.push_back({style.material_names[k], material_colour(static_cast<std::uint16_t>(k))});
  }
  if (!legend.empty()) detail::draw_legend(canvas, f.right, header_top, legend, text_scale);
  write_png(file, style.width, style.height, canvas.rgb);
}

}  // namespace hvsph
