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
