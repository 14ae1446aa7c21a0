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
#include "hvsph/io/output_file.hpp"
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

//! A zlib stream (RFC 1950) of `data` in stored deflate blocks (RFC 1951 §3.2.4) of at most
//! 65535 bytes each.
inline std::vector<std::uint8_t> zlib_stored(std::span<const std::uint8_t> data) {
  constexpr std::size_t block = 65535;
  std::vector<std::uint8_t> out{0x78, 0x01};  // deflate, 32 KiB window, no dictionary
  std::size_t offset = 0;
  do {
    const std::size_t length = std::min(block, data.size() - offset);
    const bool final = offset + length == data.size();
    const auto len = static_cast<std::uint16_t>(length);
    const auto nlen = static_cast<std::uint16_t>(~len);
    out.push_back(final ? 1 : 0);  // BFINAL, BTYPE = 00 (stored)
    out.push_back(static_cast<std::uint8_t>(len & 0xFFu));
    out.push_back(static_cast<std::uint8_t>(len >> 8));
    out.push_back(static_cast<std::uint8_t>(nlen & 0xFFu));
    out.push_back(static_cast<std::uint8_t>(nlen >> 8));
    const auto first = data.begin() + static_cast<std::ptrdiff_t>(offset);
    out.insert(out.end(), first, first + static_cast<std::ptrdiff_t>(length));
    offset += length;
  } while (offset < data.size());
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
//! bytes a pixel: filter 0 on every row, the rows in stored (uncompressed) deflate blocks.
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
    filtered.push_back(0);  // filter type None
    const auto first = rgb.begin() + static_cast<std::ptrdiff_t>(r * row);
    filtered.insert(filtered.end(), first, first + static_cast<std::ptrdiff_t>(row));
  }
  std::vector<std::uint8_t> header;
  detail::append_big_endian(header, static_cast<std::uint32_t>(width));
  detail::append_big_endian(header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // depth 8, RGB, deflate, filter 0, no interlace
  const std::vector<std::uint8_t> stream = detail::zlib_stored(filtered);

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

//! An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r;
  std::uint8_t g;
  std::uint8_t b;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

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

//! Image size and framing of write_side_view_png.
struct SideViewStyle {
  int width = 1200;               //!< image width, pixels
  int height = 800;               //!< image height, pixels
  double margin_fraction = 0.05;  //!< blank margin on each side, a fraction of width and height
  bool mirror_axis = false;       //!< also draw each particle at -x[1] (RZ mirrored in the axis)
  //! The region shown, {x0_min, x0_max, x1_min, x1_max}; default: every particle's disc.
  std::optional<std::array<double, 4>> window;
};

namespace detail {

//! A white RGB image that discs and lines are painted on.
struct Canvas {
  int width;
  int height;
  std::vector<std::uint8_t> rgb;

  Canvas(int w, int h)
      : width(w),
        height(h),
        rgb(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 255) {}

  //! Sets pixel (column i, row j from the top).
  void set(int i, int j, Rgb c) {
    const std::size_t k = 3 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(width) +
                               static_cast<std::size_t>(i));
    rgb[k] = c.r;
    rgb[k + 1] = c.g;
    rgb[k + 2] = c.b;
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
};

}  // namespace detail

//! Writes a side view of the particles as a PNG: coordinate 0 (z, the impact direction) to the
//! right, coordinate 1 (r in RZ, y in 2D and 3D) up, at equal scale on both axes, the discs'
//! bounding box fitted within the margins. Each particle is a disc of radius h/2 (at least one
//! pixel) in its material_colour on white; in 3D only the section |x[2]| < h/2 is drawn. With
//! mirror_axis every particle is drawn also at -x[1], and a one-pixel black line marks r = 0.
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
  if (style.window) std::tie(x_min, x_max, y_min, y_max) = std::tuple_cat(*style.window);
  const double inner = 1.0 - 2.0 * style.margin_fraction;
  const double scale_x = x_max > x_min ? inner * style.width / (x_max - x_min)
                                       : std::numeric_limits<double>::infinity();
  const double scale_y = y_max > y_min ? inner * style.height / (y_max - y_min)
                                       : std::numeric_limits<double>::infinity();
  const double scale = std::isfinite(std::min(scale_x, scale_y)) ? std::min(scale_x, scale_y) : 1.0;
  const double x_centre = 0.5 * (x_min + x_max);
  const double y_centre = 0.5 * (y_min + y_max);
  const auto column = [&](double x) { return 0.5 * style.width + (x - x_centre) * scale; };
  const auto row = [&](double y) { return 0.5 * style.height - (y - y_centre) * scale; };

  detail::Canvas canvas(style.width, style.height);
  for (const Disc& c : discs) {
    canvas.fill_disc(column(c.x), row(c.y), std::max(1.0, c.radius * scale), c.colour);
  }
  if (style.mirror_axis) {
    const double axis = row(0.0);
    if (axis >= 0.0 && axis < style.height) {
      const int j = detail::Canvas::pixel(axis, style.height);
      for (int i = 0; i < style.width; ++i) canvas.set(i, j, {0, 0, 0});
    }
  }
  write_png(file, style.width, style.height, canvas.rgb);
}

}  // namespace hvsph
