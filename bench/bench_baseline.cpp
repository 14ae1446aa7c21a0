// The hand-written baseline of issue 5: the rates of hvsph::Standard<> written out as one plain
// gather loop over plain double arrays (x, y, z, vx, vy, vz, m, ρ, p, c, e, h) and a compressed
// neighbour list built once, with no templates, no policies and no Eigen. The same lattice and
// state as bench_pair_loops (bench/common.hpp), in the solver's cell order, and the very same
// neighbour lists (copied from a hvsph::CellList built over the solver's x and h).
//
// The math, exactly that of Solver::compute_rates with Standard<> (include/hvsph/interaction/
// standard.hpp), for every directed pair (i, j), r = |x_j - x_i|, e_ij = (x_j - x_i)/r,
// U = v·e_ij:
//   cubic B-spline slope dW/dr (h) = σ₃ dφ/dq / h, σ₃ = 1/(π h³), dφ/dq = -3q + 9/4 q² (q < 1),
//     -3/4 (2 - q)² (1 ≤ q < 2)        (Xu, Tang & Luo 2006 eq. 17, its derivative)
//   W'_ij = ½ (dW/dr(h_i) + dW/dr(h_j))  (Hernquist & Katz 1989, ApJS 70, eq. 2.10)
//   Π_ij = (-α c̄ μ + β μ²)/ρ̄ if (v_i - v_j)·(x_i - x_j) < 0, μ = h̄ v_ij·x_ij/(r² + ε h̄²),
//     α = 1, β = 2, ε = 0.01           (Monaghan 1992, ARA&A 30, eq. 4.2)
//   dρ_i/dt = Σ m_j ρ_i/ρ_j (v_i - v_j)·∇_i W   (seed eq. 4)
//   dv_i/dt = -Σ m_j ((p_i + p_j)/(ρ_i ρ_j) + Π_ij) ∇_i W, ∇_i W = -W'_ij e_ij   (seed eq. 5)
//   de_i/dt = Σ ½ m_j ((p_i + p_j)/(ρ_i ρ_j) + Π_ij) (v_i - v_j)·∇_i W   (seed eq. 6)
//           + Σ m_j α_u v_sig,u (e_i - e_j)/ρ̄ W'_ij, v_sig,u = sqrt(|p_i - p_j|/ρ̄), α_u = 1
//                                      (Price 2008, J Comput Phys 227, eqs. 28-29)
//   v_sig,i = max(c_i, max_j c_i + c_j + 3 max(0, U_i - U_j))   (Monaghan 1997 eq. 3.9)
// and before the pair loop the per-particle passes that evaluate_rates() also makes:
// h = η (m/ρ)^(1/3) (Price 2012 eq. 10) and the ideal-gas p = (γ - 1) ρ e, c = sqrt(γ (γ - 1) e)
// (Toro 2009 eqs. 1.9, 3.6). So the baseline's time is that of evaluate_rates() without its
// neighbour build: compare it with bench_pair_loops' pairs_per_s_excl_build of the same
// scheme, n, η and threads (not with its items_per_second, which includes the build).
//
// Variants: baseline/standard (the above), baseline/standard-noheat (written without the heat
// flux: hvsph's Standard<MonaghanViscosity, NoHeatFlux>), baseline/standard-novisc (written
// without Π: Standard<NoViscosity, ArtificialConductivity>).
//
// Self-check, in each benchmark's set-up: the baseline's dρ/dt, dv/dt, de/dt agree with the
// library's evaluate_rates() for the same scheme to 1e-12 of each field's largest magnitude
// (counter max_rel_diff), or the benchmark stops with an error: otherwise the comparison means
// nothing. Items = directed pairs. Names: baseline/<variant>/n:<asked>/eta:<100 η>/threads:<t>.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "common.hpp"

namespace {

constexpr double alpha = 1.0, beta = 2.0, epsilon = 0.01;  // Monaghan 1992 eq. 4.2
constexpr double alpha_u = 1.0;                            // Price 2008 eq. 28
constexpr double gamma_gas = bench::adiabatic_index;

//! The lattice as plain arrays and a compressed neighbour list: the neighbours of i are
//! neighbours[offsets[i] .. offsets[i + 1]).
struct Plain {
  std::size_t n = 0;
  double eta = 1.2;
  std::vector<double> x, y, z, vx, vy, vz, m, rho, p, c, e, h;
  std::vector<std::uint64_t> offsets;
  std::vector<std::uint32_t> neighbours;
};

//! Rates out of the baseline.
struct Out {
  std::vector<double> drho, dvx, dvy, dvz, de, vsig;
  void resize(std::size_t n) {
    drho.assign(n, 0.0);
    dvx.assign(n, 0.0);
    dvy.assign(n, 0.0);
    dvz.assign(n, 0.0);
    de.assign(n, 0.0);
    vsig.assign(n, 0.0);
  }
};

//! dW/dr of the 3D cubic B-spline at q = r/h (Xu, Tang & Luo 2006 eq. 17, differentiated).
inline double slope(double q, double h) {
  if (q >= 2.0) return 0.0;
  const double dshape = q < 1.0 ? -3.0 * q + 2.25 * q * q : -0.75 * (2.0 - q) * (2.0 - q);
  return 1.0 / (std::numbers::pi * h * h * h) * dshape / h;
}

//! The per-particle passes of evaluate_rates(): h from the smoothing rule, p and c from the EOS.
void particle_passes(Plain& s) {
  const std::size_t n = s.n;
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
  for (std::size_t i = 0; i < n; ++i) {
    s.h[i] = s.eta * std::cbrt(s.m[i] / s.rho[i]);
    const double e_pos = std::max(s.e[i], 0.0);
    s.p[i] = (gamma_gas - 1.0) * s.rho[i] * e_pos;
    s.c[i] = std::sqrt(gamma_gas * (gamma_gas - 1.0) * e_pos);
  }
}

//! Standard<>: viscosity and heat flux.
void rates_standard(Plain& s, Out& o) {
  particle_passes(s);
  const std::size_t n = s.n;
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 256)
#endif
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = s.x[i], yi = s.y[i], zi = s.z[i];
    const double vxi = s.vx[i], vyi = s.vy[i], vzi = s.vz[i];
    const double rhoi = s.rho[i], pi = s.p[i], ci = s.c[i], ei = s.e[i], hi = s.h[i];
    double drho = 0.0, ax = 0.0, ay = 0.0, az = 0.0, de = 0.0, vsig = ci;
    for (std::uint64_t k = s.offsets[i]; k < s.offsets[i + 1]; ++k) {
      const std::uint32_t j = s.neighbours[k];
      const double dx = s.x[j] - xi, dy = s.y[j] - yi, dz = s.z[j] - zi;
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (!(r > 0.0)) continue;
      const double ex = dx / r, ey = dy / r, ez = dz / r;
      const double hj = s.h[j], h_ij = 0.5 * (hi + hj);
      const double dwdr = 0.5 * (slope(r / hi, hi) + slope(r / hj, hj));
      const double rhoj = s.rho[j], pj = s.p[j], cj = s.c[j], mj = s.m[j];
      const double ui = vxi * ex + vyi * ey + vzi * ez;
      const double uj = s.vx[j] * ex + s.vy[j] * ey + s.vz[j] * ez;
      const double v_dot_grad = -dwdr * (ui - uj);
      double pressure_term = (pi + pj) / (rhoi * rhoj);
      const double v_dot_x = -r * (ui - uj);  // v_ij·x_ij
      if (v_dot_x < 0.0) {
        const double mu = h_ij * v_dot_x / (r * r + epsilon * h_ij * h_ij);
        pressure_term += (-alpha * 0.5 * (ci + cj) * mu + beta * mu * mu) / (0.5 * (rhoi + rhoj));
      }
      drho += mj * rhoi / rhoj * v_dot_grad;
      const double f = mj * pressure_term * dwdr;
      ax += f * ex;
      ay += f * ey;
      az += f * ez;
      const double rho_bar = 0.5 * (rhoi + rhoj);
      const double v_sig_u = std::sqrt(std::abs(pi - pj) / rho_bar);
      de += 0.5 * mj * pressure_term * v_dot_grad +
            mj * alpha_u * v_sig_u * (ei - s.e[j]) / rho_bar * dwdr;
      const double approach = ui - uj;
      vsig = std::max(vsig, ci + cj + 3.0 * (approach > 0.0 ? approach : 0.0));
    }
    o.drho[i] = drho;
    o.dvx[i] = ax;
    o.dvy[i] = ay;
    o.dvz[i] = az;
    o.de[i] = de;
    o.vsig[i] = vsig;
  }
}

//! Standard<MonaghanViscosity, NoHeatFlux>: written without the heat flux.
void rates_standard_noheat(Plain& s, Out& o) {
  particle_passes(s);
  const std::size_t n = s.n;
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 256)
#endif
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = s.x[i], yi = s.y[i], zi = s.z[i];
    const double vxi = s.vx[i], vyi = s.vy[i], vzi = s.vz[i];
    const double rhoi = s.rho[i], pi = s.p[i], ci = s.c[i], hi = s.h[i];
    double drho = 0.0, ax = 0.0, ay = 0.0, az = 0.0, de = 0.0, vsig = ci;
    for (std::uint64_t k = s.offsets[i]; k < s.offsets[i + 1]; ++k) {
      const std::uint32_t j = s.neighbours[k];
      const double dx = s.x[j] - xi, dy = s.y[j] - yi, dz = s.z[j] - zi;
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (!(r > 0.0)) continue;
      const double ex = dx / r, ey = dy / r, ez = dz / r;
      const double hj = s.h[j], h_ij = 0.5 * (hi + hj);
      const double dwdr = 0.5 * (slope(r / hi, hi) + slope(r / hj, hj));
      const double rhoj = s.rho[j], pj = s.p[j], cj = s.c[j], mj = s.m[j];
      const double ui = vxi * ex + vyi * ey + vzi * ez;
      const double uj = s.vx[j] * ex + s.vy[j] * ey + s.vz[j] * ez;
      const double v_dot_grad = -dwdr * (ui - uj);
      double pressure_term = (pi + pj) / (rhoi * rhoj);
      const double v_dot_x = -r * (ui - uj);
      if (v_dot_x < 0.0) {
        const double mu = h_ij * v_dot_x / (r * r + epsilon * h_ij * h_ij);
        pressure_term += (-alpha * 0.5 * (ci + cj) * mu + beta * mu * mu) / (0.5 * (rhoi + rhoj));
      }
      drho += mj * rhoi / rhoj * v_dot_grad;
      const double f = mj * pressure_term * dwdr;
      ax += f * ex;
      ay += f * ey;
      az += f * ez;
      de += 0.5 * mj * pressure_term * v_dot_grad;
      const double approach = ui - uj;
      vsig = std::max(vsig, ci + cj + 3.0 * (approach > 0.0 ? approach : 0.0));
    }
    o.drho[i] = drho;
    o.dvx[i] = ax;
    o.dvy[i] = ay;
    o.dvz[i] = az;
    o.de[i] = de;
    o.vsig[i] = vsig;
  }
}

//! Standard<NoViscosity, ArtificialConductivity>: written without the viscosity.
void rates_standard_novisc(Plain& s, Out& o) {
  particle_passes(s);
  const std::size_t n = s.n;
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 256)
#endif
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = s.x[i], yi = s.y[i], zi = s.z[i];
    const double vxi = s.vx[i], vyi = s.vy[i], vzi = s.vz[i];
    const double rhoi = s.rho[i], pi = s.p[i], ci = s.c[i], ei = s.e[i], hi = s.h[i];
    double drho = 0.0, ax = 0.0, ay = 0.0, az = 0.0, de = 0.0, vsig = ci;
    for (std::uint64_t k = s.offsets[i]; k < s.offsets[i + 1]; ++k) {
      const std::uint32_t j = s.neighbours[k];
      const double dx = s.x[j] - xi, dy = s.y[j] - yi, dz = s.z[j] - zi;
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (!(r > 0.0)) continue;
      const double ex = dx / r, ey = dy / r, ez = dz / r;
      const double hj = s.h[j];
      const double dwdr = 0.5 * (slope(r / hi, hi) + slope(r / hj, hj));
      const double rhoj = s.rho[j], pj = s.p[j], cj = s.c[j], mj = s.m[j];
      const double ui = vxi * ex + vyi * ey + vzi * ez;
      const double uj = s.vx[j] * ex + s.vy[j] * ey + s.vz[j] * ez;
      const double v_dot_grad = -dwdr * (ui - uj);
      const double pressure_term = (pi + pj) / (rhoi * rhoj);
      drho += mj * rhoi / rhoj * v_dot_grad;
      const double f = mj * pressure_term * dwdr;
      ax += f * ex;
      ay += f * ey;
      az += f * ez;
      const double rho_bar = 0.5 * (rhoi + rhoj);
      const double v_sig_u = std::sqrt(std::abs(pi - pj) / rho_bar);
      de += 0.5 * mj * pressure_term * v_dot_grad +
            mj * alpha_u * v_sig_u * (ei - s.e[j]) / rho_bar * dwdr;
      const double approach = ui - uj;
      vsig = std::max(vsig, ci + cj + 3.0 * (approach > 0.0 ? approach : 0.0));
    }
    o.drho[i] = drho;
    o.dvx[i] = ax;
    o.dvy[i] = ay;
    o.dvz[i] = az;
    o.de[i] = de;
    o.vsig[i] = vsig;
  }
}

using Rates = void (*)(Plain&, Out&);

//! Largest |a_i - b_i| over the field, relative to its largest |b_i|.
template <class F>
double relative_difference(std::size_t n, F&& pair_of) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto [a, b] = pair_of(i);
    diff = std::max(diff, std::abs(a - b));
    scale = std::max(scale, std::abs(b));
  }
  return scale > 0.0 ? diff / scale : diff;
}

//! The plain arrays of the library solver's lattice (its cell order, its h), the neighbour
//! lists of a CellList over them, and the largest relative difference between the baseline's
//! rates and the library's evaluate_rates().
template <class I>
double set_up(Plain& s, std::size_t n_asked, double eta, Rates rates) {
  auto solver = bench::make_solver<hvsph::Space, I>(n_asked, eta);
  const hvsph::Rates<hvsph::Space> library = solver.evaluate_rates();  // sets h
  const auto& p = solver.particles();
  const std::size_t n = p.size();
  s.n = n;
  s.eta = eta;
  for (auto* field :
       {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.m, &s.rho, &s.p, &s.c, &s.e, &s.h}) {
    field->resize(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = p.x[i][0];
    s.y[i] = p.x[i][1];
    s.z[i] = p.x[i][2];
    s.vx[i] = p.v[i][0];
    s.vy[i] = p.v[i][1];
    s.vz[i] = p.v[i][2];
    s.m[i] = p.m[i];
    s.rho[i] = p.rho[i];
    s.e[i] = p.e[i];
    s.h[i] = p.h[i];
  }
  {
    hvsph::CellList<hvsph::Space> search;
    search.build(p.x, p.h, hvsph::CubicBSpline::support);
    s.offsets.assign(n + 1, 0);
    s.neighbours.clear();
    s.neighbours.reserve(search.pair_count());
    for (std::size_t i = 0; i < n; ++i) {
      for (const std::uint32_t j : search.neighbours(i)) s.neighbours.push_back(j);
      s.offsets[i + 1] = s.neighbours.size();
    }
  }
  Out o;
  o.resize(n);
  rates(s, o);
  double worst = relative_difference(n, [&](std::size_t i) {
    return std::pair{o.drho[i], library.drho[i]};
  });
  worst = std::max(worst, relative_difference(n, [&](std::size_t i) {
                     return std::pair{o.de[i], library.de[i]};
                   }));
  const std::vector<double>* dv[] = {&o.dvx, &o.dvy, &o.dvz};
  for (int d = 0; d < 3; ++d) {
    worst = std::max(worst, relative_difference(n, [&](std::size_t i) {
                       return std::pair{(*dv[d])[i], library.dv[i][d]};
                     }));
  }
  return worst;
}

template <class I>
void baseline(benchmark::State& state, Rates rates) {
  if (!bench::set_threads(state, state.range(2))) return;
  Plain s;
  const double worst = set_up<I>(s, static_cast<std::size_t>(state.range(0)),
                                 static_cast<double>(state.range(1)) / 100.0, rates);
  if (!(worst <= 1e-12)) {
    state.SkipWithError(("baseline disagrees with evaluate_rates(): relative difference " +
                         std::to_string(worst) + " > 1e-12")
                            .c_str());
    return;
  }
  Out o;
  o.resize(s.n);
  for (auto _ : state) {
    const auto t0 = bench::Clock::now();
    rates(s, o);
    benchmark::DoNotOptimize(o.de.data());
    benchmark::ClobberMemory();
    state.SetIterationTime(bench::seconds_since(t0));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.neighbours.size()));
  state.counters["n"] = static_cast<double>(s.n);
  state.counters["pairs_per_particle"] =
      static_cast<double>(s.neighbours.size()) / static_cast<double>(s.n);
  state.counters["max_rel_diff"] = worst;
}

void add(const std::string& name, void (*function)(benchmark::State&, Rates), Rates rates,
         bool sweep) {
  auto* b =
      benchmark::RegisterBenchmark(("baseline/" + name).c_str(),
                                   [function, rates](benchmark::State& s) { function(s, rates); })
          ->ArgNames({"n", "eta", "threads"})
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
  if (sweep) {
    b->ArgsProduct({{1000, 10000, 100000}, {100, 120, 144, 150}, {1}});
    b->Args({1000000, 120, 1});
    b->Args({100000, 120, 2});
    b->Args({1000000, 120, 2});
  } else {
    b->Args({100000, 120, 1});
    b->Args({1000000, 120, 1});
  }
}

const bool registered = [] {
  add("standard", &baseline<hvsph::Standard<>>, &rates_standard, true);
  add("standard-noheat", &baseline<hvsph::StandardNoHeatFlux>, &rates_standard_noheat, false);
  add("standard-novisc", &baseline<hvsph::StandardNoViscosity>, &rates_standard_novisc, false);
  return true;
}();

}  // namespace
