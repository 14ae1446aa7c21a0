// profile.png of a 1D run of hvsph-run: ρ, u, p and e of every particle against x at the end,
// with a shock tube's exact solution over them (../profile_picture.hpp draws both).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/scene/shock_tube.hpp>
#include <hvsph/scene/shock_tube_run.hpp>

#include "../profile_picture.hpp"
#include "scene.hpp"

namespace runner {

//! Writes `dir`/profile.png for the 1D run of scene `s` that `solver` ended: with `tube` and its
//! comparison `r` (a shock-tube setup) the particles in [A, B] against the exact solution,
//! otherwise every particle alone.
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
  example::write_profile_picture(dir / "profile.png", example::particle_panels(p, pressure), title,
                                 solver.time());
}

}  // namespace runner
