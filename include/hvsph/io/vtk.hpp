#pragma once
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <ostream>
#include <span>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "hvsph/concepts.hpp"
#include "hvsph/detail/checks.hpp"
#include "hvsph/io/output_file.hpp"
#include "hvsph/fields.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

namespace detail {

//! Sets `out` to the classic locale and to the digits that round-trip a double.
inline void use_exact_numbers(std::ostream& out) {
  out.imbue(std::locale::classic());
  out.precision(std::numeric_limits<double>::max_digits10);
}

//! `text` with the five XML special characters replaced by their entities.
inline std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

//! Writes one ascii VTK DataArray of `count` tuples; `write_tuple(i)` writes tuple i.
template <class WriteTuple>
void write_vtk_array(std::ostream& out, const char* type, const char* name, int components,
                     std::size_t count, WriteTuple&& write_tuple) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
      << components << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < count; ++i) {
    out << "          ";
    write_tuple(i);
    out << '\n';
  }
  out << "        </DataArray>\n";
}

//! Writes the N components of `v` padded with zeros to three: (x, 0, 0), (x0, x1, 0), (x0, x1, x2).
template <class Vector>
void write_padded(std::ostream& out, const Vector& v) {
  constexpr int n = Vector::RowsAtCompileTime;
  static_assert(n >= 1 && n <= 3, "write_padded: vectors of 1, 2 or 3 components");
  for (int d = 0; d < 3; ++d) out << (d > 0 ? " " : "") << (d < n ? v[d] : 0.0);
}

//! `file` relative to `directory` as a generic (forward-slash) string, both made absolute
//! lexically; `file` absolute where no relative path exists (another root).
inline std::string relative_path(const std::filesystem::path& file,
                                 const std::filesystem::path& directory) {
  const std::filesystem::path target = std::filesystem::absolute(file).lexically_normal();
  const std::filesystem::path relative = target.lexically_relative(directory);
  return (relative.empty() ? target : relative).generic_string();
}

}  // namespace detail

namespace detail {
//! write_vtu's body; `more(out)` writes further point-data arrays.
template <Dimension D, class More>
void write_vtu_with(const std::filesystem::path& file, const Particles<D>& particles,
                    std::span<const double> pressure, More&& more) {
  const std::size_t n = particles.size();
  const std::string rule = "== particles.size() = " + std::to_string(n);
  const std::pair<const char*, std::size_t> sizes[] = {
      {"pressure.size()", pressure.size()},
      {"particles.v.size()", particles.v.size()},
      {"particles.m.size()", particles.m.size()},
      {"particles.rho.size()", particles.rho.size()},
      {"particles.e.size()", particles.e.size()},
      {"particles.h.size()", particles.h.size()},
      {"particles.material.size()", particles.material.size()},
      {"particles.id.size()", particles.id.size()}};
  for (const auto& [field, size] : sizes) {
    detail::require(size == n, "write_vtu", field, rule, size);
  }

  std::ofstream out = detail::open_output(file, "write_vtu");
  detail::use_exact_numbers(out);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
      << "      <Points>\n";
  detail::write_vtk_array(out, "Float64", "Points", 3, n,
                          [&](std::size_t i) { detail::write_padded(out, particles.x[i]); });
  out << "      </Points>\n      <Cells>\n";
  detail::write_vtk_array(out, "Int64", "connectivity", 1, n, [&](std::size_t i) { out << i; });
  detail::write_vtk_array(out, "Int64", "offsets", 1, n, [&](std::size_t i) { out << i + 1; });
  detail::write_vtk_array(out, "UInt8", "types", 1, n, [&](std::size_t) { out << "1"; });
  out << "      </Cells>\n      <PointData Scalars=\"density\" Vectors=\"velocity\">\n";
  detail::write_vtk_array(out, "Float64", "velocity", 3, n,
                          [&](std::size_t i) { detail::write_padded(out, particles.v[i]); });
  const auto write_doubles = [&](const char* name, std::span<const double> values) {
    detail::write_vtk_array(out, "Float64", name, 1, n, [&](std::size_t i) { out << values[i]; });
  };
  write_doubles("density", particles.rho);
  write_doubles("pressure", pressure);
  write_doubles("internal_energy", particles.e);
  detail::write_vtk_array(out, "Int32", "material", 1, n, [&](std::size_t i) {
    out << static_cast<std::int32_t>(particles.material[i]);
  });
  detail::write_vtk_array(out, "UInt32", "id", 1, n,
                          [&](std::size_t i) { out << particles.id[i]; });
  write_doubles("mass", particles.m);
  write_doubles("smoothing_length", particles.h);
  more(out);
  out << "      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  detail::close_output(out, file, "write_vtu");
}
}  // namespace detail

//! Writes the particles and their pressures as an ascii VTK XML UnstructuredGrid (.vtu) for
//! ParaView: one VTK_VERTEX cell per particle, points padded to 3D ((z, r, 0) in RZ) and the
//! point data velocity (padded), density, pressure, internal_energy, material (Int32), id
//! (UInt32), mass and smoothing_length, every double in max_digits10 digits (exact round
//! trip). Throws std::invalid_argument if pressure or a particle field does not have one value
//! per particle, std::runtime_error naming the file if it cannot be written.
template <Dimension D>
void write_vtu(const std::filesystem::path& file, const Particles<D>& particles,
               std::span<const double> pressure) {
  detail::write_vtu_with(file, particles, pressure, [](std::ostream&) {});
}

//! write_vtu of particles with the fields their solver's policies declare (fields.hpp): each
//! declared field of arithmetic values is one more Float64 point-data array under its name.
template <Dimension D, class Extra>
void write_vtu(const std::filesystem::path& file, const ParticlesWith<D, Extra>& particles,
               std::span<const double> pressure) {
  const std::size_t n = particles.size();
  particles.fields.for_each_field([&](const char* name, const auto& field) {
    detail::require(field.size() == n, "write_vtu",
                    std::string("particles.fields.") + name + ".size()",
                    "== particles.size() = " + std::to_string(n), field.size());
  });
  detail::write_vtu_with(file, particles, pressure, [&](std::ostream& out) {
    particles.fields.for_each_field([&](const char* name, const auto& field) {
      if constexpr (std::is_arithmetic_v<std::decay_t<decltype(field[0])>>) {
        detail::write_vtk_array(out, "Float64", name, 1, n,
                                [&](std::size_t i) { out << static_cast<double>(field[i]); });
      }
    });
  });
}

//! A ParaView time series (.pvd collection) of .vtu files. The collection file is rewritten
//! whole, through a temporary file renamed over it, at construction and by every add(), so
//! the series on disk is valid after each step of a run that later crashes.
class PvdSeries {
 public:
  //! A series written to `pvd_file`, which is written at once with no entries; throws
  //! std::invalid_argument for an empty path, std::runtime_error if it cannot be written.
  explicit PvdSeries(std::filesystem::path pvd_file) : file_(std::move(pvd_file)) {
    detail::require(!file_.empty(), "PvdSeries", "pvd_file", "a file path", "an empty path");
    directory_ = std::filesystem::absolute(file_).lexically_normal().parent_path();
    write();
  }

  //! Records `vtu_file` (stored relative to the .pvd's directory) at `time` and rewrites the
  //! collection; throws std::invalid_argument for a non-finite time.
  void add(double time, const std::filesystem::path& vtu_file) {
    detail::require(std::isfinite(time), "PvdSeries::add", "time", "finite", time);
    entries_.push_back({time, detail::relative_path(vtu_file, directory_)});
    write();
  }

  //! The .pvd file.
  const std::filesystem::path& file() const { return file_; }
  //! Number of entries recorded.
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    double time;
    std::string file;
  };

  void write() const {
    std::filesystem::path temporary = file_;
    temporary += ".tmp";
    std::ofstream out = detail::open_output(temporary, "PvdSeries");
    detail::use_exact_numbers(out);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const Entry& entry : entries_) {
      out << "    <DataSet timestep=\"" << entry.time << "\" group=\"\" part=\"0\" file=\""
          << detail::xml_escaped(entry.file) << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
    detail::close_output(out, temporary, "PvdSeries");
    std::error_code error;
    std::filesystem::rename(temporary, file_, error);
    if (error) {
      throw std::runtime_error("PvdSeries: cannot replace '" + file_.string() + "' by '" +
                               temporary.string() + "': " + error.message());
    }
  }

  std::filesystem::path file_;
  std::filesystem::path directory_;
  std::vector<Entry> entries_;
};

}  // namespace hvsph
