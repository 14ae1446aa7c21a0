#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace hvsph {

//! A glyph of the built-in bitmap font: 8 rows of 5 pixels from the top, bit 4 of a row its
//! leftmost pixel; rows 0-6 hold capitals and digits (the baseline under row 6), row 7 the
//! descenders of g, j, p, q, y, µ, ρ and the comma.
struct Glyph {
  std::array<std::uint8_t, 8> rows{};
  //! Whether the pixel in column `i` (0-4, from the left) of row `j` (0-7) is set.
  constexpr bool on(int i, int j) const {
    return ((rows[static_cast<std::size_t>(j)] >> (4 - i)) & 1u) != 0;
  }
  friend constexpr bool operator==(const Glyph&, const Glyph&) = default;
};

//! Columns and rows of a glyph, and the advance from one character to the next (a blank
//! column between them), in font pixels.
inline constexpr int glyph_width = 5;
inline constexpr int glyph_height = 8;
inline constexpr int glyph_advance = 6;

namespace detail {

//! A glyph from its picture: 8 rows of 5 characters, '#' a set pixel, '.' a blank one, the rows
//! separated by one space.
consteval Glyph glyph_from(const char (&picture)[48]) {
  Glyph g;
  for (int j = 0; j < glyph_height; ++j) {
    std::uint8_t row = 0;
    for (int i = 0; i < glyph_width; ++i) {
      const char c = picture[6 * j + i];
      if (c != '#' && c != '.') throw "a glyph's picture holds only '#' and '.'";
      row = static_cast<std::uint8_t>((row << 1) | (c == '#' ? 1u : 0u));
    }
    if (j + 1 < glyph_height && picture[6 * j + 5] != ' ') throw "rows are separated by a space";
    g.rows[static_cast<std::size_t>(j)] = row;
  }
  return g;
}

//! One character of the font and its glyph.
struct FontEntry {
  char32_t code;
  Glyph glyph;
};

// The glyphs are drawn for this library on a 5 x 7 grid with a descender row, in the manner of
// the 5 x 7 dot-matrix character generators of LCD controllers (e.g. Hitachi HD44780U data
// sheet, character font table); no font file is copied.
inline constexpr std::array<FontEntry, 99> font_table{{
    {U' ', glyph_from("..... ..... ..... ..... ..... ..... ..... .....")},
    {U'0', glyph_from(".###. #...# #..## #.#.# ##..# #...# .###. .....")},
    {U'1', glyph_from("..#.. .##.. ..#.. ..#.. ..#.. ..#.. .###. .....")},
    {U'2', glyph_from(".###. #...# ....# ...#. ..#.. .#... ##### .....")},
    {U'3', glyph_from("##### ...#. ..#.. ...#. ....# #...# .###. .....")},
    {U'4', glyph_from("...#. ..##. .#.#. #..#. ##### ...#. ...#. .....")},
    {U'5', glyph_from("##### #.... ####. ....# ....# #...# .###. .....")},
    {U'6', glyph_from("..##. .#... #.... ####. #...# #...# .###. .....")},
    {U'7', glyph_from("##### ....# ...#. ..#.. .#... .#... .#... .....")},
    {U'8', glyph_from(".###. #...# #...# .###. #...# #...# .###. .....")},
    {U'9', glyph_from(".###. #...# #...# .#### ....# ...#. .##.. .....")},
    {U'A', glyph_from(".###. #...# #...# ##### #...# #...# #...# .....")},
    {U'B', glyph_from("####. #...# #...# ####. #...# #...# ####. .....")},
    {U'C', glyph_from(".###. #...# #.... #.... #.... #...# .###. .....")},
    {U'D', glyph_from("###.. #..#. #...# #...# #...# #..#. ###.. .....")},
    {U'E', glyph_from("##### #.... #.... ####. #.... #.... ##### .....")},
    {U'F', glyph_from("##### #.... #.... ####. #.... #.... #.... .....")},
    {U'G', glyph_from(".###. #...# #.... #.### #...# #...# .#### .....")},
    {U'H', glyph_from("#...# #...# #...# ##### #...# #...# #...# .....")},
    {U'I', glyph_from(".###. ..#.. ..#.. ..#.. ..#.. ..#.. .###. .....")},
    {U'J', glyph_from("..### ...#. ...#. ...#. ...#. #..#. .##.. .....")},
    {U'K', glyph_from("#...# #..#. #.#.. ##... #.#.. #..#. #...# .....")},
    {U'L', glyph_from("#.... #.... #.... #.... #.... #.... ##### .....")},
    {U'M', glyph_from("#...# ##.## #.#.# #.#.# #...# #...# #...# .....")},
    {U'N', glyph_from("#...# #...# ##..# #.#.# #..## #...# #...# .....")},
    {U'O', glyph_from(".###. #...# #...# #...# #...# #...# .###. .....")},
    {U'P', glyph_from("####. #...# #...# ####. #.... #.... #.... .....")},
    {U'Q', glyph_from(".###. #...# #...# #...# #.#.# #..#. .##.# .....")},
    {U'R', glyph_from("####. #...# #...# ####. #.#.. #..#. #...# .....")},
    {U'S', glyph_from(".#### #.... #.... .###. ....# ....# ####. .....")},
    {U'T', glyph_from("##### ..#.. ..#.. ..#.. ..#.. ..#.. ..#.. .....")},
    {U'U', glyph_from("#...# #...# #...# #...# #...# #...# .###. .....")},
    {U'V', glyph_from("#...# #...# #...# #...# #...# .#.#. ..#.. .....")},
    {U'W', glyph_from("#...# #...# #...# #.#.# #.#.# #.#.# .#.#. .....")},
    {U'X', glyph_from("#...# #...# .#.#. ..#.. .#.#. #...# #...# .....")},
    {U'Y', glyph_from("#...# #...# .#.#. ..#.. ..#.. ..#.. ..#.. .....")},
    {U'Z', glyph_from("##### ....# ...#. ..#.. .#... #.... ##### .....")},
    {U'a', glyph_from("..... ..... .###. ....# .#### #...# .#### .....")},
    {U'b', glyph_from("#.... #.... #.##. ##..# #...# #...# ####. .....")},
    {U'c', glyph_from("..... ..... .###. #.... #.... #...# .###. .....")},
    {U'd', glyph_from("....# ....# .##.# #..## #...# #...# .#### .....")},
    {U'e', glyph_from("..... ..... .###. #...# ##### #.... .###. .....")},
    {U'f', glyph_from("..##. .#..# .#... ###.. .#... .#... .#... .....")},
    {U'g', glyph_from("..... ..... .#### #...# #...# .#### ....# .###.")},
    {U'h', glyph_from("#.... #.... #.##. ##..# #...# #...# #...# .....")},
    {U'i', glyph_from("..#.. ..... .##.. ..#.. ..#.. ..#.. .###. .....")},
    {U'j', glyph_from("...#. ..... ..##. ...#. ...#. ...#. #..#. .##..")},
    {U'k', glyph_from("#.... #.... #..#. #.#.. ##... #.#.. #..#. .....")},
    {U'l', glyph_from(".##.. ..#.. ..#.. ..#.. ..#.. ..#.. .###. .....")},
    {U'm', glyph_from("..... ..... ##.#. #.#.# #.#.# #...# #...# .....")},
    {U'n', glyph_from("..... ..... #.##. ##..# #...# #...# #...# .....")},
    {U'o', glyph_from("..... ..... .###. #...# #...# #...# .###. .....")},
    {U'p', glyph_from("..... ..... ####. #...# #...# ####. #.... #....")},
    {U'q', glyph_from("..... ..... .##.# #..## #...# .#### ....# ....#")},
    {U'r', glyph_from("..... ..... #.##. ##..# #.... #.... #.... .....")},
    {U's', glyph_from("..... ..... .###. #.... .###. ....# ####. .....")},
    {U't', glyph_from(".#... .#... ###.. .#... .#... .#..# ..##. .....")},
    {U'u', glyph_from("..... ..... #...# #...# #...# #..## .##.# .....")},
    {U'v', glyph_from("..... ..... #...# #...# #...# .#.#. ..#.. .....")},
    {U'w', glyph_from("..... ..... #...# #...# #.#.# #.#.# .#.#. .....")},
    {U'x', glyph_from("..... ..... #...# .#.#. ..#.. .#.#. #...# .....")},
    {U'y', glyph_from("..... ..... #...# #...# #...# .#### ....# .###.")},
    {U'z', glyph_from("..... ..... ##### ...#. ..#.. .#... ##### .....")},
    {U'.', glyph_from("..... ..... ..... ..... ..... .##.. .##.. .....")},
    {U',', glyph_from("..... ..... ..... ..... ..... .##.. ..#.. .#...")},
    {U'-', glyph_from("..... ..... ..... ##### ..... ..... ..... .....")},
    {U'+', glyph_from("..... ..#.. ..#.. ##### ..#.. ..#.. ..... .....")},
    {U'=', glyph_from("..... ..... ##### ..... ##### ..... ..... .....")},
    {U'(', glyph_from("...#. ..#.. .#... .#... .#... ..#.. ...#. .....")},
    {U')', glyph_from(".#... ..#.. ...#. ...#. ...#. ..#.. .#... .....")},
    {U'[', glyph_from(".###. .#... .#... .#... .#... .#... .###. .....")},
    {U']', glyph_from(".###. ...#. ...#. ...#. ...#. ...#. .###. .....")},
    {U'/', glyph_from("..... ....# ...#. ..#.. .#... #.... ..... .....")},
    {U':', glyph_from("..... .##.. .##.. ..... .##.. .##.. ..... .....")},
    {U';', glyph_from("..... .##.. .##.. ..... .##.. ..#.. .#... .....")},
    {U'_', glyph_from("..... ..... ..... ..... ..... ..... ..... #####")},
    {U'%', glyph_from("##... ##..# ...#. ..#.. .#... #..## ...## .....")},
    {U'*', glyph_from("..... ..#.. #.#.# .###. #.#.# ..#.. ..... .....")},
    {U'\'', glyph_from("..#.. ..#.. .#... ..... ..... ..... ..... .....")},
    {U'"', glyph_from(".#.#. .#.#. ..... ..... ..... ..... ..... .....")},
    {U'?', glyph_from(".###. #...# ....# ...#. ..#.. ..... ..#.. .....")},
    {U'!', glyph_from("..#.. ..#.. ..#.. ..#.. ..#.. ..... ..#.. .....")},
    {U'<', glyph_from("...#. ..#.. .#... #.... .#... ..#.. ...#. .....")},
    {U'>', glyph_from(".#... ..#.. ...#. ....# ...#. ..#.. .#... .....")},
    {U'#', glyph_from(".#.#. .#.#. ##### .#.#. ##### .#.#. .#.#. .....")},
    {U'|', glyph_from("..#.. ..#.. ..#.. ..#.. ..#.. ..#.. ..#.. .....")},
    {U'^', glyph_from("..#.. .#.#. #...# ..... ..... ..... ..... .....")},
    {U'~', glyph_from("..... ..... .#... #.#.# ...#. ..... ..... .....")},
    {U'&', glyph_from(".##.. #..#. #.#.. .#... #.#.# #..#. .##.# .....")},
    {U'@', glyph_from(".###. #...# #.### #.#.# #.### #.... .###. .....")},
    {U'$', glyph_from("..#.. .#### #.#.. .###. ..#.# ####. ..#.. .....")},
    {U'{', glyph_from("...#. ..#.. ..#.. .#... ..#.. ..#.. ...#. .....")},
    {U'}', glyph_from(".#... ..#.. ..#.. ...#. ..#.. ..#.. .#... .....")},
    {U'`', glyph_from(".#... ..#.. ..... ..... ..... ..... ..... .....")},
    {U'\\', glyph_from("..... #.... .#... ..#.. ...#. ....# ..... .....")},
    {U'\u00B5', glyph_from("..... ..... #...# #...# #...# #..## ###.# #....")},  // µ
    {U'\u03C1', glyph_from("..... ..... ..##. .#..# .#..# .###. .#... #....")},  // ρ
    {U'\u00B0', glyph_from(".##.. #..#. .##.. ..... ..... ..... ..... .....")},  // °
    {U'\u00D7', glyph_from("..... ..... #...# .#.#. ..#.. .#.#. #...# .....")},  // ×
}};

}  // namespace detail

//! The glyph of `code`: the printable ASCII characters, µ, ρ, ° and ×; any other character
//! draws as '?'.
constexpr Glyph glyph(char32_t code) {
  for (const detail::FontEntry& e : detail::font_table) {
    if (e.code == code) return e.glyph;
  }
  return glyph(U'?');
}

//! The characters of UTF-8 `text`; a byte that starts no valid sequence reads as '?'.
inline std::u32string decode_utf8(std::string_view text) {
  std::u32string out;
  for (std::size_t k = 0; k < text.size();) {
    const auto b = static_cast<unsigned char>(text[k]);
    const int extra = b < 0x80           ? 0
                      : (b >> 5) == 0x6  ? 1
                      : (b >> 4) == 0xE  ? 2
                      : (b >> 3) == 0x1E ? 3
                                         : -1;
    char32_t c = extra == 0 ? b : extra == 1 ? (b & 0x1Fu) : extra == 2 ? (b & 0x0Fu) : (b & 0x07u);
    bool valid = extra >= 0 && k + static_cast<std::size_t>(extra) < text.size();
    for (int n = 1; valid && n <= extra; ++n) {
      const auto next = static_cast<unsigned char>(text[k + static_cast<std::size_t>(n)]);
      valid = (next >> 6) == 0x2;
      c = (c << 6) | (next & 0x3Fu);
    }
    out.push_back(valid ? c : U'?');
    k += valid ? 1 + static_cast<std::size_t>(extra) : 1;
  }
  return out;
}

//! Width in pixels of `text` drawn at integer `scale`: glyph_advance per character less the
//! blank column after the last; 0 for an empty text.
inline int text_width(std::string_view text, int scale) {
  const auto n = static_cast<int>(decode_utf8(text).size());
  return n == 0 ? 0 : scale * (glyph_advance * n - 1);
}

}  // namespace hvsph
