// The one particle field list (Particles::for_each_field, fields.hpp): a test-only effect that
// declares its own fields gets them in its solver's particles only, with no edit outside this
// file: they move with their particles when the solver re-sorts them, their hook reaches them,
// checkpoints write and restore them (restarting bit for bit), VTK files carry them, and a
// solver without the effect refuses a checkpoint that has them.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/eos/ideal_gas.hpp>
#include <hvsph/fields.hpp>
#include <hvsph/interaction/riemann_contact.hpp>
#include <hvsph/io/checkpoint.hpp>
#include <hvsph/io/vtk.hpp>
#include <hvsph/kernel/cubic_bspline.hpp>
#include <hvsph/solver.hpp>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {
using hvsph::Line;
using V = Line::Vector;

struct TracerField {  // a passive label that travels with its particle
  using value_type = double;
  static constexpr const char* name = "tracer";
  static double initial() { return -1.0; }
};
struct StageCount {  // the stages a particle has been through
  using value_type = std::uint32_t;
  static constexpr const char* name = "stages";
  static std::uint32_t initial() { return 0; }
};

//! The test effect: declares both fields and counts stages in its after-stage hook.
struct Tracer {
  using fields = hvsph::FieldList<TracerField, StageCount>;
  static const char* name() { return "tracer"; }
  template <class P>
  void after_stage(P& p, std::size_t i) const {
    ++p.fields.template get<StageCount>()[i];
  }
};

using Plain = hvsph::Solver<Line, hvsph::CubicBSpline, hvsph::Riemann, hvsph::IdealGas>;
using Traced = hvsph::Solver<Line, hvsph::CubicBSpline, hvsph::Riemann, hvsph::IdealGas,
                             hvsph::Effects<Tracer>>;

//! A shuffled pulse of 120 particles, so that re-sorting moves every one.
hvsph::Particles<Line> shuffled_pulse() {
  hvsph::Particles<Line> p;
  const int n = 120;
  const double dx = 2.0 / n;
  for (int k = n - 1; k >= 0; --k) {
    const double x = -1.0 + (k + 0.5) * dx;
    p.add(V(x), V(0.1 * std::exp(-(x / 0.2) * (x / 0.2))), dx, 1.0, 2.5);
  }
  return p;
}

hvsph::SolverSettings every_fourth() {
  hvsph::SolverSettings s;
  s.reorder_every = 4;
  return s;
}

Traced labelled() {
  Traced solver(shuffled_pulse(), {hvsph::IdealGas(1.4)}, {}, every_fourth());
  auto& p = solver.modify_particles();
  auto& tracer = p.fields.get<TracerField>();
  for (std::size_t i = 0; i < p.size(); ++i) tracer[i] = 7.0 + 0.5 * p.id[i];
  return solver;
}
}  // namespace

TEST_CASE("declared fields exist only in the solver whose effect declares them") {
  static_assert(std::is_same_v<Plain::ParticleStore, hvsph::Particles<Line>>);
  static_assert(!std::is_same_v<Traced::ParticleStore, hvsph::Particles<Line>>);
  Traced solver(shuffled_pulse(), {hvsph::IdealGas(1.4)});
  Plain plain(shuffled_pulse(), {hvsph::IdealGas(1.4)});
  const auto& p = solver.particles();
  CHECK(p.fields.get<TracerField>().size() == p.size());
  CHECK(std::all_of(p.fields.get<TracerField>().begin(), p.fields.get<TracerField>().end(),
                    [](double t) { return t == -1.0; }));
  std::vector<std::string> names;
  p.for_each_field([&](const char* name, const auto&) { names.push_back(name); });
  CHECK(names.size() == 11);
  CHECK(names[9] == "tracer");
  CHECK(names[10] == "stages");
  CHECK(solver.memory_bytes() >=
        plain.memory_bytes() + p.size() * (sizeof(double) + sizeof(std::uint32_t)));
}

TEST_CASE("declared fields move with their particles, and their hooks reach them") {
  Traced solver = labelled();
  for (int k = 0; k < 20; ++k) solver.step();  // five re-sortings
  const auto& p = solver.particles();
  bool moved_along = true, counted = true, reordered = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    moved_along = moved_along && p.fields.get<TracerField>()[i] == 7.0 + 0.5 * p.id[i];
    counted = counted && p.fields.get<StageCount>()[i] == 40;  // SSP-RK2: two stages a step
    reordered = reordered || p.id[i] != i;
  }
  CHECK(reordered);  // (they were made in reverse order of x, and the solver sorted them)
  CHECK(moved_along);
  CHECK(counted);
}

TEST_CASE("declared fields are checkpointed and restored, and the run goes on bit for bit") {
  TempDir dir;
  Traced solver = labelled();
  for (int k = 0; k < 6; ++k) solver.step();
  const auto file = dir.path / "traced.ckp";
  hvsph::write_checkpoint(file, solver);
  Traced resumed =
      hvsph::restore_solver<Traced>(hvsph::read_checkpoint<Line>(file), {hvsph::IdealGas(1.4)});
  for (int k = 0; k < 7; ++k) {
    solver.step();
    resumed.step();
  }
  bool same = true;
  const auto& a = solver.particles();
  const auto& b = resumed.particles();
  for (std::size_t i = 0; i < a.size(); ++i) {
    same = same && a.x[i] == b.x[i] && a.v[i] == b.v[i] && a.e[i] == b.e[i] && a.id[i] == b.id[i] &&
           a.fields.get<TracerField>()[i] == b.fields.get<TracerField>()[i] &&
           a.fields.get<StageCount>()[i] == b.fields.get<StageCount>()[i];
  }
  CHECK(same);
  CHECK(b.fields.get<StageCount>()[0] == 26);
  // a solver without the effect has no such field, and says so
  const std::string what = runtime_what_of([&] {
    hvsph::restore_solver<Plain>(hvsph::read_checkpoint<Line>(file), {hvsph::IdealGas(1.4)});
  });
  CHECK(contains(what, "tracer"));
  CHECK(contains(what, "do not declare"));
}

TEST_CASE("VTK files carry the declared fields") {
  TempDir dir;
  Traced solver = labelled();
  solver.step();
  const auto file = dir.path / "traced.vtu";
  hvsph::write_vtu(file, solver.particles(), solver.pressures(solver.particles()));
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(contains(text.str(), "Name=\"tracer\""));
  CHECK(contains(text.str(), "Name=\"stages\""));
  CHECK(contains(text.str(), "Name=\"density\""));
}

}  // namespace HVSPH_UNITY_ID
