#include <hvsph/hvsph.hpp>
#include <hvsph/scene/shock_tube_run.hpp>
#include <cstdio>
#include <cstdlib>
using namespace hvsph;
template <class I> void go(const char* name, I inter, int n) {
  ShockTube t; t.particles = n; t.pressure_smoothing = 0.75 * t.particle_mass() / t.right.rho;
  SolverSettings s; s.eta = 1.4;
  auto r = simulate_shock_tube<I>(t, inter, s);
  std::printf("%-9s N %5d L1 rho %.5f u %.5f p %.5f steps %zu wall %.2f dE %.1e\n", name, n, r.l1_rho, r.l1_u, r.l1_p, r.steps, r.wall_seconds, r.energy_drift);
}
int main() {
  for (int n : {400, 3200}) { go("standard", Standard<>{}, n); go("riemann", Riemann{}, n); go("riemann2", Riemann2{}, n); }
}
