//! \file lane_pass.hpp
//! The symmetric pair pass across lanes: the pairs of a particle in chunks of `lanes`, each
//! chunk's pair arithmetic in one loop the compiler vectorises (`omp simd`), one pair a lane,
//! then its rates added to both particles one pair after the other. Each rate is computed by the
//! same expressions as the pass that takes one pair at a time, and reaches its sums in the same
//! order: the results are the same bits. Run by RateEvaluator where `vector_pairs` holds.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hvsph/detail/lane_vector.hpp"
#include "hvsph/detail/openmp.hpp"
#include "hvsph/evaluation/pair_pass.hpp"
#include "hvsph/interaction/pair.hpp"

namespace hvsph {

//! Interaction I whose symmetric pair pass runs across lanes (`true`) or one pair at a time
//! (`false`), whatever the build's default (HVSPH_VECTOR_PAIRS): for tests and benchmarks that
//! set the two side by side.
template <class I, bool across_lanes>
struct PairPassOf : I {
  static constexpr bool vector_pairs = across_lanes;
};

namespace detail {
//! The default of the symmetric pass: across lanes where the build asks for it (the CMake option
//! HVSPH_VECTOR_PAIRS, which also sets -fno-math-errno and -fno-trapping-math, without which the
//! compiler cannot vectorise a square root or a select).
#if defined(HVSPH_VECTOR_PAIRS) && HVSPH_VECTOR_PAIRS
inline constexpr bool vector_pairs_by_default = true;
#else
inline constexpr bool vector_pairs_by_default = false;
#endif
//! Whether interaction I's symmetric pass runs across lanes (PairPassOf, else the default).
template <class I>
constexpr bool vector_pairs() {
  if constexpr (requires { I::vector_pairs; })
    return I::vector_pairs;
  else
    return vector_pairs_by_default;
}
}  // namespace detail

#if defined(__clang__)
#pragma clang diagnostic push
// a build that cannot vectorise the lanes' loop (without the flags of HVSPH_VECTOR_PAIRS, or
// unoptimised) runs the lanes in turn; clang reports the loop at its function, hence the whole
// struct
#pragma clang diagnostic ignored "-Wpass-failed"
#endif
//! The lane pass of RateEvaluator Ev (its friend): first-order interactions of fluids and solids
//! without strength, in the symmetric pass.
template <class Ev>
struct LanePairPass {
  using D = typename Ev::Dim;
  using K = typename Ev::KernelType;
  using LaneDim = detail::LaneDimension<D>;
  template <class J>
  using LaneState = typename J::template State<LaneDim>;
  static constexpr int dims = D::dims;
  //! Pairs a chunk: two vectors of four doubles (AVX2), four of two (SSE2).
  static constexpr std::size_t lanes = 8;

  //! What the lanes of a chunk give: i's and j's rates, the pair's signal velocity, and whether
  //! the two particles are apart (coincident ones exert no force).
  struct Chunk {
    alignas(64) double drho_i[lanes], dv_i[dims][lanes], de_i[lanes];
    alignas(64) double drho_j[lanes], dv_j[dims][lanes], de_j[lanes];
    alignas(64) double signal[lanes], apart[lanes];
  };

  //! Adds the pairs that i owns to the rates and signal velocities of i and j, as
  //! RateEvaluator::accumulate_pairs_of does; with a halo, the pairs of two particles from
  //! `rated` on are left out.
  template <bool skip_halo_pairs, class J>
  static void add_pairs_of(Ev& ev, const J& interaction, std::size_t i, NeighbourBuffer& buffer,
                           [[maybe_unused]] std::size_t rated) {
    const LaneState<J> owner = lane_state<J>(ev, i);
    const std::size_t listed = ev.owned_neighbours_of(i, buffer).size();
    // whole chunks: the last one padded with i itself, whose lanes the sums skip
    const std::size_t padded = (listed + lanes - 1) / lanes * lanes;
    if (buffer.size() < padded) buffer.resize(padded);
    std::fill(buffer.begin() + static_cast<std::ptrdiff_t>(listed),
              buffer.begin() + static_cast<std::ptrdiff_t>(padded), static_cast<std::uint32_t>(i));
    const std::uint32_t* js = buffer.data();
    PairRate<D> sum;
    double v_sig = 0.0;
    Chunk out;
    for (std::size_t start = 0; start < listed; start += lanes) {
      HVSPH_PRAGMA(omp simd)
      for (std::size_t k = 0; k < lanes; ++k) {
        evaluate_pair(ev, interaction, i, owner, js[start + k], out, k);
      }
      const std::size_t count = std::min(lanes, listed - start);
      for (std::size_t k = 0; k < count; ++k) {  // in list order: the bits of one pair at a time
        const std::size_t j = js[start + k];
        if (out.apart[k] == 0.0) continue;
        if constexpr (skip_halo_pairs) {
          if (i >= rated && j >= rated) continue;
        }
        sum.drho += out.drho_i[k];
        for (int d = 0; d < dims; ++d) {
          sum.dv[d] += out.dv_i[d][k];
          ev.rates_.dv[j][d] += out.dv_j[d][k];
        }
        sum.de += out.de_i[k];
        ev.rates_.drho[j] += out.drho_j[k];
        ev.rates_.de[j] += out.de_j[k];
        v_sig = std::max(v_sig, out.signal[k]);
        ev.signal_[j] = std::max(ev.signal_[j], out.signal[k]);
      }
    }
    ev.rates_.drho[i] += sum.drho;
    ev.rates_.dv[i] += sum.dv;
    ev.rates_.de[i] += sum.de;
    ev.signal_[i] = std::max(ev.signal_[i], v_sig);
  }

 private:
  //! Particle j's pair state for the lanes, as RateEvaluator::load gives it; x and v read at
  //! dims·j + d of the particle arrays, an index that a vector gather takes.
  template <class J>
  [[gnu::always_inline]] static inline LaneState<J> lane_state(const Ev& ev, std::size_t j) {
    const auto& p = ev.particles();
    static_assert(sizeof(typename D::Vector) == dims * sizeof(double),
                  "LanePairPass: vectors stored without padding");
    const double* x = p.x.data()->data();
    const double* v = p.v.data()->data();
    LaneState<J> s;
    for (int d = 0; d < dims; ++d) {
      s.x[d] = x[dims * j + d];
      s.v[d] = v[dims * j + d];
    }
    ev.load_scalars(j, s);
    return s;
  }

  //! One lane: the pair (i, j) as RateEvaluator::geometry gives it, every output
  //! unconditional (a select or an early return would keep the loop from vectorising).
  template <class J>
  [[gnu::always_inline]] static inline void evaluate_pair(const Ev& ev, const J& interaction,
                                                          std::size_t i, const LaneState<J>& a,
                                                          std::size_t j, Chunk& out,
                                                          std::size_t k) {
    const LaneState<J> b = lane_state<J>(ev, j);
    const typename LaneDim::Vector dx = b.x - a.x;
    const double r2 = dx.squaredNorm();
    PairGeometry<LaneDim> g;
    // r = 0 for coincident particles: a lane of NaN, which the sums skip
    ev.fill_geometry(i, j, dx, r2, g);
    const PairRates<LaneDim> r = rates_of_pair(interaction, a, b, g);
    out.apart[k] = r2 > 0.0 ? 1.0 : 0.0;
    out.drho_i[k] = r.i.drho;
    out.de_i[k] = r.i.de;
    out.drho_j[k] = r.j.drho;
    out.de_j[k] = r.j.de;
    for (int d = 0; d < dims; ++d) {
      out.dv_i[d][k] = r.i.dv[d];
      out.dv_j[d][k] = r.j.dv[d];
    }
    out.signal[k] = interaction.signal_velocity(a, b, g);
  }
};
#if defined(__clang__)
#pragma clang diagnostic pop
#endif

}  // namespace hvsph
