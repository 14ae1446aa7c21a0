// profile.png of a 1D run of hvsph-run: ρ, u, p and e of every particle against x at the end,
// with the exact solution over them where the scene has one, a shock tube's or planar Noh's
// (../profile_picture.hpp draws them).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/scene/shock_tube.hpp>
#include <hvsph/scene/shock_tube_run.hpp>

#include "../profile_picture.hpp"
#include "build.hpp"
#include "scene.hpp"

namespace runner {

//! Writes `dir`/profile.png for the 1D run of scene `s` that `solver` ended: with `tube` and its
//! comparison `r` (a shock-tube setup) the particles in [A, B] against the exact solution,
//! otherwise every particle, against planar Noh's exact solution for a noh setup.
template <class SolverT>
void write_profile_picture(const std::filesystem::path& dir, const Scene& s, const SolverT& solver,
                           const std::optional<hvsph::ShockTube>& tube,
                           const std::optional<hvsph::ShockTubeResult>& r) {
  const std::string title = s.file.stem().string() + ", " + s.scheme_name();
  if (tube && r) {
    example::write_profile_picture(dir / "profile.png", example::shock_tube_panels(*tube, *r),
                                   title, solver.time());
    return;
  }
  const auto& p = solver.particles();
  std::vector<double> pressure(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) pressure[i] = solver.pressure(i);
  std::vector<hvsph::ProfilePanel> panels = example::particle_panels(p, pressure);
  if (s.setup && s.setup->type == "noh") example::add_exact_noh(panels, noh_of(s));
  example::write_profile_picture(dir / "profile.png", panels, title, solver.time());
}

}  // namespace runner
