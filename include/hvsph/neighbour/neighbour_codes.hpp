#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <span>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hvsph {

//! Neighbour lists stored as 16-bit codes (CellList): about half the memory of 32-bit indices.
//!
//! A list is one or more runs of particle indices. Within a run each code is the difference d
//! from the previous index plus `bias` (|d| ≤ 0x7FFF: codes 1 .. 0xFFFF). Code 0 is an escape:
//! the next two codes are an index, low half first; every run starts with one, as does a
//! difference too large for a code. The solver keeps particles in cell order and lists them in
//! cell order, so consecutive neighbours are close in memory and their differences small.
namespace neighbour_codes {

inline constexpr std::uint16_t escape = 0;
inline constexpr std::uint32_t bias = 0x8000;
inline constexpr std::uint32_t largest_difference = bias - 1;  //!< the largest |d| a code holds
inline constexpr std::size_t escape_size = 3;                  //!< codes of an escaped index

//! Whether the difference d = j - previous (modulo 2^32) has |d| ≤ limit; `limit` is at most
//! largest_difference in every function here (CellList checks its own).
inline bool within(std::uint32_t d, std::uint32_t limit) { return d + limit <= 2 * limit; }

//! Whether j follows `previous` in one code (|j - previous| ≤ limit).
inline bool fits(std::uint32_t j, std::uint32_t previous, std::uint32_t limit) {
  return within(j - previous, limit);
}

//! Codes index j takes after `previous` in a run (none when `first`).
inline std::size_t size(std::uint32_t j, std::uint32_t previous, bool first, std::uint32_t limit) {
  return !first && fits(j, previous, limit) ? 1 : escape_size;
}

//! Appends j to a run whose last index was `previous` (none when `first`): the difference when
//! |j - previous| ≤ limit, else an escape.
inline std::uint16_t* put(std::uint16_t* out, std::uint32_t j, std::uint32_t previous, bool first,
                          std::uint32_t limit) {
  if (!first && fits(j, previous, limit)) {
    *out = static_cast<std::uint16_t>(j - previous + bias);  // modulo 2^16: d + bias
    return out + 1;
  }
  out[0] = escape;
  out[1] = static_cast<std::uint16_t>(j & 0xFFFFu);
  out[2] = static_cast<std::uint16_t>(j >> 16);
  return out + escape_size;
}

//! Appends the run of indices run[0 .. count) (room for escape_size · count codes): one loop
//! without branches, which the compiler vectorises, when every difference fits in a code, else
//! index by index. Returns the end.
inline std::uint16_t* put_run(std::uint16_t* out, const std::uint32_t* run, std::size_t count,
                              std::uint32_t limit) {
  if (count == 0) return out;
  out = put(out, run[0], 0, true, limit);
  std::uint32_t all_fit = 1;
  for (std::size_t s = 1; s < count; ++s) {
    const std::uint32_t d = run[s] - run[s - 1];  // modulo 2^32
    all_fit &= static_cast<std::uint32_t>(within(d, limit));
    out[s - 1] = static_cast<std::uint16_t>(d + bias);
  }
  if (all_fit != 0) return out + (count - 1);
  for (std::size_t s = 1; s < count; ++s) out = put(out, run[s], run[s - 1], false, limit);
  return out;
}

//! Decodes the one code (or escape) at `next`, the index after `previous`; advances `next`.
inline std::uint32_t next_index(const std::uint16_t*& next, std::uint32_t previous) {
  const std::uint32_t code = *next++;
  if (code != escape) return previous + code - bias;  // modulo 2^32: previous + d
  const std::uint32_t j = std::uint32_t{next[0]} | (std::uint32_t{next[1]} << 16);
  next += 2;
  return j;
}

//! Whether none of the four 16-bit codes in `four` is an escape (a zero lane).
inline bool no_escape(std::uint64_t four) {
  constexpr std::uint64_t ones = 0x0001'0001'0001'0001u, highs = 0x8000'8000'8000'8000u;
  return ((four - ones) & ~four & highs) == 0;
}

#if defined(__SSE2__)
//! Decodes eight codes, none of them an escape, after index j into out[0 .. 8); returns the last.
inline std::uint32_t decode_eight(const std::uint16_t* codes, std::uint32_t j, std::uint32_t* out) {
  const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(codes));
  // d = code - bias as an int16 (the sign bit flipped), sign-extended to int32
  const __m128i d = _mm_xor_si128(c, _mm_set1_epi16(static_cast<short>(bias)));
  __m128i low = _mm_srai_epi32(_mm_unpacklo_epi16(d, d), 16);
  __m128i high = _mm_srai_epi32(_mm_unpackhi_epi16(d, d), 16);
  // inclusive prefix sums of four lanes each, then j and the low half's total added
  low = _mm_add_epi32(low, _mm_slli_si128(low, 4));
  low = _mm_add_epi32(low, _mm_slli_si128(low, 8));
  high = _mm_add_epi32(high, _mm_slli_si128(high, 4));
  high = _mm_add_epi32(high, _mm_slli_si128(high, 8));
  low = _mm_add_epi32(low, _mm_set1_epi32(static_cast<int>(j)));  // modulo 2^32, as unsigned
  high = _mm_add_epi32(high, _mm_shuffle_epi32(low, 0xFF));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), low);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 4), high);
  return static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_shuffle_epi32(high, 0xFF)));
}

//! Whether none of the eight codes at `codes` is an escape.
inline bool no_escape_in_eight(const std::uint16_t* codes) {
  const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(codes));
  return _mm_movemask_epi8(_mm_cmpeq_epi16(c, _mm_setzero_si128())) == 0;
}
#endif

//! Decodes the codes [begin, end) into out (room for end - begin indices); returns the end of
//! what it wrote. Eight codes at a time (SSE2) or four (elsewhere) while none is an escape.
inline std::uint32_t* decode(const std::uint16_t* begin, const std::uint16_t* end,
                             std::uint32_t* out) {
  const std::uint16_t* next = begin;
  std::uint32_t j = 0;
  while (next != end) {
#if defined(__SSE2__)
    if (end - next >= 8 && no_escape_in_eight(next)) {
      j = decode_eight(next, j, out);
      out += 8;
      next += 8;
      continue;
    }
#endif
    if (end - next >= 4) {
      std::uint64_t four = 0;
      std::memcpy(&four, next, sizeof four);
      if (no_escape(four)) {
        // unsigned arithmetic modulo 2^32: j + code - bias is j + d
        j += static_cast<std::uint32_t>(four & 0xFFFFu) - bias;
        out[0] = j;
        j += static_cast<std::uint32_t>((four >> 16) & 0xFFFFu) - bias;
        out[1] = j;
        j += static_cast<std::uint32_t>((four >> 32) & 0xFFFFu) - bias;
        out[2] = j;
        j += static_cast<std::uint32_t>(four >> 48) - bias;
        out[3] = j;
        out += 4;
        next += 4;
        continue;
      }
    }
    j = next_index(next, j);
    *out++ = j;
  }
  return out;
}

//! End of a coded list.
struct Sentinel {};

//! Decodes a list front to back, one index at a time.
class Iterator {
 public:
  using value_type = std::uint32_t;
  using difference_type = std::ptrdiff_t;
  using iterator_concept = std::input_iterator_tag;

  Iterator() = default;
  Iterator(const std::uint16_t* begin, const std::uint16_t* end)
      : next_(begin), end_(end), done_(false) {
    advance();
  }
  std::uint32_t operator*() const { return j_; }
  Iterator& operator++() {
    advance();
    return *this;
  }
  void operator++(int) { advance(); }
  bool operator==(Sentinel) const { return done_; }

 private:
  void advance() {
    if (next_ == end_) {
      done_ = true;
      return;
    }
    j_ = next_index(next_, j_);
  }

  const std::uint16_t* next_ = nullptr;
  const std::uint16_t* end_ = nullptr;
  std::uint32_t j_ = 0;
  bool done_ = true;
};

//! One particle's coded list as a range of particle indices.
class Range {
 public:
  Range(const std::uint16_t* begin, const std::uint16_t* end) : begin_(begin), end_(end) {}
  Iterator begin() const { return {begin_, end_}; }
  static Sentinel end() { return {}; }
  bool empty() const { return begin_ == end_; }
  //! Decodes the list into `buffer` (grown as needed) and returns the indices: a tight loop, for
  //! pair loops whose bodies are too large to carry the decoder's state as well.
  std::span<const std::uint32_t> decode_into(std::vector<std::uint32_t>& buffer) const {
    const auto codes = static_cast<std::size_t>(end_ - begin_);
    if (buffer.size() < codes) buffer.resize(codes);  // indices ≤ codes
    const std::uint32_t* out = decode(begin_, end_, buffer.data());
    return {buffer.data(), static_cast<std::size_t>(out - buffer.data())};
  }
  //! Number of indices (decodes the list).
  std::size_t size() const {
    std::size_t count = 0;
    for (Iterator it = begin(); it != end(); ++it) ++count;
    return count;
  }

 private:
  const std::uint16_t* begin_;
  const std::uint16_t* end_;
};

}  // namespace neighbour_codes

//! Coded neighbour lists: particle i's codes are codes[offsets[i] .. offsets[i+1]).
struct CodedNeighbourLists {
  std::vector<std::uint64_t> offsets{0};
  std::vector<std::uint16_t> codes;
  std::size_t entries = 0;  //!< directed pairs stored

  neighbour_codes::Range of(std::size_t i) const {
    return {codes.data() + offsets[i], codes.data() + offsets[i + 1]};
  }
};

}  // namespace hvsph
