// Tests of checkpoints (io/checkpoint.hpp): a run saved after N steps and restored from the file
// into a new solver continues bit for bit as the uninterrupted run (every particle field, the
// time, the step count and the last step), for a 1D shock tube with Riemann2 and a small RZ
// impact of two Mie-Grüneisen materials, across the re-sorting cadence, with either integrator
// (a leapfrog's checkpoint holds the evaluation its next step starts from); an existing file is not
// replaced unless asked; and a bad file (bad magic, other dims or geometry, truncated, trailing
// bytes, missing) is refused with a message naming the file and what is wrong; a version-1 file
// (before the integrator was saved) still reads.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/dimension/axisymmetric.hpp>
#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/io/checkpoint.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/scene/bodies.hpp>
#include <hvsph/solver.hpp>

#include <bit>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace fs = std::filesystem;

namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

template <class V>
bool same_bits(const V& a, const V& b) {
  for (int d = 0; d < V::RowsAtCompileTime; ++d) {
    if (!same_bits(a[d], b[d])) return false;
  }
  return true;
}

//! Index of the first particle where any field of a and b differs in a bit, or a.size().
template <class D>
std::size_t first_difference(const hvsph::Particles<D>& a, const hvsph::Particles<D>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool same =
        same_bits(a.x[i], b.x[i]) && same_bits(a.v[i], b.v[i]) && same_bits(a.m[i], b.m[i]) &&
        same_bits(a.rho[i], b.rho[i]) && same_bits(a.e[i], b.e[i]) && same_bits(a.h[i], b.h[i]) &&
        a.material[i] == b.material[i] && a.held[i] == b.held[i] && a.id[i] == b.id[i];
    if (!same) return i;
  }
  return a.size();
}

//! The two solvers are in the same state, bit for bit.
template <class S>
void check_identical(const S& a, const S& b) {
  REQUIRE(a.particles().size() == b.particles().size());
  CHECK(first_difference(a.particles(), b.particles()) == a.particles().size());
  CHECK(same_bits(a.time(), b.time()));
  CHECK(a.steps() == b.steps());
  CHECK(same_bits(a.last_step().dt, b.last_step().dt));
  CHECK(a.last_step().limit == b.last_step().limit);
  CHECK(a.last_step().particle == b.last_step().particle);
  CHECK(same_bits(a.initial_budget().mass, b.initial_budget().mass));
  CHECK(same_bits(a.initial_budget().internal, b.initial_budget().internal));
}

//! A strong 1D shock tube of equal-mass particles (density ratio 8, pressure ratio 10), eight
//! held layers at each end.
hvsph::Particles<hvsph::Line> shock_tube_particles(int n_left = 160) {
  using V = hvsph::Line::Vector;
  const double dx = 1.0 / (2 * n_left), m = 1.0 * dx, gamma = 1.4;
  hvsph::Particles<hvsph::Line> p;
  for (int i = -8; i < n_left; ++i) {
    p.add(V(-(n_left - i - 0.5) * dx), V(0.0), m, 1.0, 1.0 / ((gamma - 1.0) * 1.0), 0, i < 0);
  }
  const int n_right = n_left / 8;
  for (int i = 0; i < n_right + 8; ++i) {
    p.add(V((i + 0.5) * 8.0 * dx), V(0.0), m, 0.125, 0.1 / ((gamma - 1.0) * 0.125), 1,
          i >= n_right);
  }
  return p;
}

//! Runs `steps_before` steps, checkpoints, runs `steps_after` more; restores the file into a new
//! solver and runs `steps_after` there: the two end states must be identical.
template <class S, class Make>
void check_restart(Make&& make, const std::vector<typename S::Eos>& materials,
                   std::size_t steps_before, std::size_t steps_after) {
  TempDir dir;
  const fs::path file = dir.path / "run.ckp";
  S run = make();
  for (std::size_t k = 0; k < steps_before; ++k) run.step();
  hvsph::write_checkpoint(file, run);
  const hvsph::Particles<typename S::Dim> at_checkpoint = run.particles();
  for (std::size_t k = 0; k < steps_after; ++k) run.step();

  S resumed = hvsph::restore_solver<S>(hvsph::read_checkpoint<typename S::Dim>(file), materials);
  CHECK(resumed.steps() == steps_before);
  CHECK(first_difference(resumed.particles(), at_checkpoint) == at_checkpoint.size());
  for (std::size_t k = 0; k < steps_after; ++k) resumed.step();
  check_identical(run, resumed);
  // and on through run_until, which lands on an end time
  const double t_end = run.time() * 1.25;
  run.run_until(t_end);
  resumed.run_until(t_end);
  check_identical(run, resumed);
  MESSAGE(steps_before << " + " << steps_after << " steps, then to t = " << t_end << " in "
                       << run.steps() << " steps: identical");
}

using Tube = hvsph::Solver<hvsph::Line, hvsph::CubicBSpline, hvsph::Riemann2, hvsph::IdealGas>;
using Impact = hvsph::Solver<hvsph::Axisymmetric, hvsph::CubicBSpline, hvsph::RiemannNoCohesion,
                             hvsph::MieGruneisen>;

std::vector<hvsph::MieGruneisen> impact_materials() {
  return {hvsph::find_material("al2024-t4").eos(), hvsph::find_material("al6061-t6").eos()};
}

Impact make_impact(hvsph::Integrator integrator = hvsph::Integrator::ssp_rk2) {
  const auto& al2024 = hvsph::find_material("al2024-t4");
  const auto& al6061 = hvsph::find_material("al6061-t6");
  auto particles = hvsph::impact_scene<hvsph::Axisymmetric>(
      hvsph::Cylinder{2.4, 1.2}, hvsph::Plate{0.8, 2.4}, 6.7, al2024, al6061, 0.2);
  hvsph::SolverSettings settings;
  settings.eta = 1.3;
  settings.reorder_every = 8;
  settings.integrator = integrator;
  return Impact(std::move(particles), impact_materials(), {}, settings);
}

}  // namespace

constexpr hvsph::Integrator integrators[] = {hvsph::Integrator::ssp_rk2,
                                             hvsph::Integrator::leapfrog};

TEST_CASE("a restarted 1D Riemann2 shock tube continues bit for bit") {
  const std::vector<hvsph::IdealGas> gases{hvsph::IdealGas(1.4), hvsph::IdealGas(1.4)};
  for (const hvsph::Integrator integrator : integrators) {
    const std::string with = std::string(", ") + hvsph::to_string(integrator);
    const auto make = [&] {
      hvsph::SolverSettings settings;
      settings.eta = 1.45;
      settings.integrator = integrator;
      return Tube(shock_tube_particles(), gases, {}, settings);
    };
    // subcases named per integrator: doctest enters each once
    SUBCASE(("checkpoint on a re-sorting step (16)" + with).c_str()) {
      check_restart<Tube>(make, gases, 32, 20);
    }
    SUBCASE(("checkpoint between re-sortings" + with).c_str()) {
      check_restart<Tube>(make, gases, 21, 30);
    }
    SUBCASE(("checkpoint before the first step" + with).c_str()) {
      check_restart<Tube>(make, gases, 0, 20);
    }
  }
}

TEST_CASE("a restarted RZ two-material Mie-Grüneisen impact continues bit for bit") {
  for (const hvsph::Integrator integrator : integrators) {
    const std::string with = std::string(", ") + hvsph::to_string(integrator);
    const auto make = [integrator] { return make_impact(integrator); };
    SUBCASE(("checkpoint on a re-sorting step (8)" + with).c_str()) {
      check_restart<Impact>(make, impact_materials(), 16, 12);
    }
    SUBCASE(("checkpoint between re-sortings" + with).c_str()) {
      check_restart<Impact>(make, impact_materials(), 13, 12);
    }
  }
}

TEST_CASE("write_checkpoint refuses to replace a file unless asked") {
  TempDir dir;
  const fs::path file = dir.path / "run.ckp";
  Tube solver(shock_tube_particles(40), {hvsph::IdealGas(1.4), hvsph::IdealGas(1.4)});
  solver.step();
  { std::ofstream(file) << "precious"; }
  const std::string what = runtime_what_of([&] { hvsph::write_checkpoint(file, solver); });
  CAPTURE(what);
  CHECK(contains(what, file.string()));
  CHECK(contains(what, "already exists"));
  std::ifstream in(file);
  CHECK(std::string(std::istreambuf_iterator<char>(in), {}) == "precious");
  CHECK_NOTHROW(hvsph::write_checkpoint(file, solver, true));
  CHECK(hvsph::read_checkpoint<hvsph::Line>(file).state.steps == 1);
  CHECK(!fs::exists(fs::path(file.string() + ".tmp")));
}

TEST_CASE("read_checkpoint refuses bad files, naming the file and the fault") {
  TempDir dir;
  Tube tube(shock_tube_particles(40), {hvsph::IdealGas(1.4), hvsph::IdealGas(1.4)});
  tube.step();
  const fs::path line_file = dir.path / "line.ckp";
  hvsph::write_checkpoint(line_file, tube);
  Impact impact = make_impact();
  impact.step();
  const fs::path rz_file = dir.path / "rz.ckp";
  hvsph::write_checkpoint(rz_file, impact);

  const auto bytes_of = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(in), {});
  };
  const auto write_bytes = [](const fs::path& f, const std::vector<char>& b) {
    std::ofstream out(f, std::ios::binary | std::ios::trunc);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  };
  const auto expect = [](const std::string& what, const fs::path& f, const std::string& fault) {
    CAPTURE(what);
    CHECK(contains(what, "read_checkpoint"));
    CHECK(contains(what, f.string()));
    CHECK(contains(what, fault));
  };
  const std::vector<char> good = bytes_of(line_file);

  std::vector<char> bad_magic = good;
  bad_magic[0] = 'X';
  const fs::path f1 = dir.path / "magic.ckp";
  write_bytes(f1, bad_magic);
  expect(runtime_what_of([&] { hvsph::read_checkpoint<hvsph::Line>(f1); }), f1, "bad magic");

  expect(runtime_what_of([&] { hvsph::read_checkpoint<hvsph::Plane>(line_file); }), line_file,
         "wrong dims");
  expect(runtime_what_of([&] { hvsph::read_checkpoint<hvsph::Plane>(rz_file); }), rz_file,
         "wrong geometry");

  for (const std::size_t keep :
       {std::size_t{4}, std::size_t{30}, good.size() / 2, good.size() - 3}) {
    CAPTURE(keep);
    const fs::path f = dir.path / ("cut" + std::to_string(keep) + ".ckp");
    write_bytes(f, std::vector<char>(good.begin(), good.begin() + static_cast<long>(keep)));
    expect(runtime_what_of([&] { hvsph::read_checkpoint<hvsph::Line>(f); }), f, "truncated");
  }

  std::vector<char> longer = good;
  longer.push_back('!');
  const fs::path f2 = dir.path / "long.ckp";
  write_bytes(f2, longer);
  expect(runtime_what_of([&] { hvsph::read_checkpoint<hvsph::Line>(f2); }), f2, "trailing");

  const fs::path missing = dir.path / "none.ckp";
  expect(runtime_what_of([&] { hvsph::read_checkpoint<hvsph::Line>(missing); }), missing,
         "cannot open");

  // A version-1 file: no integrator after reorder_every (offset 72) and no evaluation flag,
  // effects energy or declared fields (1 + 8 + 4 bytes) before the end marker; it reads as
  // ssp_rk2, without an evaluation.
  std::vector<char> version_1(good.begin(), good.begin() + 72);
  version_1.insert(version_1.end(), good.begin() + 76, good.end() - 8 - 13);
  version_1.insert(version_1.end(), good.end() - 8, good.end());
  const std::uint32_t one = 1;
  std::memcpy(version_1.data() + 8, &one, sizeof one);
  const fs::path f3 = dir.path / "version1.ckp";
  write_bytes(f3, version_1);
  const auto old_file = hvsph::read_checkpoint<hvsph::Line>(f3);
  CHECK(old_file.settings.integrator == hvsph::Integrator::ssp_rk2);
  CHECK(old_file.state.rates.drho.empty());
  CHECK(first_difference(old_file.particles,
                         hvsph::read_checkpoint<hvsph::Line>(line_file).particles) ==
        old_file.particles.size());
  // A version-2 file: no effects energy and no declared fields (8 + 4 bytes) before the end
  // marker; it reads the same particles and state.
  std::vector<char> version_2(good.begin(), good.end() - 8 - 12);
  version_2.insert(version_2.end(), good.end() - 8, good.end());
  const std::uint32_t two = 2;
  std::memcpy(version_2.data() + 8, &two, sizeof two);
  const fs::path f5 = dir.path / "version2.ckp";
  write_bytes(f5, version_2);
  const auto v2_file = hvsph::read_checkpoint<hvsph::Line>(f5);
  CHECK(first_difference(v2_file.particles,
                         hvsph::read_checkpoint<hvsph::Line>(line_file).particles) ==
        v2_file.particles.size());
  CHECK(v2_file.fields.empty());
  std::vector<char> version_4 = good;
  const std::uint32_t four = 4;
  std::memcpy(version_4.data() + 8, &four, sizeof four);
  const fs::path f4 = dir.path / "version4.ckp";
  write_bytes(f4, version_4);
  expect(runtime_what_of([&] { hvsph::read_checkpoint<hvsph::Line>(f4); }), f4, "version 4");

  // the good ones still read
  CHECK(hvsph::read_checkpoint<hvsph::Line>(line_file).particles.size() == tube.particles().size());
  CHECK(hvsph::read_checkpoint<hvsph::Axisymmetric>(rz_file).particles.size() ==
        impact.particles().size());
}

TEST_CASE("the restoring constructor refuses an inconsistent state, naming the field") {
  Tube tube(shock_tube_particles(40), {hvsph::IdealGas(1.4), hvsph::IdealGas(1.4)});
  tube.step();
  hvsph::SolverState<hvsph::Line> state = tube.state();
  state.next_order[0] = state.next_order[1];
  const std::string what = what_of([&] {
    Tube t(tube.particles(), tube.materials(), {}, tube.settings(), state);
    (void)t;
  });
  CAPTURE(what);
  CHECK(contains(what, "next_order"));
  hvsph::Particles<hvsph::Line> short_e = tube.particles();
  short_e.e.pop_back();
  const std::string what_e = what_of([&] {
    Tube t(short_e, tube.materials(), {}, tube.settings(), tube.state());
    (void)t;
  });
  CAPTURE(what_e);
  CHECK(contains(what_e, "particles.e.size()"));
  // a leapfrog's saved evaluation must have an entry for every particle
  hvsph::SolverSettings leapfrog = tube.settings();
  leapfrog.integrator = hvsph::Integrator::leapfrog;
  Tube stepped(shock_tube_particles(40), tube.materials(), {}, leapfrog);
  stepped.step();
  hvsph::SolverState<hvsph::Line> short_rates = stepped.state();
  REQUIRE(short_rates.signal.size() == stepped.particles().size());
  short_rates.signal.pop_back();
  const std::string what_signal = what_of([&] {
    Tube t(stepped.particles(), stepped.materials(), {}, leapfrog, short_rates);
    (void)t;
  });
  CAPTURE(what_signal);
  CHECK(contains(what_signal, "state.signal.size()"));
}

}  // namespace HVSPH_UNITY_ID
