#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "hvsph/boundary/boundary.hpp"
#include "hvsph/concepts.hpp"
#include "hvsph/detail/capacity.hpp"
#include "hvsph/detail/openmp.hpp"
#include "hvsph/detail/symmetric_matrix.hpp"
#include "hvsph/effects/effect.hpp"
#include "hvsph/evaluation/density_sum.hpp"
#include "hvsph/evaluation/ghosts.hpp"
#include "hvsph/evaluation/gradients.hpp"
#include "hvsph/evaluation/lane_pass.hpp"
#include "hvsph/evaluation/pair_pass.hpp"
#include "hvsph/evaluation/rates.hpp"
#include "hvsph/evaluation/stress_pass.hpp"
#include "hvsph/interaction/deviatoric_pair.hpp"
#include "hvsph/interaction/density_update.hpp"
#include "hvsph/interaction/pair.hpp"
#include "hvsph/neighbour/anchored_lists.hpp"
#include "hvsph/particles.hpp"

namespace hvsph {

namespace detail {
template <class D>
struct NoGeometricSum {};
//! The ghosts of a solver without mirror boundaries: none, and no storage.
struct NoGhosts {};
template <class D, bool Variational>
struct GeometricSumOf {
  using type = NoGeometricSum<D>;
};
template <class D, bool Variational>
requires D::has_geometric_sources struct GeometricSumOf<D, Variational> {
  using type = std::conditional_t<Variational, typename D::CompatibleHoopSum, typename D::HoopSum>;
};
//! Interaction I's density policy (I::DensityUpdate), or none of the flags for an interaction
//! that declares none (interaction/density_update.hpp).
template <class I>
struct DensityUpdateOf {
  using type = DensityUpdateFlags;
};
template <class I>
requires requires { typename I::DensityUpdate; }
struct DensityUpdateOf<I> {
  using type = typename I::DensityUpdate;
};
//! Whether interaction I's contact solver reads the materials' shock slopes.
template <class I>
constexpr bool needs_shock_slope() {
  if constexpr (requires { I::needs_shock_slope; })
    return I::needs_shock_slope;
  else
    return false;
}
//! Whether interaction I asks for the variational hoop terms of the compatible flux in RZ.
template <class I>
constexpr bool variational_hoop_terms() {
  if constexpr (requires { I::variational_hoop_terms; })
    return I::variational_hoop_terms;
  else
    return false;
}
//! Whether the materials E carry a deviatoric stress (Solid with a strength model).
template <class E>
constexpr bool has_strength() {
  if constexpr (requires { E::has_strength; })
    return E::has_strength;
  else
    return false;
}
//! Whether the particles of materials E can fail (Solid with a failure model).
template <class E>
constexpr bool has_failure() {
  if constexpr (requires { E::has_failure; })
    return E::has_failure;
  else
    return false;
}
//! Whether the pairs of materials E carry Monaghan's artificial stress (Solid).
template <class E>
constexpr bool has_artificial_stress() {
  if constexpr (requires { E::has_artificial_stress; })
    return E::has_artificial_stress;
  else
    return false;
}
//! Whether interaction I takes the deviatoric stress's pair terms beside its pressure terms.
template <class I>
constexpr bool accepts_deviatoric_stress() {
  if constexpr (requires { I::accepts_deviatoric_stress; })
    return I::accepts_deviatoric_stress;
  else
    return false;
}
//! Whether interaction I solves its contact problem for the normal stress of a solid.
template <class I>
constexpr bool contact_on_normal_stress() {
  if constexpr (requires { I::contact_on_normal_stress; })
    return I::contact_on_normal_stress;
  else
    return false;
}
//! Whether interaction I's contact solver reads the materials' ratio of specific heats γ.
template <class I>
constexpr bool needs_gamma() {
  if constexpr (requires { I::needs_gamma; })
    return I::needs_gamma;
  else
    return false;
}
}  // namespace detail

//! The halo of an evaluation on one process: none.
struct NoHalo {
  static constexpr bool present = false;
};

//! What a geometry with source terms accumulates over a particle's pairs (nothing otherwise):
//! for the variational hoop terms of the compatible flux, their sums.
template <class D, bool Variational = false>
using GeometricSum = typename detail::GeometricSumOf<D, Variational>::type;

//! The spatial operator f(y) of the semi-discrete SPH equations, usable on its own: for given
//! particles and materials, h by the smoothing rule, the boundaries' ghosts, the neighbour
//! build, the EOS, the gradients (interactions that reconstruct), the pair pass, the effects'
//! rates and the boundaries' constraints. The particles are a Particles<D> or a store with the
//! fields the policies declare (ParticlesWith), which the effects and boundaries receive whole. The
//! rates, signal velocities, pressures and sound speeds of the last evaluation stay readable until
//! the next one.
template <Dimension D, Kernel<D> K, class I, EquationOfState E, NeighbourSearch<D> S, class Bounds,
          class Effs>
requires PairInteraction<I, D>
class RateEvaluator {
 public:
  using Vector = typename D::Vector;
  using Matrix = Eigen::Matrix<double, D::dims, D::dims>;
  using SymmetricMatrix = detail::PackedSymmetric<D::dims>;
  using State = typename I::template State<D>;
  using Dim = D;
  using KernelType = K;
  using Interaction = I;
  //! Whether ρ comes from the kernel sum (evaluation/density_sum.hpp) rather than a rate alone.
  static constexpr bool sums_density = detail::DensityUpdateOf<I>::type::summation;
  //! Whether the materials have strength: a deviatoric stress, its rate and its pair terms.
  static constexpr bool has_strength = detail::has_strength<E>();
  //! Whether the materials' particles can fail (a damage field; material/solid.hpp).
  static constexpr bool has_failure = detail::has_failure<E>();
  static constexpr bool has_artificial_stress = detail::has_artificial_stress<E>();
  static_assert(!has_strength || detail::accepts_deviatoric_stress<I>() ||
                    detail::contact_on_normal_stress<I>(),
                "RateEvaluator: a material with strength needs an interaction that takes the "
                "deviator's pair terms (Standard) or solves its contact for the normal stress "
                "(RiemannContact)");
  static_assert(!has_strength || !D::has_geometric_sources || !detail::variational_hoop_terms<I>(),
                "RateEvaluator: strength in RZ is built with the seed flux's hoop terms, not the "
                "gases' variational ones (docs/physics.md §8)");

  //! Whether any boundary keeps ghost images (the RZ axis, a reflecting wall).
  static constexpr bool has_ghosts = Bounds::mirror_count > 0;
  //! Whether the rates come from one evaluation per pair for both particles (Cartesian
  //! geometry, no ghosts, a search in its own order); otherwise each particle gathers, since
  //! ghosts and hoop sums belong to one side of a pair, and a pair evaluated once reaches its two
  //! sums in the pass's block order, not in an order anchored to the particles.
  static constexpr bool symmetric_pass =
      !has_ghosts && !D::has_geometric_sources && !detail::anchored_order<S>();
  //! Whether the symmetric pass runs across lanes (evaluation/lane_pass.hpp): where the build or
  //! the interaction asks for it (detail::vector_pairs), for first-order interactions (a
  //! reconstruction's gradients are matrices) of materials without strength.
  static constexpr bool across_lanes =
      symmetric_pass && detail::vector_pairs<I>() && !I::needs_gradients && !has_strength;
  //! Whether the search lists each pair once (CellList::build_pairs_once), for the symmetric
  //! pass (and the symmetric gradient pass of second-order interactions).
  static constexpr bool pairs_once = symmetric_pass && requires(S & s, const std::vector<Vector>& x,
                                                                const std::vector<double>& h) {
    s.build_pairs_once(x, h, 1.0);
  };

  RateEvaluator(I interaction, double eta, Bounds boundaries, Effs effects)
      : interaction_(interaction),
        eta_(eta),
        boundaries_(std::move(boundaries)),
        effects_(std::move(effects)) {
    if constexpr (sums_density) lattice_sum_ = lattice_kernel_sum<K, D::dims>(eta);
    if constexpr (has_artificial_stress)
      spacing_kernel_ = K::template value<D::dims>(1.0 / eta, 1.0);
  }

  const I& interaction() const { return interaction_; }
  const Bounds& boundaries() const { return boundaries_; }
  const Effs& effects() const { return effects_; }
  const S& search() const { return search_; }

  //! h = η V^(1/d), V = D::volume(m, ρ, x) (Price 2012, J Comput Phys 231, eq. 10) of every
  //! particle, and the neighbour search over them and their ghosts.
  template <class P>
  void build_neighbours(P& p) {
    update_smoothing_lengths(p);
    build_search(p);
  }

  //! The rates of `p` (materials[p.material[i]] the EOS of particle i). With
  //! rebuild_neighbours = false, on the neighbour lists and smoothing lengths of the last
  //! evaluation (valid only while no particle has moved or been re-sorted since; benchmarks).
  //! With a `halo` (a distributed domain's: the particles from halo.owned() on are copies of other
  //! processes' particles), the halo's summed ρ and gradients are taken from their owners
  //! (halo.refresh) as soon as they are computed, and only the first halo.owned() particles get
  //! rates: a neighbour's every value is then its owner's, and the halo need only reach as far as
  //! the pair pass does.
  template <class P, class Halo = NoHalo>
  const Rates<D>& evaluate(P& p, const std::vector<E>& materials, bool rebuild_neighbours = true,
                           const Halo& halo = {}) {
    const std::size_t n = p.size();
    if (rebuild_neighbours) {
      update_smoothing_lengths(p);
      if constexpr (I::needs_gradients) {
        // The build's sorted copies (CellList) need room for a while; the last evaluation's
        // gradients, which the gradient pass sums anew, give it back (the peak of a step).
        std::vector<Vector>().swap(grad_p_);
        std::vector<SymmetricMatrix>().swap(strain_rate_);
      }
      build_search(p);
    }
    particles_ = &p;
    update_kernel_factors();
    if constexpr (sums_density) {
      DensitySumPass<RateEvaluator>::run(*this, p, interaction_.density, lattice_sum_, density_sum_,
                                         shepard_sum_, summed_);
      if constexpr (Halo::present) {
        halo.refresh(p.rho);
        halo.refresh(summed_);
      }
    }
    pressure_.resize(n);
    sound_speed_.resize(n);
    inverse_density_.resize(n);
    if constexpr (detail::needs_shock_slope<I>()) shock_slope_.resize(n);
    if constexpr (detail::needs_gamma<I>()) {
      static_assert(
          requires(const E& m) { double{m.gamma}; },
          "RateEvaluator: this contact solver needs ideal gases (an EOS with gamma)");
      gamma_.resize(n);
    }
    HVSPH_PARALLEL_FOR
    for (std::size_t i = 0; i < n; ++i) {
      const E& material = materials[p.material[i]];
      EosState s;
      if constexpr (has_failure) {  // a failed particle carries no tension (material/solid.hpp)
        s = material.state_of(p, i);
      } else {
        s = material.state(p.rho[i], p.e[i]);
      }
      pressure_[i] = s.pressure;
      sound_speed_[i] = s.sound_speed;
      inverse_density_[i] = 1.0 / p.rho[i];
      if constexpr (detail::needs_shock_slope<I>()) shock_slope_[i] = material.shock_slope();
      if constexpr (detail::needs_gamma<I>()) gamma_[i] = material.gamma;
    }
    if constexpr (I::needs_gradients) {
      compute_gradients();
      if constexpr (Halo::present) {
        halo.refresh(grad_p_);
        halo.refresh(strain_rate_);
      }
    }
    if constexpr (has_strength) {
      deviator_ = &p.fields.template get<DeviatoricStress>();
      StressPass<RateEvaluator>::run(*this, p, materials);
      if constexpr (weakens_stress<decltype(E::failure)>) {  // neighbours see (1 - D) S
        damaged_deviator_.resize(n);
        HVSPH_PARALLEL_FOR
        for (std::size_t i = 0; i < n; ++i) {
          const double keep = 1.0 - E::damage_of(p, i);
          for (int k = 0; k < 6; ++k) damaged_deviator_[i][k] = keep * (*deviator_)[i][k];
        }
        deviator_ = &damaged_deviator_;
      }
      if constexpr (has_artificial_stress) {  // eq. S18, of the stress the neighbours see
        artificial_stress_.resize(n);
        artificial_exponent_.resize(n);
        HVSPH_PARALLEL_FOR
        for (std::size_t i = 0; i < n; ++i) {
          const auto& tension = materials[p.material[i]].artificial_stress;
          const Matrix stress = deviator_block(i) - pressure_[i] * Matrix::Identity();
          artificial_stress_[i] = tension.template tensor<D::dims>(stress, p.rho[i]);
          artificial_exponent_[i] = tension.exponent;
        }
      }
    }
    rates_.resize(n);
    if constexpr (symmetric_pass) {
      accumulate_each_pair_once<Halo::present>(rated_count(halo, n));
    } else {
      accumulate_per_particle(rated_count(halo, n));
    }
    if constexpr (sums_density) {  // ρ of a summed particle is the sum's, not integrated
      HVSPH_PARALLEL_FOR
      for (std::size_t i = 0; i < n; ++i) {
        if (summed_[i]) rates_.drho[i] = 0.0;
      }
    }
    effects_.add_rates(p, rates_);
    boundaries_.constrain_rates(p, rates_);
    return rates_;
  }

  //! The last evaluation: rates, signal velocity, pressure and sound speed of every particle.
  const Rates<D>& rates() const { return rates_; }
  const std::vector<double>& signal() const { return signal_; }
  const std::vector<double>& pressure() const { return pressure_; }
  const std::vector<double>& sound_speed() const { return sound_speed_; }

  //! Takes back a saved evaluation (a checkpoint's; sizes checked by the caller).
  void restore(Rates<D> rates, std::vector<double> signal, std::vector<double> pressure,
               std::vector<double> sound_speed) {
    rates_ = std::move(rates);
    signal_ = std::move(signal);
    pressure_ = std::move(pressure);
    sound_speed_ = std::move(sound_speed);
  }

  //! Keeps the last evaluation of the first n particles only (a domain's halo dropped).
  void keep_first(std::size_t n) {
    rates_.drho.resize(n);
    rates_.dv.resize(n);
    rates_.de.resize(n);
    signal_.resize(n);
    pressure_.resize(n);
    sound_speed_.resize(n);
  }

  //! Moves the last evaluation with its particles (Particles::permute's `order`).
  void permute_evaluation(std::span<const std::uint32_t> order) {
    permute_field(rates_.drho, order);
    permute_field(rates_.dv, order);
    permute_field(rates_.de, order);
    permute_field(signal_, order);
    permute_field(pressure_, order);
    permute_field(sound_speed_, order);
  }

  //! The cell order of the last build's real particles (ghosts left out).
  std::vector<std::uint32_t> cell_order_of_particles(std::size_t n) const {
    std::vector<std::uint32_t> order;
    order.reserve(n);
    for (const std::uint32_t k : search_.cell_order()) {
      if (k < n) order.push_back(k);
    }
    return order;
  }

  //! The lattice sum S(η) that the summation density divides by (sums_density only).
  double lattice_sum() const { return lattice_sum_; }
  //! Whether the continuity ρ of a particle is held at a floor after every stage (HybridDensity).
  static constexpr bool holds_density_floor = detail::DensityUpdateOf<I>::type::hybrid;
  //! The floor of a hybrid particle's continuity ρ between evaluations: its own term of the
  //! kernel sum, m_i W(0, h_i)/S, positive and known from the particle alone (so a restart
  //! needs nothing saved); the evaluations hold it at the whole partial sum.
  template <class P>
  double density_floor(const P& p, std::size_t i) const {
    return D::kernel_mass(p.m[i], p.x[i]) * K::template value<D::dims>(0.0, p.h[i]) / lattice_sum_;
  }
  //! Whether the last evaluation set particle i's ρ by the kernel sum (sums_density only).
  const std::vector<std::uint8_t>& summed() const { return summed_; }

  //! The gradients of the last evaluation (interactions with a gradient pass only).
  const std::vector<Vector>& pressure_gradients() const { return grad_p_; }
  const std::vector<SymmetricMatrix>& strain_rates() const { return strain_rate_; }

  //! Directed neighbour pairs (i, j) of the last build.
  std::size_t pair_count() const {
    if constexpr (pairs_once)
      return 2 * search_.pair_count();
    else
      return search_.pair_count();
  }

  //! Bytes the evaluator keeps between evaluations (vector capacities).
  std::size_t memory_bytes() const {
    const auto bytes = [](const auto& v) { return detail::capacity_bytes(v); };
    std::size_t total = bytes(rates_.drho) + bytes(rates_.dv) + bytes(rates_.de);
    total += bytes(density_sum_) + bytes(shepard_sum_) + bytes(summed_) + bytes(shock_slope_) +
             bytes(gamma_);
    total += bytes(pressure_) + bytes(sound_speed_) + bytes(signal_) + bytes(grad_p_) +
             bytes(strain_rate_) + bytes(inverse_density_) + bytes(inverse_h_) +
             bytes(gradient_scale_) + bytes(kernel_mass_) + bytes(pair_weight_);
    total += bytes(velocity_gradient_) + bytes(velocity_correction_);
    if constexpr (has_ghosts) total += ghosts_.memory_bytes();
    if constexpr (requires { search_.memory_bytes(); }) total += search_.memory_bytes();
    return total;
  }

  //! η V^(1/d) (sqrt and cbrt rather than pow: a few times cheaper).
  double smoothing_length(double volume) const {
    if constexpr (D::dims == 1)
      return eta_ * volume;
    else if constexpr (D::dims == 2)
      return eta_ * std::sqrt(volume);
    else
      return eta_ * std::cbrt(volume);
  }

 private:
  friend struct GradientPass<RateEvaluator>;
  friend struct DensitySumPass<RateEvaluator>;
  friend struct StressPass<RateEvaluator>;
  friend struct LanePairPass<RateEvaluator>;

  void update_smoothing_lengths(Particles<D>& p) const {
    const std::size_t n = p.size();
    HVSPH_PARALLEL_FOR
    for (std::size_t i = 0; i < n; ++i) {
      p.h[i] = smoothing_length(D::volume(p.m[i], p.rho[i], p.x[i]));
    }
  }

  void build_search(const Particles<D>& p) {
    if constexpr (has_ghosts) {
      ghosts_.build(p, K::support, boundaries_);
      search_.build(ghosts_.positions(), ghosts_.smoothing(), K::support);
    } else if constexpr (pairs_once) {
      search_.build_pairs_once(p.x, p.h, K::support);
    } else {
      search_.build(p.x, p.h, K::support);
    }
    if constexpr (detail::anchored_order<S>()) search_.anchor(order_keys(p));
  }

  //! The key each search index is summed in order of (AnchoredLists): a particle's id, and a
  //! ghost's mirror and its source's id after every particle.
  std::vector<std::uint64_t> order_keys(const Particles<D>& p) const {
    std::vector<std::uint64_t> key(p.id.begin(), p.id.end());
    if constexpr (has_ghosts) {
      for (std::size_t g = 0; g < ghosts_.count(); ++g) {
        const std::uint64_t mirror = ghosts_.mirror_of_ghost(g) + 1;
        key.push_back((mirror << 32) | p.id[ghosts_.source_of(p.size() + g, p.size())]);
      }
    }
    return key;
  }

  const Particles<D>& particles() const { return *particles_; }

  //! Positions and smoothing lengths that the neighbour indices refer to (with ghosts).
  const std::vector<Vector>& search_positions() const {
    if constexpr (has_ghosts)
      return ghosts_.positions();
    else
      return particles().x;
  }
  const std::vector<double>& search_smoothing() const {
    if constexpr (has_ghosts)
      return ghosts_.smoothing();
    else
      return particles().h;
  }

  //! The real particle behind neighbour index j (j itself unless j is a ghost).
  std::size_t source_of(std::size_t j) const {
    if constexpr (has_ghosts)
      return ghosts_.source_of(j, particles().size());
    else
      return j;
  }

  //! Velocity of neighbour index j (a ghost moves as the mirror image of its source).
  Vector neighbour_velocity(std::size_t j) const {
    const std::size_t n = particles().size();
    if constexpr (has_ghosts) {
      if (j >= n) {
        Vector v;
        ghosts_.with_mirror_of_ghost(j - n, boundaries_, [&](const auto& b) {
          v = b.reflect_vector(particles().v[source_of(j)]);
        });
        return v;
      }
    }
    return particles().v[j];
  }

  //! The pair state of neighbour index i; a ghost is its source particle mirrored.
  State load(std::size_t i) const {
    const Particles<D>& p = particles();
    if constexpr (has_ghosts) {
      if (i >= p.size()) {
        State s = load(source_of(i));
        ghosts_.with_mirror_of_ghost(i - p.size(), boundaries_,
                                     [&](const auto& b) { s = mirrored(b, s); });
        return s;
      }
    }
    State s;
    s.x = p.x[i];
    s.v = p.v[i];
    load_scalars(i, s);
    if constexpr (I::needs_gradients) {
      s.grad_p = grad_p_[i];
      s.strain_rate = detail::unpack<D::dims>(strain_rate_[i]);
    }
    return s;
  }

  //! The scalars of real particle i's pair state (all but x, v and the gradients), into a state of
  //! any dimension type: load()'s, and the lanes' (evaluation/lane_pass.hpp).
  template <class PairStateOf>
  [[gnu::always_inline]] inline void load_scalars(std::size_t i, PairStateOf& s) const {
    const Particles<D>& p = particles();
    if constexpr (D::has_geometric_sources)
      s.mass = kernel_mass_[i];
    else
      s.mass = D::kernel_mass(p.m[i], p.x[i]);
    s.rho = p.rho[i];
    s.inverse_rho = inverse_density_[i];
    s.e = p.e[i];
    s.p = pressure_[i];
    s.c = sound_speed_[i];
    if constexpr (detail::needs_shock_slope<I>()) s.shock_slope = shock_slope_[i];
    if constexpr (detail::needs_gamma<I>()) s.gamma = gamma_[i];
  }

  //! The D × D block of the deviatoric stress of neighbour index k (materials with strength); a
  //! ghost's is its source's mirrored, M S M (M the reflection, diagonal).
  Matrix deviator_block(std::size_t k) const requires(has_strength) {
    return mirrored_for(k, tensor_block<D::dims>((*deviator_)[source_of(k)]));
  }
  //! A tensor t of neighbour index k's source particle as neighbour k sees it: t itself, or for
  //! a ghost its mirror image M t M (M the reflection, diagonal).
  Matrix mirrored_for(std::size_t k, Matrix t) const {
    if constexpr (has_ghosts) {
      const std::size_t n = particles().size();
      if (k >= n) {
        ghosts_.with_mirror_of_ghost(k - n, boundaries_, [&](const auto& b) {
          const Matrix reflect = b.reflect_vector(Vector::Ones()).asDiagonal();
          t = reflect * t * reflect;
        });
      }
    }
    return t;
  }

  //! Both rates of a pair of solids (docs/physics.md §8): an interaction that takes the
  //! deviator's pair terms gets them whole (eq. S4); a contact solver solves the contact problem
  //! for each side's normal stress p - e·S·e, and the deviator's shear part is added as in S4
  //! (eq. S10, after Parshikov & Medin 2002).
  //! Neighbour indices i and j are those of a and b; with the artificial stress, the pair adds
  //! (R_i + R_j) f_ijⁿ, f_ij = W(r_ij)/W(Δp), whole in both families (eq. S18).
  PairRates<D> solid_pair_rates(std::size_t i, std::size_t j, const State& a, const State& b,
                                const Matrix& deviator_a, const Matrix& deviator_b,
                                const PairGeometry<D>& g) const requires(has_strength) {
    PairRates<D> r;
    if constexpr (detail::accepts_deviatoric_stress<I>()) {
      r = rates_of_pair(interaction_, a, b, g);
      add_pair_rates(r, deviatoric_pair_rates<D>(deviator_a, deviator_b, a, b, g));
    } else {
      State normal_a = a, normal_b = b;
      normal_a.p -= g.e_ij.dot(deviator_a * g.e_ij);
      normal_b.p -= g.e_ij.dot(deviator_b * g.e_ij);
      r = rates_of_pair(interaction_, normal_a, normal_b, g);
      add_pair_rates(r, deviatoric_pair_rates<D, true>(deviator_a, deviator_b, a, b, g));
    }
    if constexpr (has_artificial_stress) {
      const double f = K::template value<D::dims>(g.r / g.h_ij, 1.0) / spacing_kernel_;
      const double weight = std::pow(f, artificial_exponent_[i]);
      add_pair_rates(
          r, tensor_pair_rates<D>(
                 weight * (artificial_stress_block(i) + artificial_stress_block(j)), a, b, g));
    }
    return r;
  }
  //! R of neighbour index k (artificial stress); a ghost's is its source's mirrored, M R M.
  Matrix artificial_stress_block(std::size_t k) const requires(has_artificial_stress) {
    return mirrored_for(k, artificial_stress_[source_of(k)]);
  }

  //! A pair state reflected in mirror b: position, velocity and gradients (M the reflection,
  //! diagonal: ∇p → M∇p, the strain rate → M ε̇ M).
  template <class B>
  static State mirrored(const B& b, State s) {
    s.x = b.reflect_point(s.x);
    s.v = b.reflect_vector(s.v);
    if constexpr (I::needs_gradients) {
      s.grad_p = b.reflect_vector(s.grad_p);
      const Matrix reflect = b.reflect_vector(Vector::Ones()).asDiagonal();
      s.strain_rate = reflect * s.strain_rate * reflect;
    }
    return s;
  }

  //! 1/h and the kernel's gradient_scale(h) of every neighbour index: the pair loops then take
  //! no division but 1/r.
  void update_kernel_factors() {
    const std::vector<double>& h = search_smoothing();
    inverse_h_.resize(h.size());
    gradient_scale_.resize(h.size());
    HVSPH_PARALLEL_FOR
    for (std::size_t k = 0; k < h.size(); ++k) {
      inverse_h_[k] = 1.0 / h[k];
      gradient_scale_[k] = K::template gradient_scale<D::dims>(h[k]);
    }
    if constexpr (D::has_geometric_sources) {  // RZ: planar masses and pair weights, per ring
      const Particles<D>& p = particles();
      const std::size_t n = p.size();
      kernel_mass_.resize(n);
      pair_weight_.resize(h.size());
      HVSPH_PARALLEL_FOR
      for (std::size_t k = 0; k < h.size(); ++k) {
        pair_weight_[k] = D::pair_weight(search_positions()[k], h[k]);
        if (k < n) kernel_mass_[k] = D::kernel_mass(p.m[k], p.x[k]);
      }
    }
  }

  //! Pair geometry of (i, j); false for coincident particles, which exert no force.
  bool geometry(std::size_t i, std::size_t j, PairGeometry<D>& g) const {
    const Vector dx = search_positions()[j] - particles().x[i];
    const double r2 = dx.squaredNorm();
    if (!(r2 > 0.0)) return false;
    fill_geometry(i, j, dx, r2, g);
    return true;
  }
  //! The pair geometry of neighbour indices i and j from x_j - x_i and its r² > 0, for any vector
  //! type (geometry()'s, and the lanes' of evaluation/lane_pass.hpp).
  template <class V, class Geometry>
  [[gnu::always_inline]] inline void fill_geometry(std::size_t i, std::size_t j, const V& dx,
                                                   double r2, Geometry& g) const {
    g.r = std::sqrt(r2);
    const double inverse_r = 1.0 / g.r;
    g.e_ij = dx * inverse_r;
    g.h_ij = 0.5 * (particles().h[i] + search_smoothing()[j]);
    // Mean of the two kernels' slopes (Hernquist & Katz 1989, ApJS 70, eq. 2.10): symmetric in
    // (i, j), so momentum and energy are conserved pair by pair.
    g.dwdr_i = gradient_scale_[i] * K::shape_slope(g.r * inverse_h_[i]);
    g.dwdr_j = gradient_scale_[j] * K::shape_slope(g.r * inverse_h_[j]);
    g.dwdr = 0.5 * (g.dwdr_i + g.dwdr_j);
  }

  std::span<const std::uint32_t> owned_neighbours_of(std::size_t i, NeighbourBuffer& buffer) const {
    return hvsph::owned_neighbours_of<pairs_once>(search_, i, buffer);
  }
  template <class F>
  void for_each_owner_in_blocks(F&& add_pairs_of) const {
    hvsph::for_each_owner_in_blocks<pairs_once>(search_, particles().size(), add_pairs_of);
  }

  //! The pair pass of symmetric_pass: each pair evaluated once, by rates_of_pair(), its two
  //! rates added to both particles: momentum is exchanged pair by pair, so it is conserved to
  //! round-off, and the pass does half the pair arithmetic of a gather.
  //! With a halo (`skip_halo_pairs`), the pairs of two particles from `rated` on are not
  //! evaluated: no rate of theirs is kept.
  template <bool skip_halo_pairs = false>
  void accumulate_each_pair_once(std::size_t rated) {
    signal_.assign(sound_speed_.begin(), sound_speed_.end());
    if constexpr (across_lanes) {
      // the interaction with its run-time switches resolved: no branch in a lane
      with_terms_resolved(interaction_, [this, rated](const auto& interaction) {
        for_each_owner_in_blocks([&](std::size_t i, NeighbourBuffer& buffer) {
          LanePairPass<RateEvaluator>::template add_pairs_of<skip_halo_pairs>(*this, interaction, i,
                                                                              buffer, rated);
        });
      });
    } else {
      for_each_owner_in_blocks([this, rated](std::size_t i, NeighbourBuffer& buffer) {
        accumulate_pairs_of<skip_halo_pairs>(i, buffer, rated);
      });
    }
  }

  //! Adds the pairs i owns (owned_neighbours_of) to the rates and signal velocities of i and j.
  template <bool skip_halo_pairs>
  void accumulate_pairs_of(std::size_t i, NeighbourBuffer& buffer,
                           [[maybe_unused]] std::size_t rated) {
    const State a = load(i);
    PairRate<D> sum;
    double v_sig = 0.0;
    PairGeometry<D> g;
    [[maybe_unused]] Matrix deviator_i;
    if constexpr (has_strength) deviator_i = deviator_block(i);
    for (const std::uint32_t j : owned_neighbours_of(i, buffer)) {
      if constexpr (skip_halo_pairs) {
        if (i >= rated && j >= rated) continue;
      }
      if (!geometry(i, j, g)) continue;
      const State b = load(j);
      PairRates<D> r;
      if constexpr (has_strength) {
        r = solid_pair_rates(i, j, a, b, deviator_i, deviator_block(j), g);
      } else {
        r = rates_of_pair(interaction_, a, b, g);
      }
      sum.drho += r.i.drho;
      sum.dv += r.i.dv;
      sum.de += r.i.de;
      rates_.drho[j] += r.j.drho;
      rates_.dv[j] += r.j.dv;
      rates_.de[j] += r.j.de;
      const double pair_signal = interaction_.signal_velocity(a, b, g);  // symmetric in the pair
      v_sig = std::max(v_sig, pair_signal);
      signal_[j] = std::max(signal_[j], pair_signal);
    }
    rates_.drho[i] += sum.drho;
    rates_.dv[i] += sum.dv;
    rates_.de[i] += sum.de;
    signal_[i] = std::max(signal_[i], v_sig);
  }

  //! The pair pass with ghosts or hoop sums: each particle sums over all its neighbours (the
  //! first `rated` of them; the others, a halo, get none).
  void accumulate_per_particle(std::size_t rated) {
    const Particles<D>& p = particles();
    const std::size_t n = p.size();
    signal_.assign(n, 0.0);
    HVSPH_PRAGMA(omp parallel HVSPH_TEAM) {  // one decoding buffer per thread
      NeighbourBuffer buffer;
      HVSPH_PRAGMA(omp for schedule(dynamic, 256))
      for (std::size_t i = 0; i < rated; ++i) {
        const State a = load(i);
        PairRate<D> sum;
        double v_sig = a.c;
        PairGeometry<D> g;
        [[maybe_unused]] Matrix deviator_i;
        if constexpr (has_strength) deviator_i = deviator_block(i);
        [[maybe_unused]] GeometricSum<D, detail::variational_hoop_terms<I>()> hoop;
        // the variational hoop terms' per-ring factors: p_i/ρ_i² and w_i = 1/(2π r_i)
        [[maybe_unused]] double work_i = 0.0, ring_weight_i = 0.0;
        if constexpr (detail::variational_hoop_terms<I>()) {
          work_i = a.p * a.inverse_rho * a.inverse_rho;
          ring_weight_i = a.mass / p.m[i];
        }
        for (const std::uint32_t j : neighbours_of(search_, i, buffer)) {
          if (!geometry(i, j, g)) continue;
          State b = load(j);
          [[maybe_unused]] const double planar_mass = b.mass;
          if constexpr (D::has_geometric_sources) {
            // RZ: the symmetric pair mass in the sums, and its excess over the planar mass
            b.mass = D::pair_mass(p.m[source_of(j)], pair_weight_[i], pair_weight_[j]);
            if constexpr (detail::variational_hoop_terms<I>()) {
              const double h_j = search_smoothing()[j];
              sum.dv += D::add_to_compatible_hoop_sum(
                  hoop, work_i, b.p * b.inverse_rho * b.inverse_rho, planar_mass, p.m[source_of(j)],
                  b.mass, ring_weight_i, g.dwdr_i, g.dwdr_j, (a.v - b.v).dot(g.e_ij), g.e_ij,
                  K::template value<D::dims>(g.r * inverse_h_[i], p.h[i]),
                  K::template value<D::dims>(g.r * inverse_h_[j], h_j),
                  D::radial_strain_rate(b.v[D::radial], b.x[D::radial], h_j));
            } else {
              D::add_to_hoop_sum(hoop, b.mass, planar_mass, b.rho, g.dwdr, g.e_ij);
            }
          }
          PairRate<D> r;
          if constexpr (has_strength) {
            r = solid_pair_rates(i, j, a, b, deviator_i, deviator_block(j), g).i;
          } else {
            r = interaction_.rate(a, b, g);
          }
          if constexpr (D::has_geometric_sources) {
            // continuity is the planar divergence: j's planar mass, not the symmetric pair mass
            sum.drho += r.drho * (planar_mass / b.mass);
          } else {
            sum.drho += r.drho;
          }
          sum.dv += r.dv;
          sum.de += r.de;
          v_sig = std::max(v_sig, interaction_.signal_velocity(a, b, g));
        }
        // Hoop terms of axisymmetric geometry (docs/physics.md §3); compiled out elsewhere.
        if constexpr (D::has_geometric_sources) {
          if constexpr (detail::variational_hoop_terms<I>()) {
            D::add_compatible_geometric_sources(a, p.m[i], p.h[i],
                                                K::template value<D::dims>(0.0, p.h[i]), hoop, sum);
          } else {
            D::add_geometric_sources(a, p.h[i], hoop, sum);
            if constexpr (has_strength) {
              D::add_deviatoric_hoop_terms(a, (*deviator_)[i][5], hoop, sum);  // S_θθ
            }
          }
        }
        rates_.drho[i] = sum.drho;
        rates_.dv[i] = sum.dv;
        rates_.de[i] = sum.de;
        signal_[i] = v_sig;
      }
    }
  }

  //! The particles that get rates: all n, or those before a halo.
  template <class Halo>
  static std::size_t rated_count(const Halo& halo, std::size_t n) {
    if constexpr (Halo::present)
      return halo.owned();
    else
      return n;
  }

  //! Kernel-corrected gradients of p and v (evaluation/gradients.hpp).
  void compute_gradients() { GradientPass<RateEvaluator>::run(*this); }

  [[no_unique_address]] I interaction_;
  double eta_;
  Bounds boundaries_;
  [[no_unique_address]] Effs effects_;
  S search_;
  const Particles<D>* particles_ = nullptr;  //!< those of the evaluation under way
  Rates<D> rates_;
  std::vector<double> pressure_, sound_speed_, signal_;
  std::vector<double> inverse_density_;             //!< 1/ρ of each particle
  std::vector<double> shock_slope_;                 //!< two-shock solvers: the EOS's A
  std::vector<double> gamma_;                       //!< the exact gas solver: the gases' γ
  double lattice_sum_ = 1.0;                        //!< sums_density: S(η)
  std::vector<double> density_sum_, shepard_sum_;   //!< sums_density: the pass's sums
  std::vector<std::uint8_t> summed_;                //!< sums_density: ρ set by the sum
  std::vector<double> inverse_h_, gradient_scale_;  //!< per neighbour index (update_kernel_factors)
  std::vector<double> kernel_mass_, pair_weight_;   //!< RZ only: planar mass, pair weight
  std::vector<Vector> grad_p_;                      //!< ∇p (gradient pass)
  std::vector<SymmetricMatrix> strain_rate_;        //!< ½(∇v + ∇vᵀ) (gradient pass)
  std::vector<Matrix> velocity_gradient_;           //!< strength: ∇v, kernel-corrected
  std::vector<Matrix> velocity_correction_;         //!< strength: M of the symmetric pass
  const std::vector<PackedTensor>* deviator_ = nullptr;  //!< strength: the particles' S
  std::vector<PackedTensor> damaged_deviator_;           //!< weakening failure: (1 - D) S
  std::vector<Matrix> artificial_stress_;                //!< artificial stress: R of each particle
  std::vector<double> artificial_exponent_;  //!< artificial stress: n of each particle's material
  double spacing_kernel_ = 1.0;              //!< artificial stress: W(Δp) for h = 1 (Δp = 1/η)
  [[no_unique_address]] std::conditional_t<has_ghosts, MirrorGhosts<D, Bounds>, detail::NoGhosts>
      ghosts_;
};

}  // namespace hvsph
