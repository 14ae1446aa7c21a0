// Tests of the output writers (io/vtk.hpp, io/png.hpp): .vtu files of 1D, RZ and 3D particles
// have one value per particle and component in every DataArray, 3D points padded with zeros,
// and coordinates and densities that parse back exactly; a PvdSeries lists its entries with
// their times and paths relative to the .pvd after each add; CRC-32 and Adler-32 give their
// check values; a PNG parsed here byte by byte has a valid signature, IHDR, chunk CRCs, stored
// deflate blocks that concatenate to the filtered rows and a matching Adler-32; a side view of
// a two-material RZ set shows both material colours and the axis, and a 3D view only the
// section; the built-in font draws its glyphs pixel for pixel, axes take 1-2-5 tick steps, a
// side view with a window puts a coordinate at the same pixel for any particle set and draws the
// time label and the legend above the plot, a profile plot has its dots and its exact line; bad
// sizes, values and unwritable files are refused with messages naming them.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/io/png.hpp>
#include <hvsph/io/profile_png.hpp>
#include <hvsph/io/vtk.hpp>
#include <hvsph/particles.hpp>

#include <chrono>
#include <optional>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

using hvsph::Axisymmetric;
using hvsph::Line;
using hvsph::Particles;
using hvsph::Rgb;
using hvsph::Space;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::uint8_t> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::uint8_t> bytes_of(std::string_view text) { return {text.begin(), text.end()}; }

//! Value of attribute `name` in the XML tag `tag`, or "" if it has none.
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t start = tag.find(key);
  if (start == std::string::npos) return "";
  const std::size_t first = start + key.size();
  return tag.substr(first, tag.find('"', first) - first);
}

//! Every opening tag `<element ...>` of the text, in order.
std::vector<std::string> tags(const std::string& text, const std::string& element) {
  std::vector<std::string> out;
  for (std::size_t at = text.find("<" + element + " "); at != std::string::npos;
       at = text.find("<" + element + " ", at + 1)) {
    out.push_back(text.substr(at, text.find('>', at) - at + 1));
  }
  return out;
}

struct VtkArray {
  std::string type;
  int components = 0;
  std::vector<std::string> values;
};

//! The values of type T in `bytes` bytes at `data` as text (doubles in 17 digits: exact).
template <class T>
std::vector<std::string> decoded(const char* data, std::size_t bytes) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k + sizeof(T) <= bytes; k += sizeof(T)) {
    T v;
    std::memcpy(&v, data + k, sizeof v);
    std::ostringstream text;
    text.precision(17);
    if constexpr (sizeof(T) == 1) {
      text << static_cast<int>(v);
    } else {
      text << v;
    }
    out.push_back(text.str());
  }
  return out;
}

//! The point and cell DataArrays of a .vtu by Name: type, components and the values, read from
//! the ascii text or from the raw appended block (a UInt64 byte count, then the values).
std::map<std::string, VtkArray> vtk_arrays(const std::string& text) {
  std::map<std::string, VtkArray> out;
  const std::size_t block = text.find("<AppendedData encoding=\"raw\">");
  const std::size_t base = block == std::string::npos ? block : text.find('_', block) + 1;
  for (std::size_t at = text.find("<DataArray "); at != std::string::npos && at < block;
       at = text.find("<DataArray ", at + 1)) {
    const std::size_t content = text.find('>', at) + 1;
    const std::string tag = text.substr(at, content - at);
    if (attribute(tag, "Name") == "TimeValue") continue;  // field data, not point data
    VtkArray array{attribute(tag, "type"), std::stoi(attribute(tag, "NumberOfComponents")), {}};
    if (attribute(tag, "format") == "appended") {
      REQUIRE(base != std::string::npos);
      const std::size_t from = base + std::stoul(attribute(tag, "offset"));
      std::uint64_t bytes = 0;
      REQUIRE(from + sizeof bytes <= text.size());
      std::memcpy(&bytes, text.data() + from, sizeof bytes);
      REQUIRE(from + sizeof bytes + bytes <= text.size());
      const char* data = text.data() + from + sizeof bytes;
      if (array.type == "Float64") array.values = decoded<double>(data, bytes);
      if (array.type == "Int64") array.values = decoded<std::int64_t>(data, bytes);
      if (array.type == "Int32") array.values = decoded<std::int32_t>(data, bytes);
      if (array.type == "UInt32") array.values = decoded<std::uint32_t>(data, bytes);
      if (array.type == "UInt8") array.values = decoded<std::uint8_t>(data, bytes);
    } else {
      std::istringstream values(text.substr(content, text.find("</DataArray>", at) - content));
      for (std::string value; values >> value;) array.values.push_back(value);
    }
    out[attribute(tag, "Name")] = array;
  }
  return out;
}

std::uint32_t big_endian(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  return std::uint32_t{bytes[at]} << 24 | std::uint32_t{bytes[at + 1]} << 16 |
         std::uint32_t{bytes[at + 2]} << 8 | std::uint32_t{bytes[at + 3]};
}

struct Png {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> filtered;  //!< the rows with their filter bytes
  std::vector<std::uint8_t> rgb;       //!< the rows without, unfiltered
  std::size_t fixed_blocks = 0;        //!< deflate blocks of fixed Huffman codes
  std::size_t stream_bytes = 0;        //!< the zlib stream's size

  Rgb pixel(std::size_t i, std::size_t j) const {
    const std::size_t k = 3 * (j * width + i);
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

//! Reads a deflate stream's bits, least significant first (RFC 1951 §3.1.1).
struct BitReader {
  const std::vector<std::uint8_t>& bytes;
  std::size_t at;  //!< the next byte
  int bit = 0;     //!< the next bit of it
  std::uint32_t get(int n) {
    std::uint32_t v = 0;
    for (int k = 0; k < n; ++k) {
      REQUIRE(at < bytes.size());
      v |= static_cast<std::uint32_t>((bytes[at] >> bit) & 1) << k;
      if (++bit == 8) {
        bit = 0;
        ++at;
      }
    }
    return v;
  }
  //! A fixed-code literal/length symbol, its code read most significant bit first (§3.2.6).
  int fixed_symbol() {
    std::uint32_t code = 0;
    for (int length = 1; length <= 9; ++length) {
      code = code << 1 | get(1);
      if (length == 7 && code <= 0x17) return 256 + static_cast<int>(code);
      if (length == 8 && code >= 0x30 && code <= 0xBF) return static_cast<int>(code) - 0x30;
      if (length == 8 && code >= 0xC0 && code <= 0xC7) return 280 + static_cast<int>(code) - 0xC0;
      if (length == 9 && code >= 0x190) return 144 + static_cast<int>(code) - 0x190;
    }
    FAIL("not a fixed Huffman code");
    return -1;
  }
};

//! Inflates a deflate stream of fixed-Huffman blocks (what write_png writes), from byte `at` of
//! `stream`; returns the byte after it. Counts the blocks.
std::size_t inflate(const std::vector<std::uint8_t>& stream, std::size_t at,
                    std::vector<std::uint8_t>& out, std::size_t& fixed_blocks) {
  static constexpr int length_base[] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                        15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                        67, 83, 99, 115, 131, 163, 195, 227, 258};
  static constexpr int length_extra[] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                         2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  static constexpr int distance_base[] = {
      1,   2,   3,   4,   5,   7,    9,    13,   17,   25,   33,   49,   65,    97,    129,
      193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
  BitReader bits{stream, at};
  for (bool final = false; !final;) {
    final = bits.get(1) == 1;
    const std::uint32_t type = bits.get(2);
    REQUIRE(type == 1);  // fixed Huffman codes, what write_png writes
    ++fixed_blocks;
    for (int symbol = bits.fixed_symbol(); symbol != 256; symbol = bits.fixed_symbol()) {
      if (symbol < 256) {
        out.push_back(static_cast<std::uint8_t>(symbol));
        continue;
      }
      REQUIRE(symbol <= 285);
      const int k = symbol - 257;
      const int length = length_base[k] + static_cast<int>(bits.get(length_extra[k]));
      std::uint32_t code = 0;
      for (int b = 0; b < 5; ++b) code = code << 1 | bits.get(1);
      REQUIRE(code < 30);
      const int extra = code < 4 ? 0 : static_cast<int>(code) / 2 - 1;
      const auto distance = static_cast<std::size_t>(distance_base[code]) + bits.get(extra);
      REQUIRE(distance <= out.size());
      for (int n = 0; n < length; ++n) out.push_back(out[out.size() - distance]);
    }
  }
  return bits.bit == 0 ? bits.at : bits.at + 1;
}

//! Parses a PNG as write_png writes it, checking on the way the signature, the IHDR fields,
//! every chunk's CRC-32, the zlib header, the deflate blocks (inflated), the filter bytes (None
//! or Sub, undone) and the Adler-32 of the stream.
Png parse_png(const std::vector<std::uint8_t>& file) {
  const std::vector<std::uint8_t> signature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  REQUIRE(file.size() > signature.size());
  REQUIRE(std::vector<std::uint8_t>(file.begin(), file.begin() + 8) == signature);
  Png png;
  std::vector<std::string> types;
  std::vector<std::uint8_t> stream;
  for (std::size_t at = 8; at < file.size();) {
    REQUIRE(at + 12 <= file.size());
    const std::uint32_t length = big_endian(file, at);
    REQUIRE(at + 12 + length <= file.size());
    const std::string type(file.begin() + static_cast<std::ptrdiff_t>(at + 4),
                           file.begin() + static_cast<std::ptrdiff_t>(at + 8));
    const std::span<const std::uint8_t> typed_data(file.data() + at + 4, length + 4);
    CAPTURE(type);
    CHECK(big_endian(file, at + 8 + length) == hvsph::detail::crc32(typed_data));
    const std::vector<std::uint8_t> data(typed_data.begin() + 4, typed_data.end());
    if (type == "IHDR") {
      REQUIRE(data.size() == 13);
      png.width = big_endian(data, 0);
      png.height = big_endian(data, 4);
      CHECK(data[8] == 8);   // bit depth
      CHECK(data[9] == 2);   // colour type RGB
      CHECK(data[10] == 0);  // deflate
      CHECK(data[11] == 0);  // filter method 0
      CHECK(data[12] == 0);  // no interlace
    }
    if (type == "IDAT") stream.insert(stream.end(), data.begin(), data.end());
    if (type == "IEND") CHECK(data.empty());
    types.push_back(type);
    at += 12 + length;
  }
  REQUIRE(types.size() >= 3);
  CHECK(types.front() == "IHDR");
  CHECK(types.back() == "IEND");

  REQUIRE(stream.size() >= 2 + 5 + 4);
  CHECK((stream[0] & 0x0F) == 8);                  // deflate
  CHECK((stream[0] * 256 + stream[1]) % 31 == 0);  // header check bits
  CHECK((stream[1] & 0x20) == 0);                  // no preset dictionary
  png.stream_bytes = stream.size();
  const std::size_t at = inflate(stream, 2, png.filtered, png.fixed_blocks);
  REQUIRE(at + 4 == stream.size());
  CHECK(big_endian(stream, at) == hvsph::detail::adler32(png.filtered));

  const std::size_t row = 3 * std::size_t{png.width};
  REQUIRE(png.filtered.size() == png.height * (row + 1));
  for (std::size_t j = 0; j < png.height; ++j) {
    const std::uint8_t* line = png.filtered.data() + j * (row + 1);
    REQUIRE(line[0] <= 1);  // filter type None or Sub
    for (std::size_t k = 0; k < row; ++k) {
      const std::uint8_t left = line[0] == 1 && k >= 3 ? png.rgb[png.rgb.size() - 3] : 0;
      png.rgb.push_back(static_cast<std::uint8_t>(line[1 + k] + left));
    }
  }
  return png;
}

//! Number of pixels of colour `c`.
std::size_t count(const Png& png, Rgb c) {
  std::size_t n = 0;
  for (std::size_t j = 0; j < png.height; ++j) {
    for (std::size_t i = 0; i < png.width; ++i) n += png.pixel(i, j) == c ? 1u : 0u;
  }
  return n;
}

//! Five particles with coordinates, velocities and densities of many digits, two materials.
template <class D>
Particles<D> sample_particles() {
  Particles<D> p;
  for (int i = 0; i < 5; ++i) {
    typename D::Vector x = D::Vector::Zero();
    typename D::Vector v = D::Vector::Zero();
    for (int d = 0; d < D::dims; ++d) {
      x[d] = (i + 1) / 3.0 + d * 0.1 + 1e-13;
      v[d] = -(d + 1) / 7.0;
    }
    p.add(x, v, 0.1 / (i + 3), 2.785 + i / 11.0, 1.0 / (i + 1), static_cast<std::uint16_t>(i % 2));
    p.h.back() = 0.05 + i * 1e-3;
  }
  return p;
}

}  // namespace

TEST_CASE_TEMPLATE(
    "write_vtu writes every field of 1D, RZ and 3D particles, exactly, binary or ascii", D, Line,
    Axisymmetric, Space) {
  const TempDir dir;
  const Particles<D> p = sample_particles<D>();
  const std::size_t n = p.size();
  std::vector<double> pressure;
  for (std::size_t i = 0; i < n; ++i) pressure.push_back(0.3 - 0.01 * static_cast<double>(i));
  const fs::path file = dir.path / "particles.vtu";
  for (const bool binary : {true, false}) {
    CAPTURE(binary);
    hvsph::write_vtu(file, p, pressure, {.binary = binary, .time = 2.5e-3 + 1e-17});

    const std::string text = read_text(file);
    CHECK(contains(text, binary ? "format=\"appended\"" : "format=\"ascii\""));
    CHECK(contains(text, "<AppendedData encoding=\"raw\">") == binary);
    CHECK(text.substr(text.size() - 11) == "</VTKFile>\n");
    CHECK(contains(text, "<FieldData>"));
    const std::size_t value_at = text.find("Name=\"TimeValue\"");
    REQUIRE(value_at != std::string::npos);
    const std::size_t value_from = text.find('>', value_at) + 1;
    CHECK(std::stod(text.substr(value_from, text.find('<', value_from) - value_from)) ==
          2.5e-3 + 1e-17);  // the time, exactly
    const std::vector<std::string> piece = tags(text, "Piece");
    REQUIRE(piece.size() == 1);
    CHECK(attribute(piece[0], "NumberOfPoints") == std::to_string(n));
    CHECK(attribute(piece[0], "NumberOfCells") == std::to_string(n));

    const std::map<std::string, VtkArray> arrays = vtk_arrays(text);
    const std::map<std::string, std::pair<std::string, int>> expected{
        {"Points", {"Float64", 3}},   {"connectivity", {"Int64", 1}},
        {"offsets", {"Int64", 1}},    {"types", {"UInt8", 1}},
        {"velocity", {"Float64", 3}}, {"density", {"Float64", 1}},
        {"pressure", {"Float64", 1}}, {"internal_energy", {"Float64", 1}},
        {"material", {"Int32", 1}},   {"id", {"UInt32", 1}},
        {"mass", {"Float64", 1}},     {"smoothing_length", {"Float64", 1}}};
    CHECK(arrays.size() == expected.size());
    for (const auto& entry : expected) {
      const std::string& name = entry.first;
      const auto& [type, components] = entry.second;
      CAPTURE(name);
      REQUIRE(arrays.count(name) == 1);
      const VtkArray& array = arrays.at(name);
      CHECK(array.type == type);
      CHECK(array.components == components);
      CHECK(array.values.size() == n * static_cast<std::size_t>(components));
    }

    bool exact = true;
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) {
        const std::size_t k = 3 * i + static_cast<std::size_t>(d);
        const bool padding = d >= D::dims;
        exact = exact && std::stod(arrays.at("Points").values[k]) == (padding ? 0.0 : p.x[i][d]);
        exact = exact && std::stod(arrays.at("velocity").values[k]) == (padding ? 0.0 : p.v[i][d]);
      }
      exact = exact && std::stod(arrays.at("density").values[i]) == p.rho[i];
      exact = exact && std::stod(arrays.at("pressure").values[i]) == pressure[i];
      exact = exact && std::stod(arrays.at("smoothing_length").values[i]) == p.h[i];
      exact = exact && arrays.at("material").values[i] == std::to_string(p.material[i]);
      exact = exact && arrays.at("id").values[i] == std::to_string(p.id[i]);
      exact = exact && arrays.at("types").values[i] == "1";  // VTK_VERTEX
      exact = exact && arrays.at("offsets").values[i] == std::to_string(i + 1);
    }
    CHECK(exact);
    CHECK(std::stod(arrays.at("Points").values[3]) == 2.0 / 3.0 + 1e-13);  // particle 1, x[0]
  }
}

TEST_CASE("write_vtu refuses a pressure of the wrong size and names an unwritable file") {
  const TempDir dir;
  const Particles<Axisymmetric> p = sample_particles<Axisymmetric>();
  const std::vector<double> short_pressure(p.size() - 1, 0.0);
  const std::string what =
      what_of([&] { hvsph::write_vtu(dir.path / "a.vtu", p, short_pressure); });
  CAPTURE(what);
  CHECK(contains(what, "pressure.size()"));
  CHECK(contains(what, "got 4"));
  const std::vector<double> pressure(p.size(), 0.0);
  const std::string unwritable =
      runtime_what_of([&] { hvsph::write_vtu("/nonexistent-dir/x.vtu", p, pressure); });
  CHECK(contains(unwritable, "/nonexistent-dir/x.vtu"));
}

TEST_CASE("PvdSeries rewrites its collection after every entry, with relative file names") {
  const TempDir dir;
  fs::create_directories(dir.path / "series");
  const fs::path pvd = dir.path / "series" / "run.pvd";
  const auto entries = [&] { return tags(read_text(pvd), "DataSet"); };

  hvsph::PvdSeries series(pvd);
  CHECK(fs::exists(pvd));
  CHECK(entries().empty());
  series.add(0.0, dir.path / "series" / "frames" / "run_0000.vtu");
  REQUIRE(entries().size() == 1);
  series.add(2.5e-3, dir.path / "run_0001.vtu");
  const std::vector<std::string> written = entries();
  REQUIRE(written.size() == 2);
  CHECK(series.size() == 2);
  CHECK(std::stod(attribute(written[0], "timestep")) == 0.0);
  CHECK(attribute(written[0], "file") == "frames/run_0000.vtu");
  CHECK(std::stod(attribute(written[1], "timestep")) == 2.5e-3);
  CHECK(attribute(written[1], "file") == "../run_0001.vtu");
  CHECK(contains(read_text(pvd), "type=\"Collection\""));
  CHECK(!fs::exists(dir.path / "series" / "run.pvd.tmp"));

  const std::string what =
      what_of([&] { series.add(std::numeric_limits<double>::quiet_NaN(), "x.vtu"); });
  CHECK(contains(what, "time"));
  CHECK(series.size() == 2);
  const std::string unwritable =
      runtime_what_of([] { hvsph::PvdSeries s("/nonexistent-dir/x.pvd"); });
  CHECK(contains(unwritable, "/nonexistent-dir/x.pvd"));
}

TEST_CASE("crc32 and adler32 give their check values") {
  CHECK(hvsph::detail::crc32(bytes_of("123456789")) == 0xCBF43926u);
  CHECK(hvsph::detail::adler32(bytes_of("Wikipedia")) == 0x11E60398u);
  CHECK(hvsph::detail::crc32(bytes_of("")) == 0u);
  CHECK(hvsph::detail::adler32(bytes_of("")) == 1u);
  // continuing from a previous value equals the checksum of the concatenation
  CHECK(hvsph::detail::crc32(bytes_of("6789"), hvsph::detail::crc32(bytes_of("12345"))) ==
        0xCBF43926u);
  CHECK(hvsph::detail::adler32(bytes_of("pedia"), hvsph::detail::adler32(bytes_of("Wiki"))) ==
        0x11E60398u);
}

TEST_CASE("write_png writes a valid, compressed RGB PNG") {
  const TempDir dir;
  SUBCASE("3 x 2 pixels: each row Sub-filtered") {
    std::vector<std::uint8_t> rgb(18);
    for (std::size_t k = 0; k < rgb.size(); ++k) rgb[k] = static_cast<std::uint8_t>(37 * k + 5);
    hvsph::write_png(dir.path / "small.png", 3, 2, rgb);
    const Png png = parse_png(read_bytes(dir.path / "small.png"));
    CHECK(png.width == 3);
    CHECK(png.height == 2);
    CHECK(png.fixed_blocks == 1);
    std::vector<std::uint8_t> filtered;
    for (std::size_t row = 0; row < 2; ++row) {
      filtered.push_back(1);  // Sub: each byte less the one three before
      for (std::size_t k = 0; k < 9; ++k) {
        const std::size_t at = 9 * row + k;
        filtered.push_back(static_cast<std::uint8_t>(rgb[at] - (k >= 3 ? rgb[at - 3] : 0)));
      }
    }
    CHECK(png.filtered == filtered);
    CHECK(png.rgb == rgb);
  }
  SUBCASE("150 x 150 random pixels: exact, if not smaller") {
    std::vector<std::uint8_t> rgb(3 * 150 * 150);
    std::mt19937 rng(7u);
    for (auto& byte : rgb) byte = static_cast<std::uint8_t>(rng());
    hvsph::write_png(dir.path / "large.png", 150, 150, rgb);
    const Png png = parse_png(read_bytes(dir.path / "large.png"));
    CHECK(png.rgb == rgb);
  }
  SUBCASE("400 x 300 of flat colours, as a side view is: under 2 % of the raw rows") {
    std::vector<std::uint8_t> rgb(3 * 400 * 300, 255);
    for (std::size_t j = 100; j < 200; ++j) {
      for (std::size_t i = 50; i < 350; ++i) {
        const std::size_t k = 3 * (j * 400 + i);
        rgb[k] = 139;  // a dark red band
        rgb[k + 1] = rgb[k + 2] = 0;
      }
    }
    hvsph::write_png(dir.path / "flat.png", 400, 300, rgb);
    const Png png = parse_png(read_bytes(dir.path / "flat.png"));
    CHECK(png.rgb == rgb);
    MESSAGE("zlib stream " << png.stream_bytes << " bytes for " << rgb.size() + 300
                           << " bytes of rows");
    CHECK(png.stream_bytes < (rgb.size() + 300) / 50);
  }
}

TEST_CASE("write_side_view_png shows both materials of an RZ set, mirrored about the axis") {
  const TempDir dir;
  Particles<Axisymmetric> p;
  const double dx = 0.05;
  for (int i = 0; i < 10; ++i) {  // projectile: z in (-0.5, 0), r in (0, 0.25)
    for (int j = 0; j < 5; ++j) {
      const Axisymmetric::Vector x((i - 9.5) * dx, (j + 0.5) * dx);
      p.add(x, {1.0, 0.0}, 1.0, 2.785, 0.0, 0);
    }
  }
  for (int i = 0; i < 4; ++i) {  // plate: z in (0.05, 0.25), r in (0, 1)
    for (int j = 0; j < 20; ++j) {
      p.add({(i + 1.5) * dx, (j + 0.5) * dx}, {0.0, 0.0}, 1.0, 2.703, 0.0, 1);
    }
  }
  for (double& h : p.h) h = 1.2 * dx;
  hvsph::SideViewStyle style;
  style.width = 300;
  style.height = 200;
  style.mirror_axis = true;
  style.axes = false;  // the whole image the plot area, the axis line across it
  const fs::path file = dir.path / "side.png";
  hvsph::write_side_view_png(file, p, style);

  const Png png = parse_png(read_bytes(file));
  REQUIRE(png.width == 300);
  REQUIRE(png.height == 200);
  const Rgb projectile = hvsph::material_colour(0);
  const Rgb plate = hvsph::material_colour(1);
  CHECK(count(png, projectile) > 0);
  CHECK(count(png, plate) > 0);
  CHECK(count(png, {255, 255, 255}) > 0);
  CHECK(count(png, {0, 0, 0}) >= 300);  // the axis line
  // the projectile left of the plate, both above and below the axis (row 100)
  double projectile_column = 0.0, plate_column = 0.0;
  std::size_t projectile_above = 0, projectile_below = 0, plate_pixels = 0, projectile_pixels = 0;
  for (std::size_t j = 0; j < png.height; ++j) {
    for (std::size_t i = 0; i < png.width; ++i) {
      if (png.pixel(i, j) == projectile) {
        projectile_column += static_cast<double>(i);
        ++projectile_pixels;
        (j < 100 ? projectile_above : projectile_below) += 1;
      } else if (png.pixel(i, j) == plate) {
        plate_column += static_cast<double>(i);
        ++plate_pixels;
      }
    }
  }
  CHECK(projectile_column / static_cast<double>(projectile_pixels) <
        plate_column / static_cast<double>(plate_pixels));
  CHECK(projectile_above > 0);
  CHECK(projectile_below > 0);
}

TEST_CASE("write_side_view_png in 3D draws only the section |x[2]| < h/2") {
  const TempDir dir;
  Particles<Space> p;
  for (int i = 0; i < 5; ++i) {
    p.add({0.1 * i, 0.1, 0.0}, {0.0, 0.0, 0.0}, 1.0, 1.0, 0.0, 0);
    p.add({0.1 * i, 0.2, 0.5}, {0.0, 0.0, 0.0}, 1.0, 1.0, 0.0, 2);
  }
  for (double& h : p.h) h = 0.12;
  const fs::path file = dir.path / "section.png";
  hvsph::write_side_view_png(file, p, {.width = 400, .height = 300});
  const Png png = parse_png(read_bytes(file));
  CHECK(count(png, hvsph::material_colour(0)) > 0);
  CHECK(count(png, hvsph::material_colour(2)) == 0);
}

TEST_CASE("write_png and write_side_view_png refuse bad sizes and name unwritable files") {
  const TempDir dir;
  const std::vector<std::uint8_t> rgb(18, 0);
  {
    const std::string what = what_of([&] { hvsph::write_png(dir.path / "x.png", 0, 2, rgb); });
    CAPTURE(what);
    CHECK(contains(what, "width"));
    CHECK(contains(what, "got 0"));
  }
  {
    const std::string what = what_of([&] { hvsph::write_png(dir.path / "x.png", 3, -1, rgb); });
    CAPTURE(what);
    CHECK(contains(what, "height"));
    CHECK(contains(what, "got -1"));
  }
  {
    const std::vector<std::uint8_t> short_rgb(17, 0);
    const std::string what =
        what_of([&] { hvsph::write_png(dir.path / "x.png", 3, 2, short_rgb); });
    CAPTURE(what);
    CHECK(contains(what, "rgb.size()"));
    CHECK(contains(what, "18"));
    CHECK(contains(what, "got 17"));
  }
  {
    const std::string what =
        runtime_what_of([&] { hvsph::write_png("/nonexistent-dir/x.png", 3, 2, rgb); });
    CAPTURE(what);
    CHECK(contains(what, "/nonexistent-dir/x.png"));
  }
  {
    const Particles<Axisymmetric> p = sample_particles<Axisymmetric>();
    const std::string what = what_of(
        [&] { hvsph::write_side_view_png(dir.path / "x.png", p, {.width = 0, .height = 800}); });
    CAPTURE(what);
    CHECK(contains(what, "style.width"));
  }
}

TEST_CASE("the built-in font draws its glyphs pixel for pixel at an integer scale") {
  // 'A' as the font table draws it, bit 4 of a row the leftmost pixel
  const hvsph::Glyph a = hvsph::glyph(U'A');
  CHECK(a.rows == std::array<std::uint8_t, 8>{0b01110, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001,
                                              0b10001, 0b00000});
  CHECK(hvsph::glyph(U'g').rows[7] == 0b01110);  // a descender
  CHECK(hvsph::glyph(U'\u00B5').rows[7] == 0b10000);
  CHECK(hvsph::glyph(U'\u2603') == hvsph::glyph(U'?'));  // not in the font
  CHECK(hvsph::decode_utf8("\xC2\xB5s") == std::u32string{U'\u00B5', U's'});
  CHECK(hvsph::decode_utf8("a\xFF") == std::u32string{U'a', U'?'});
  CHECK(hvsph::text_width("t = 1", 2) == 2 * (6 * 5 - 1));
  CHECK(hvsph::text_width("", 3) == 0);

  // "8" at scale 3: each of its set pixels a 3 x 3 block, at (2, 1)
  hvsph::detail::Canvas canvas(40, 30);
  canvas.text(2, 1, "8", 3, {0, 0, 0});
  const hvsph::Glyph eight = hvsph::glyph(U'8');
  std::size_t set = 0, black = 0;
  for (int j = 0; j < hvsph::glyph_height; ++j) {
    for (int i = 0; i < hvsph::glyph_width; ++i) {
      if (!eight.on(i, j)) continue;
      ++set;
      CHECK(canvas.at(2 + 3 * i + 1, 1 + 3 * j + 1) == Rgb{0, 0, 0});
    }
  }
  for (int j = 0; j < canvas.height; ++j) {
    for (int i = 0; i < canvas.width; ++i) black += canvas.at(i, j) == Rgb{0, 0, 0} ? 1u : 0u;
  }
  CHECK(set == 17);  // .###. #...# #...# .###. #...# #...# .###.
  CHECK(black == 9 * set);
  // turned a quarter counter-clockwise: the glyph's row 0 (its top) in the leftmost column
  hvsph::detail::Canvas turned(20, 20);
  turned.text_up(0, 19, "-", 1, {0, 0, 0});
  for (int i = 0; i < 5; ++i) CHECK(turned.at(3, 19 - i) == Rgb{0, 0, 0});  // '-' is row 3
}

TEST_CASE("axes take nice tick steps: 1, 2 or 5 times a power of ten") {
  CHECK(hvsph::nice_step(10.0, 6) == 2.0);
  CHECK(hvsph::nice_step(1.57, 5) == 0.5);
  CHECK(hvsph::nice_step(73.2, 8) == 20.0);
  CHECK(hvsph::nice_step(8e-3, 5) == doctest::Approx(2e-3).epsilon(1e-12));
  CHECK(hvsph::nice_step(3.0, 2) == 5.0);
  CHECK(hvsph::nice_step(0.9, 10) == doctest::Approx(0.1).epsilon(1e-12));
  CHECK(hvsph::nice_ticks(0.0, 10.0, 6) == std::vector<double>{0, 2, 4, 6, 8, 10});
  CHECK(hvsph::nice_ticks(-0.37, 1.2, 5) == std::vector<double>{0.0, 0.5, 1.0});
  CHECK(hvsph::nice_ticks(-52.3, 20.9, 8) == std::vector<double>{-40, -20, 0, 20});
  // ±0.4 at a step of 0.5 would leave the single tick 0: the finer 0.2 instead
  CHECK(hvsph::nice_ticks(-0.4, 0.4, 4) == std::vector<double>{-0.4, -0.2, 0.0, 0.2, 0.4});
  CHECK(hvsph::finer_nice_step(5.0) == 2.0);
  CHECK(hvsph::finer_nice_step(2.0) == 1.0);
  CHECK(hvsph::finer_nice_step(1.0) == 0.5);
  const std::vector<double> small = hvsph::nice_ticks(1e-3, 9e-3, 5);
  REQUIRE(small.size() == 4);
  CHECK(small[3] == doctest::Approx(8e-3).epsilon(1e-12));
  CHECK(hvsph::tick_label(0.5, 0.5) == "0.5");
  CHECK(hvsph::tick_label(-40.0, 20.0) == "-40");
  CHECK(hvsph::tick_label(small[0], 2e-3) == "0.002");
  CHECK(hvsph::tick_label(-1e-12, 0.5) == "0.0");
  CHECK(hvsph::detail::time_label(12.0, "us") == "t = 12.0 us");
  CHECK(hvsph::detail::time_label(0.8, "us") == "t = 0.800 us");
  CHECK(contains(what_of([] { hvsph::nice_step(0.0, 5); }), "span must be > 0, got 0"));
  CHECK(contains(what_of([] { hvsph::nice_ticks(1.0, 1.0, 5); }), "hi must be finite and > lo"));
  CHECK(contains(what_of([] { hvsph::nice_step(1.0, 1); }), "max_ticks must be >= 2, got 1"));
}

namespace {

//! One particle of material 1 at (z, r) = (0.5, 0.3) and `others` of material 0 spread
//! from z = z0, all with a tiny h (each drawn as a disc of one pixel).
Particles<Axisymmetric> marked_set(int others, double z0) {
  Particles<Axisymmetric> p;
  p.add({0.5, 0.3}, {0.0, 0.0}, 1.0, 1.0, 0.0, 1);
  for (int i = 0; i < others; ++i) {
    p.add({z0 + 0.1 * i, 0.05 + 0.02 * i}, {0.0, 0.0}, 1.0, 1.0, 0.0, 0);
  }
  for (double& h : p.h) h = 1e-6;
  return p;
}

}  // namespace

TEST_CASE("write_side_view_png with a window: the same frame for every particle set") {
  const TempDir dir;
  hvsph::SideViewStyle style;
  style.width = 600;
  style.height = 400;
  style.mirror_axis = true;
  style.window = std::array<double, 4>{-1.0, 2.0, -1.0, 1.0};
  const Particles<Axisymmetric> a = marked_set(3, -0.8), b = marked_set(12, 0.9);
  // the frame depends on the window alone, not on the particles' bounds
  const hvsph::PlotFrame fa = hvsph::side_view_frame(style, {0.0, 0.1, 0.0, 0.1});
  const hvsph::PlotFrame fb = hvsph::side_view_frame(style, {-5.0, 5.0, -3.0, 3.0});
  CHECK(fa.left == fb.left);
  CHECK(fa.right == fb.right);
  CHECK(fa.x_lo == fb.x_lo);
  CHECK(fa.y_hi == fb.y_hi);
  // equal scale on both axes, the window within the plot area
  CHECK((fa.right + 1 - fa.left) / (fa.x_hi - fa.x_lo) ==
        doctest::Approx((fa.bottom + 1 - fa.top) / (fa.y_hi - fa.y_lo)));
  CHECK(fa.x_lo < -1.0);
  CHECK(fa.x_hi > 2.0);
  CHECK(fa.y_lo <= -1.0);
  CHECK(fa.y_hi >= 1.0);
  CHECK(fa.left > 0);  // room for the y tick labels and name
  CHECK(fa.bottom < style.height - 20);
  const int i = static_cast<int>(std::floor(fa.column(0.5)));
  const int j = static_cast<int>(std::floor(fa.row(0.3)));
  const int j_mirror = static_cast<int>(std::floor(fa.row(-0.3)));
  for (const Particles<Axisymmetric>* p : {&a, &b}) {
    const fs::path file = dir.path / "framed.png";
    hvsph::write_side_view_png(file, *p, style);
    const Png png = parse_png(read_bytes(file));
    REQUIRE(png.width == 600);
    REQUIRE(png.height == 400);
    CHECK(png.pixel(std::size_t(i), std::size_t(j)) == hvsph::material_colour(1));
    CHECK(png.pixel(std::size_t(i), std::size_t(j_mirror)) == hvsph::material_colour(1));
    CHECK(count(png, hvsph::material_colour(1)) <= 8);  // two discs of radius 1 pixel
    // the axes: ink left of the plot area (tick labels, the turned "r (mm)") and below it
    std::size_t left_ink = 0, below_ink = 0;
    for (std::size_t y = 0; y < png.height; ++y) {
      for (std::size_t x = 0; x < png.width; ++x) {
        if (!(png.pixel(x, y) == Rgb{0, 0, 0})) continue;
        left_ink += x + 1 < std::size_t(fa.left) ? 1u : 0u;
        below_ink += y > std::size_t(fa.bottom) + 1 ? 1u : 0u;
      }
    }
    CHECK(left_ink > 100);
    CHECK(below_ink > 100);
  }
}

TEST_CASE("write_side_view_png draws the time label and the material legend above the plot") {
  const TempDir dir;
  const Particles<Axisymmetric> p = marked_set(5, -0.5);
  hvsph::SideViewStyle style;
  style.width = 600;
  style.height = 400;
  style.window = std::array<double, 4>{-1.0, 2.0, 0.0, 1.0};
  const hvsph::PlotFrame plain = hvsph::side_view_frame(style, {});
  style.time = 12.0;
  style.material_names = {"projectile", "plate"};
  const hvsph::PlotFrame labelled = hvsph::side_view_frame(style, {});
  CHECK(labelled.top > plain.top);  // the band of the label and the legend
  const fs::path file = dir.path / "legend.png";
  hvsph::write_side_view_png(file, p, style);
  const Png png = parse_png(read_bytes(file));
  // above the plot area: both materials' swatches at the right, the time label's ink at the left
  std::size_t swatch0 = 0, swatch1 = 0, label_ink = 0;
  for (std::size_t y = 0; y + 1 < std::size_t(labelled.top); ++y) {
    for (std::size_t x = 0; x < png.width; ++x) {
      swatch0 += png.pixel(x, y) == hvsph::material_colour(0) && x > 300 ? 1u : 0u;
      swatch1 += png.pixel(x, y) == hvsph::material_colour(1) && x > 300 ? 1u : 0u;
      label_ink += png.pixel(x, y) == Rgb{0, 0, 0} && x < 150 ? 1u : 0u;
    }
  }
  CHECK(swatch0 == 49);  // 7 x 7 at text scale 1
  CHECK(swatch1 == 49);
  // the time label "t = 12.0 us" pixel for pixel as the font draws it
  hvsph::detail::Canvas expected(150, labelled.top - 1);
  expected.text(labelled.left, 5, "t = 12.0 us", 1, {0, 0, 0});
  std::size_t expected_ink = 0;
  for (const std::uint8_t v : expected.rgb) expected_ink += v == 0 ? 1u : 0u;
  CHECK(label_ink * 3 == expected_ink);
  CHECK(label_ink > 50);
  // no names, no time: no band and no swatch above the plot
  style.time.reset();
  style.material_names.clear();
  hvsph::write_side_view_png(file, p, style);
  const Png bare = parse_png(read_bytes(file));
  for (std::size_t y = 0; y + 1 < std::size_t(plain.top); ++y) {
    for (std::size_t x = 0; x < bare.width; ++x) CHECK(bare.pixel(x, y) == Rgb{255, 255, 255});
  }
}

namespace {

//! The four panels of a shock tube, from a step profile: dots that wiggle about the exact line.
std::vector<hvsph::ProfilePanel> step_panels(bool exact) {
  std::vector<hvsph::ProfilePanel> panels;
  for (const char* name : {"\xCF\x81", "u", "p", "e"}) {
    hvsph::ProfilePanel panel;
    panel.name = name;
    for (int i = 0; i < 100; ++i) {
      const double x = -0.5 + 0.01 * i;
      panel.x.push_back(x);
      panel.values.push_back((x < 0.0 ? 1.0 : 0.125) + 0.02 * std::sin(40.0 * x));
    }
    if (exact) {
      panel.x_exact = {0.5, -0.5, 0.0, 0.0};  // any order: the line is drawn in order of x
      panel.exact = {0.125, 1.0, 1.0, 0.125};
    }
    panels.push_back(std::move(panel));
  }
  return panels;
}

}  // namespace

TEST_CASE("write_profile_png draws the particles as dots and the exact solution as a line") {
  const TempDir dir;
  const fs::path file = dir.path / "profile.png";
  hvsph::ProfileStyle style;
  style.width = 640;
  style.height = 480;
  style.title = "sod";
  style.time = 0.2;
  hvsph::write_profile_png(file, step_panels(true), style);
  const Png png = parse_png(read_bytes(file));
  CHECK(png.width == 640);
  CHECK(png.height == 480);
  const std::size_t dots = count(png, hvsph::profile_dots_colour);
  const std::size_t line = count(png, hvsph::profile_line_colour);
  MESSAGE("dots " << dots << " pixels, line " << line << " pixels");
  CHECK(dots > 4 * 100 * 5);  // four panels of 100 dots, each several pixels
  CHECK(line > 4 * 200);      // four panels' lines, each across its panel and down the step
  std::size_t ink = 0;
  for (std::size_t y = 0; y < png.height; ++y) {
    for (std::size_t x = 0; x < png.width; ++x) ink += png.pixel(x, y) == Rgb{0, 0, 0} ? 1 : 0;
  }
  CHECK(ink > 2000);  // frames, ticks, labels, title

  // with no exact solution: dots alone, no line and no "exact" in the legend
  hvsph::write_profile_png(file, step_panels(false), style);
  const Png alone = parse_png(read_bytes(file));
  CHECK(count(alone, hvsph::profile_dots_colour) > 4 * 100 * 5);
  CHECK(count(alone, hvsph::profile_line_colour) == 0);

  // a single panel fills the width
  const std::vector<hvsph::ProfilePanel> one(1, step_panels(true)[0]);
  hvsph::write_profile_png(file, one, {.width = 300, .height = 200});
  const Png single = parse_png(read_bytes(file));
  CHECK(single.width == 300);
  CHECK(count(single, hvsph::profile_line_colour) > 0);
}

TEST_CASE("write_profile_png refuses bad panels and styles, naming the parameter and value") {
  const TempDir dir;
  const fs::path file = dir.path / "bad.png";
  const auto refused = [&](std::vector<hvsph::ProfilePanel> panels, hvsph::ProfileStyle style,
                           const std::string& part1, const std::string& part2) {
    const std::string what = what_of([&] { hvsph::write_profile_png(file, panels, style); });
    CAPTURE(what);
    CHECK(contains(what, "write_profile_png"));
    CHECK(contains(what, part1));
    CHECK(contains(what, part2));
    CHECK(!fs::exists(file));
  };
  std::vector<hvsph::ProfilePanel> short_values = step_panels(true);
  short_values[1].values.pop_back();
  refused(short_values, {}, "panels[1].values.size() must be == panels[1].x.size() = 100",
          "got 99");
  std::vector<hvsph::ProfilePanel> short_exact = step_panels(true);
  short_exact[2].exact.push_back(1.0);
  refused(short_exact, {}, "panels[2].exact.size()", "got 5");
  std::vector<hvsph::ProfilePanel> not_finite = step_panels(true);
  not_finite[0].values[3] = std::numeric_limits<double>::quiet_NaN();
  refused(not_finite, {}, "panels[0].values[3] must be finite", "got nan");
  std::vector<hvsph::ProfilePanel> infinite_x = step_panels(true);
  infinite_x[3].x_exact[1] = std::numeric_limits<double>::infinity();
  refused(infinite_x, {}, "panels[3].x_exact[1] must be finite", "got inf");
  refused({hvsph::ProfilePanel{}}, {}, "panels[0].x.size()", "got 0");
  refused({}, {}, "panels.size() must be >= 1", "got 0");
  refused(step_panels(true), {.width = 0}, "style.width must be > 0", "got 0");
  refused(step_panels(true), {.width = 300, .height = -2}, "style.height must be > 0", "got -2");
  hvsph::ProfileStyle bad_time;
  bad_time.time = std::numeric_limits<double>::infinity();
  refused(step_panels(true), bad_time, "style.time must be finite", "got inf");
}

TEST_CASE("write_side_view_png refuses a bad window, text scale or time") {
  const TempDir dir;
  const Particles<Axisymmetric> p = marked_set(2, 0.0);
  hvsph::SideViewStyle style;
  style.window = std::array<double, 4>{1.0, 1.0, 0.0, 1.0};
  CHECK(contains(what_of([&] { hvsph::write_side_view_png(dir.path / "x.png", p, style); }),
                 "style.window[1] must be finite and > style.window[0] = 1, got 1"));
  style.window = std::array<double, 4>{0.0, 1.0, 0.0, std::nan("")};
  CHECK(contains(what_of([&] { hvsph::write_side_view_png(dir.path / "x.png", p, style); }),
                 "style.window[3]"));
  style.window.reset();
  style.text_scale = -1;
  CHECK(contains(what_of([&] { hvsph::write_side_view_png(dir.path / "x.png", p, style); }),
                 "style.text_scale must be >= 0, got -1"));
  style.text_scale = 0;
  style.time = std::nan("");
  CHECK(contains(what_of([&] { hvsph::write_side_view_png(dir.path / "x.png", p, style); }),
                 "style.time must be finite, got nan"));
  CHECK(!fs::exists(dir.path / "x.png"));
}

}  // namespace HVSPH_UNITY_ID
