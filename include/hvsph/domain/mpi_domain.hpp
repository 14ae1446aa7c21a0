#pragma once
// The distributed domain: the particles split among MPI ranks by Zoltan's recursive coordinate
// bisection (Boman et al., Zoltan User's Guide, Sandia, §4.2), weighted by each particle's
// neighbour count, each rank evaluating its share with a halo of copies of the other ranks'
// particles around it. Included through hvsph/mpi.hpp only (target hvsph::mpi): the library
// without it needs neither MPI nor Zoltan.
#ifndef OMPI_SKIP_MPICXX  // the C interface only: MPI's deprecated C++ bindings stay out
#define OMPI_SKIP_MPICXX 1
#endif
#ifndef MPICH_SKIP_MPICXX
#define MPICH_SKIP_MPICXX 1
#endif
#include <mpi.h>
#include <zoltan.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "hvsph/analysis/conservation.hpp"
#include "hvsph/detail/input_checks.hpp"
#include "hvsph/particles.hpp"
#include "hvsph/threads.hpp"

namespace hvsph {

//! How a distributed run sums: `reproducible`, every particle's neighbours in the order of their
//! ids (AnchoredLists: every particle's state the same bits at any rank count, each pair
//! evaluated for both of its particles), or `fastest`, the one-process passes on each rank's
//! share and halo (each pair once; results differ between rank counts by round-off).
enum class RankOrder { reproducible, fastest };

//! A Solver option: the particles split among the ranks of an MPI communicator (see the file
//! comment). Each rank builds the whole scene, as one process would; the Solver keeps the share of
//! the rank (distribute()), and before each rate evaluation takes in, as a halo, copies of the
//! other ranks' particles that lie within the reach of its own: R = support·max h (twice that
//! for solids with strength). What the evaluation computes of a particle from its neighbours (a
//! summed density, the gradients) is taken for the halo from its owners as soon as it is
//! computed (refresh()), so that every value the pair pass reads of a neighbour is its owner's.
//! The halo takes part in the sums, gets no rates and is dropped after the evaluation (like the
//! RZ axis ghosts, it has no state of its own).
//! A rank messages only the ranks it shares particles with (docs/architecture.md, "The domain":
//! the halo's partners from the allgathered boxes, a repartition's by NBX), on a duplicate of
//! the communicator. Its ranks on a node share the node's cores (share_cores_among: OpenMP's
//! default team, unless the user sets a count, takes max(1, cores / ranks there)). The time step
//! is the smallest over the ranks; the budget is summed as budget() says (in the reproducible
//! mode over every particle in the order of ids).
//! The particles move between ranks (Zoltan's cuts made anew) at a step's start when the largest
//! rank's neighbour pairs exceed imbalance_tolerance times the mean, checked every check_every
//! steps; a saved evaluation (the leapfrog's) moves with them.
template <RankOrder Order = RankOrder::reproducible>
class MpiDomain {
 public:
  static constexpr bool distributed = true;
  static constexpr bool reproducible = Order == RankOrder::reproducible;
  //! A halo for the evaluator (RateEvaluator::evaluate): owned() and refresh().
  static constexpr bool present = true;

  explicit MpiDomain(MPI_Comm comm = MPI_COMM_WORLD, double imbalance_tolerance = 1.10,
                     int check_every = 20)
      : comm_(comm), tolerance_(imbalance_tolerance), check_every_(check_every) {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      throw std::logic_error("MpiDomain: MPI is not initialised (call MPI_Init first)");
    }
    detail::require(imbalance_tolerance >= 1.0, "MpiDomain", "imbalance_tolerance", ">= 1",
                    imbalance_tolerance);
    detail::require(check_every >= 1, "MpiDomain", "check_every", ">= 1", check_every);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &ranks_);
    messages_ = DuplicateCommunicator(comm_);
    MPI_Comm node = MPI_COMM_NULL;  // this rank's fellows on its node (MPI 3.1, §6.4.2)
    MPI_Comm_split_type(comm_, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
    int on_node = 1;
    MPI_Comm_size(node, &on_node);
    MPI_Comm_free(&node);
    share_cores_among(on_node);  // the default team: the node's cores over its ranks
  }

  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  MPI_Comm communicator() const { return comm_; }
  //! The particles this rank owns (the first owned() of the store while a halo is attached).
  std::size_t owned() const { return owned_; }
  //! Halo particles of the last evaluation.
  std::size_t halo() const { return halo_; }
  //! Times the particles moved between ranks (distribute() counts as the first).
  std::size_t migrations() const { return migrations_; }
  //! The other ranks the last halo was exchanged with (each sent one message and got one): those
  //! whose boxes lie within reach of this rank's (attach_halo).
  std::size_t halo_ranks() const { return halo_partners_.to.size(); }

  //! Keeps this rank's share of the whole scene `p` (the same on every rank): a contiguous slice
  //! of it, then Zoltan's cuts with unit weights; every array of `companions` (one entry a
  //! particle: a restored evaluation) is cut with the particles. Throws std::invalid_argument, on
  //! every rank, when there are fewer particles than ranks.
  template <class P, class... Arrays>
  void distribute(P& p, Arrays&... companions) {
    const std::size_t n = p.size();
    detail::require(n >= static_cast<std::size_t>(ranks_), "MpiDomain", "ranks",
                    "<= the particles (" + std::to_string(n) + ")", ranks_);
    const std::size_t first = n * static_cast<std::size_t>(rank_) / ranks_;
    const std::size_t last = n * static_cast<std::size_t>(rank_ + 1) / ranks_;
    std::vector<std::uint32_t> slice(last - first);
    std::iota(slice.begin(), slice.end(), static_cast<std::uint32_t>(first));
    keep_only(p, slice);
    (keep_only_entries(companions, slice), ...);
    owned_ = p.size();
    std::vector<float> weights(p.size(), 1.0f);
    repartition(p, weights, companions...);
  }

  //! Whether the balance is checked at step `step` (every check_every steps, on more than one
  //! rank).
  bool check_due(std::size_t step) const {
    return ranks_ > 1 && step % static_cast<std::size_t>(check_every_) == 0;
  }
  //! Whether the particles moved between ranks at the start of step `step` - 1: the pair counts of
  //! `step` are then the first after a rebalance (record_balance).
  bool repartitioned_before(std::size_t step) const {
    return rebalanced_ && step == repartitioned_at_ + 1;
  }
  //! Records the imbalance of `pairs` (collective): the largest of those measured on the first
  //! neighbour lists after each rebalance is worst_balance_after_rebalance().
  void record_balance(const std::vector<float>& pairs) {
    worst_after_ = std::max(worst_after_, imbalance(pairs));
  }
  //! The largest max/mean pair count over the ranks measured just after a rebalance (1 if none).
  double worst_balance_after_rebalance() const { return worst_after_; }
  //! Marks that the particles moved at the start of step `step` (the Solver calls it).
  void repartitioned_at(std::size_t step) {
    repartitioned_at_ = step;
    rebalanced_ = true;
  }

  //! Whether the pair counts `pairs` of this rank's particles are unbalanced: the largest rank's
  //! sum over the mean above the tolerance (a collective call; the same answer on every rank).
  bool unbalanced(const std::vector<float>& pairs) const { return imbalance(pairs) > tolerance_; }

  //! max over ranks / mean of the sums of `weights` (collective).
  double imbalance(const std::vector<float>& weights) const {
    double mine = 0.0;
    for (const float w : weights) mine += w;
    double largest = 0.0, total = 0.0;
    MPI_Allreduce(&mine, &largest, 1, MPI_DOUBLE, MPI_MAX, comm_);
    MPI_Allreduce(&mine, &total, 1, MPI_DOUBLE, MPI_SUM, comm_);
    return total > 0.0 ? largest * ranks_ / total : 1.0;
  }

  //! Zoltan's cuts for `weights` (one a particle), and the particles (and every array of
  //! `companions`, one entry a particle: a saved evaluation) moved to their new ranks.
  template <class P, class... Arrays>
  void repartition(P& p, const std::vector<float>& weights, Arrays&... companions) {
    std::vector<int> destination(p.size(), rank_);
    if (ranks_ > 1) zoltan_destinations(p, weights, destination);
    std::vector<std::vector<std::uint32_t>> send(static_cast<std::size_t>(ranks_));
    std::vector<std::uint32_t> keep;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (destination[i] == rank_)
        keep.push_back(static_cast<std::uint32_t>(i));
      else
        send[static_cast<std::size_t>(destination[i])].push_back(static_cast<std::uint32_t>(i));
    }
    const auto arrays = [&](auto&& f) {
      p.for_each_field(f);
      (f("companion", companions), ...);
    };
    exchange(arrays, send, nullptr, &keep);  // (the new owners found as NBX finds them)
    owned_ = p.size();
    ++migrations_;
  }

  //! Appends the halo to `p` (this rank's particles): a copy of every particle j of another
  //! rank that may lie within the reach of one of this rank's, reach_j = support·h_j given by its
  //! owner (`reach`, one a particle) and a pair reaching support·max(h_i, h_j): j comes when its
  //! distance from this rank's bounding box is below the larger of reach_j and the largest reach
  //! here. A collective call.
  template <class P>
  void attach_halo(P& p, const std::vector<double>& reach) {
    owned_ = p.size();
    constexpr int dims = static_cast<int>(P::Vector::RowsAtCompileTime);
    constexpr std::size_t width = 2 * dims + 1;  // lower corner, upper corner, largest reach
    std::vector<double> box(width), boxes(width * static_cast<std::size_t>(ranks_));
    for (std::size_t d = 0; d < dims; ++d) {
      box[d] = std::numeric_limits<double>::infinity();
      box[dims + d] = -std::numeric_limits<double>::infinity();
    }
    box[2 * dims] = 0.0;
    for (std::size_t i = 0; i < owned_; ++i) {
      for (std::size_t d = 0; d < dims; ++d) {
        box[d] = std::min(box[d], p.x[i][static_cast<Eigen::Index>(d)]);
        box[dims + d] = std::max(box[dims + d], p.x[i][static_cast<Eigen::Index>(d)]);
      }
      box[2 * dims] = std::max(box[2 * dims], reach[i]);
    }
    MPI_Allgather(box.data(), static_cast<int>(width), MPI_DOUBLE, boxes.data(),
                  static_cast<int>(width), MPI_DOUBLE, comm_);
    const auto squared_distance = [](const double* lower, const double* upper, const double* low,
                                     const double* high) {
      double sum = 0.0;  // between the boxes [lower, upper] and [low, high]
      for (std::size_t d = 0; d < dims; ++d) {
        const double outside = std::max({lower[d] - high[d], low[d] - upper[d], 0.0});
        sum += outside * outside;
      }
      return sum;
    };
    std::vector<std::vector<std::uint32_t>> send(static_cast<std::size_t>(ranks_));
    Partners partners;
    for (int r = 0; r < ranks_; ++r) {
      if (r == rank_ || owned_ == 0) continue;  // a rank with no particles needs no halo
      const double* lower = boxes.data() + width * static_cast<std::size_t>(r);
      const double* upper = lower + dims;
      const double reach_there = upper[dims];
      if (!(lower[0] <= upper[0])) continue;  // nor sends one
      // The test is symmetric, to the bit (both ranks compare the same two allgathered boxes and
      // reaches), so r lists this rank exactly when this rank lists r: the two exchange one
      // message each way, empty or not, and no other rank is messaged.
      const double widest = std::max(box[2 * dims], reach_there);
      if (!(squared_distance(lower, upper, box.data(), box.data() + dims) < widest * widest)) {
        continue;  // only the ranks nearby are looked at particle by particle
      }
      partners.to.push_back(r);
      partners.from.push_back(r);
      for (std::size_t i = 0; i < owned_; ++i) {
        const double* x = p.x[i].data();
        const double needed = std::max(reach[i], reach_there);
        if (squared_distance(lower, upper, x, x) < needed * needed) {
          send[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
    exchange([&](auto&& f) { p.for_each_field(f); }, send, &partners, nullptr);
    halo_ = p.size() - owned_;
    halo_send_ = std::move(send);
    halo_partners_ = std::move(partners);
  }

  //! Overwrites the halo's entries of `field` (one a particle, the halo after the first owned())
  //! with their owners' values: the evaluator's summed ρ and gradients, computed on this rank
  //! from a neighbourhood the halo's edge cuts off. A collective call, between attach_halo() and
  //! detach_halo().
  template <class T>
  void refresh(std::vector<T>& field) const {
    std::vector<T> mine(field.begin(), field.begin() + static_cast<std::ptrdiff_t>(owned_));
    field.resize(owned_);
    exchange([&](auto&& f) { f("refreshed", field); }, halo_send_, &halo_partners_, nullptr, &mine);
  }

  //! Drops the halo that attach_halo() appended.
  template <class P>
  void detach_halo(P& p) const {
    p.for_each_field([&](const char*, auto& field) { field.resize(owned_); });
  }

  double max_over_ranks(double value) const {
    double out = value;
    MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, comm_);
    return out;
  }
  //! The sum of `value` over the ranks (a collective call; MPI's order of the additions).
  double sum_over_ranks(double value) const {
    double out = value;
    MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_SUM, comm_);
    return out;
  }

  //! The smallest `dt` over the ranks, and the rank that has it (the lowest of equal ones).
  std::pair<double, int> smallest(double dt) const {
    struct {
      double value;
      int rank;
    } mine{dt, rank_}, out{};
    MPI_Allreduce(&mine, &out, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm_);
    return {out.value, out.rank};
  }

  //! The lowest rank for which `fault` is true, or -1 (a collective call).
  int first_rank_with(bool fault) const {
    const int mine = fault ? rank_ : ranks_;
    int out = ranks_;
    MPI_Allreduce(&mine, &out, 1, MPI_INT, MPI_MIN, comm_);
    return out < ranks_ ? out : -1;
  }

  //! `text` of rank `root`, on every rank.
  std::string shared_text(int root, const std::string& text) const {
    int size = static_cast<int>(text.size());
    MPI_Bcast(&size, 1, MPI_INT, root, comm_);
    std::string out = rank_ == root ? text : std::string(static_cast<std::size_t>(size), ' ');
    MPI_Bcast(out.data(), size, MPI_CHAR, root, comm_);
    return out;
  }
  //! `value` of rank `root`, on every rank (a trivially copyable value).
  template <class T>
  T shared_value(int root, T value) const {
    MPI_Bcast(&value, static_cast<int>(sizeof(T)), MPI_BYTE, root, comm_);
    return value;
  }

  //! The totals of every rank's particles. Reproducible: summed in the order of their ids, the
  //! same bits at any rank count (every rank gathers every particle's totals: memory of the
  //! particles on each rank, while a call lasts). Fastest: each rank's own totals, added in rank
  //! order (memory of the ranks; on one rank the bits of one process, summed in memory order).
  //! `effects_energy` is summed over the ranks in rank order.
  template <class P>
  auto budget(const P& p, double effects_energy) const {
    if constexpr (!reproducible) {
      auto b = budget_of(p);
      b.effects = effects_energy;
      if (ranks_ == 1) return b;
      constexpr int dims = static_cast<int>(P::Vector::RowsAtCompileTime);
      std::vector<double> mine{b.mass, b.kinetic, b.internal, b.effects};
      for (int d = 0; d < dims; ++d) mine.push_back(b.momentum[d]);
      const std::vector<double> all = all_gathered(mine);
      decltype(b) total;
      for (std::size_t at = 0; at < all.size(); at += mine.size()) {  // (in rank order)
        total.mass += all[at];
        total.kinetic += all[at + 1];
        total.internal += all[at + 2];
        total.effects += all[at + 3];
        for (int d = 0; d < dims; ++d) total.momentum[d] += all[at + 4 + d];
      }
      return total;
    }
    using Vector = typename P::Vector;
    constexpr int dims = static_cast<int>(Vector::RowsAtCompileTime);
    constexpr int width = 4 + dims;  // id, m, m v, ½ m v², m e
    std::vector<double> mine(p.size() * width);
    for (std::size_t i = 0; i < p.size(); ++i) {
      double* row = mine.data() + i * width;
      row[0] = p.id[i];
      row[1] = p.m[i];
      for (int d = 0; d < dims; ++d) row[2 + d] = p.m[i] * p.v[i][d];
      row[2 + dims] = 0.5 * p.m[i] * p.v[i].squaredNorm();
      row[3 + dims] = p.m[i] * p.e[i];
    }
    const std::vector<double> all = all_gathered(mine);
    std::vector<std::size_t> order(all.size() / width);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return all[a * width] < all[b * width]; });
    decltype(budget_of(p)) b;
    for (const std::size_t k : order) {  // as budget_of() adds them, in the order of ids
      const double* row = all.data() + k * width;
      b.mass += row[1];
      for (int d = 0; d < dims; ++d) b.momentum[d] += row[2 + d];
      b.kinetic += row[2 + dims];
      b.internal += row[3 + dims];
    }
    const std::vector<double> energies = all_gathered(std::vector<double>{effects_energy});
    b.effects = 0.0;
    for (const double e : energies) b.effects += e;
    return b;
  }

  //! Every rank's particles of a store like `p`, in the order of ids, on rank `root` (the others
  //! get an empty store): for output and tests. A collective call.
  template <class P>
  P gathered(const P& p, int root = 0) const {
    P out = p;
    gather(out, root);
    return out;
  }

  //! Moves every rank's particles `p`, with the entries of `companions` (one a particle), to
  //! rank `root`, in the order of ids there; the other ranks keep none. A collective call.
  template <class P, class... Arrays>
  void gather(P& p, int root, Arrays&... companions) const {
    std::vector<std::vector<std::uint32_t>> send(static_cast<std::size_t>(ranks_));
    std::vector<std::uint32_t> none;
    Partners partners;  // every other rank sends to the root, which sends nothing
    if (rank_ != root) {
      send[static_cast<std::size_t>(root)].resize(p.size());
      std::iota(send[static_cast<std::size_t>(root)].begin(),
                send[static_cast<std::size_t>(root)].end(), 0u);
      partners.to.push_back(root);
    } else {
      for (int r = 0; r < ranks_; ++r) {
        if (r != root) partners.from.push_back(r);
      }
    }
    const auto arrays = [&](auto&& f) {
      p.for_each_field(f);
      (f("companion", companions), ...);
    };
    exchange(arrays, send, &partners, rank_ == root ? nullptr : &none);
    std::vector<std::uint32_t> order(p.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
    p.permute(order);
    (permute_field(companions, order), ...);
  }

 private:
  //! The ranks an exchange sends to and receives from, each in ascending order: a message, empty
  //! or not, to each rank of `to` and from each of `from` (the other ranks' lists agree).
  struct Partners {
    std::vector<int> to, from;
  };

  //! A duplicate of a communicator (MPI_Comm_dup), freed with its owner unless MPI is finalised:
  //! the exchanges' messages never meet the program's own.
  class DuplicateCommunicator {
   public:
    DuplicateCommunicator() = default;
    explicit DuplicateCommunicator(MPI_Comm of) { MPI_Comm_dup(of, &comm_); }
    DuplicateCommunicator(DuplicateCommunicator&& other) noexcept
        : comm_(std::exchange(other.comm_, MPI_COMM_NULL)) {}
    DuplicateCommunicator& operator=(DuplicateCommunicator&& other) noexcept {
      if (this != &other) {
        release();
        comm_ = std::exchange(other.comm_, MPI_COMM_NULL);
      }
      return *this;
    }
    DuplicateCommunicator(const DuplicateCommunicator&) = delete;
    DuplicateCommunicator& operator=(const DuplicateCommunicator&) = delete;
    ~DuplicateCommunicator() { release(); }
    MPI_Comm get() const { return comm_; }

   private:
    void release() noexcept {
      int finalised = 0;
      MPI_Finalized(&finalised);
      if (comm_ != MPI_COMM_NULL && !finalised) MPI_Comm_free(&comm_);
      comm_ = MPI_COMM_NULL;
    }
    MPI_Comm comm_ = MPI_COMM_NULL;
  };

  static constexpr int listed_tag = 1;  //!< the messages of an exchange between listed partners
  static constexpr int found_tag = 2;   //!< NBX's, 2 and 3 by turns

  //! A count of particles as MPI takes it.
  static int message_count(std::size_t particles) {
    if (particles > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      throw std::overflow_error("MpiDomain: more than INT_MAX particles in one message");
    }
    return static_cast<int>(particles);
  }

  //! Sends particle send[r][k] of every array `arrays` visits (f(name, vector)) to rank r, and
  //! appends what the others send, in rank order; then, if `keep` is given, keeps only the
  //! local entries it lists (in its order) ahead of the received ones. One message from a rank to
  //! another, every array's entries packed in it, and only between the ranks `partners` lists;
  //! without partners, to the ranks with entries in `send`, from the senders that NBX finds
  //! (Hoefler, Siebert & Lumsdaine 2010, "Scalable communication protocols for dynamic sparse
  //! data exchange", PPoPP, §3.3: synchronous sends, then a non-blocking barrier once they are
  //! matched). (`source`, when given, is the one array's values to send, in place of its own.)
  template <class Arrays, class Source = std::vector<char>>
  void exchange(Arrays&& arrays, const std::vector<std::vector<std::uint32_t>>& send,
                const Partners* partners, const std::vector<std::uint32_t>* keep,
                const Source* source = nullptr) const {
    std::size_t particle_bytes = 0;  // every array's entry of one particle
    arrays([&](const char*, auto& field) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      static_assert(std::is_trivially_destructible_v<T> && std::is_standard_layout_v<T>,
                    "MpiDomain: a field is sent as its bytes (numbers, Eigen's fixed sizes)");
      particle_bytes += sizeof(T);
    });
    std::vector<int> to;
    if (partners) {
      to = partners->to;
    } else {
      for (int r = 0; r < ranks_; ++r) {
        if (!send[static_cast<std::size_t>(r)].empty()) to.push_back(r);
      }
    }
    // A message: one block an array, of its entries in the order of send[r].
    std::vector<std::vector<char>> outgoing(to.size());
    for (std::size_t k = 0; k < to.size(); ++k) {
      outgoing[k].resize(send[static_cast<std::size_t>(to[k])].size() * particle_bytes);
    }
    std::size_t ahead = 0;  // the bytes of a particle's entries in the arrays packed before
    arrays([&](const char*, auto& field) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      const auto& values = [&]() -> const std::vector<T>& {
        if constexpr (std::is_same_v<Source, std::vector<T>>) {
          if (source) return *source;
        }
        return field;
      }();
      for (std::size_t k = 0; k < to.size(); ++k) {
        const std::vector<std::uint32_t>& listed = send[static_cast<std::size_t>(to[k])];
        char* out = outgoing[k].data() + listed.size() * ahead;
        for (const std::uint32_t i : listed) {
          std::memcpy(out, static_cast<const void*>(&values[i]), sizeof(T));
          out += sizeof(T);
        }
      }
      ahead += sizeof(T);
    });
    const MPI_Comm comm = messages_.get();
    MPI_Datatype particle = MPI_BYTE;  // one particle's entries: counts are of particles
    MPI_Type_contiguous(static_cast<int>(particle_bytes), MPI_BYTE, &particle);
    MPI_Type_commit(&particle);
    const auto receive = [&](int from_rank, int tag, std::vector<char>& into) {
      MPI_Status status;
      MPI_Probe(from_rank, tag, comm, &status);
      int count = 0;
      MPI_Get_count(&status, particle, &count);
      into.resize(static_cast<std::size_t>(count) * particle_bytes);
      MPI_Recv(into.data(), count, particle, from_rank, tag, comm, MPI_STATUS_IGNORE);
    };
    std::vector<MPI_Request> sent(to.size(), MPI_REQUEST_NULL);
    std::vector<std::pair<int, std::vector<char>>> incoming;  // (the sender, its message)
    if (partners) {
      for (std::size_t k = 0; k < to.size(); ++k) {
        MPI_Isend(outgoing[k].data(), message_count(send[static_cast<std::size_t>(to[k])].size()),
                  particle, to[k], listed_tag, comm, &sent[k]);
      }
      incoming.resize(partners->from.size());
      for (std::size_t k = 0; k < incoming.size(); ++k) {
        incoming[k].first = partners->from[k];
        receive(incoming[k].first, listed_tag, incoming[k].second);
      }
    } else {
      // A rank leaves an NBX exchange only once every rank has entered its barrier, so the next
      // exchange's messages may meet this one's: they carry the other tag.
      const int tag = found_tag + static_cast<int>(discoveries_++ % 2);
      for (std::size_t k = 0; k < to.size(); ++k) {
        MPI_Issend(outgoing[k].data(), message_count(send[static_cast<std::size_t>(to[k])].size()),
                   particle, to[k], tag, comm, &sent[k]);
      }
      MPI_Request barrier = MPI_REQUEST_NULL;
      for (bool all_matched = false;;) {
        int waiting = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, tag, comm, &waiting, &status);
        if (waiting) {
          incoming.emplace_back(status.MPI_SOURCE, std::vector<char>());
          receive(status.MPI_SOURCE, tag, incoming.back().second);
          continue;
        }
        int done = 0;
        if (!all_matched) {
          MPI_Testall(static_cast<int>(sent.size()), sent.data(), &done, MPI_STATUSES_IGNORE);
          if (done) {
            all_matched = true;
            MPI_Ibarrier(comm, &barrier);
          }
        } else {
          MPI_Test(&barrier, &done, MPI_STATUS_IGNORE);
          if (done) break;
        }
      }
      std::sort(incoming.begin(), incoming.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
    }
    MPI_Waitall(static_cast<int>(sent.size()), sent.data(), MPI_STATUSES_IGNORE);
    MPI_Type_free(&particle);
    std::vector<std::size_t> count(incoming.size());
    std::size_t received = 0;
    for (std::size_t k = 0; k < incoming.size(); ++k) {
      count[k] = incoming[k].second.size() / particle_bytes;
      received += count[k];
    }
    ahead = 0;
    arrays([&](const char*, auto& field) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      if (keep) {
        std::vector<T> kept;
        kept.reserve(keep->size() + received);
        for (const std::uint32_t i : *keep) kept.push_back(field[i]);
        field.swap(kept);
      }
      std::size_t at = field.size();
      field.resize(at + received);
      for (std::size_t k = 0; k < incoming.size(); ++k) {  // in the senders' rank order
        if (count[k] == 0) continue;
        std::memcpy(static_cast<void*>(field.data() + at),
                    incoming[k].second.data() + count[k] * ahead, count[k] * sizeof(T));
        at += count[k];
      }
      ahead += sizeof(T);
    });
  }
  template <class P>
  static void keep_only(P& p, const std::vector<std::uint32_t>& kept) {
    p.for_each_field([&](const char*, auto& field) { keep_only_entries(field, kept); });
  }
  template <class T>
  static void keep_only_entries(std::vector<T>& field, const std::vector<std::uint32_t>& kept) {
    if (field.empty()) return;  // (an absent companion: no saved evaluation)
    std::vector<T> out;
    out.reserve(kept.size());
    for (const std::uint32_t i : kept) out.push_back(field[i]);
    field.swap(out);
  }

  std::vector<double> all_gathered(const std::vector<double>& mine) const {
    int count = static_cast<int>(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(ranks_)), at(counts.size());
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
    int total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      at[r] = total;
      total += counts[r];
    }
    std::vector<double> all(static_cast<std::size_t>(total));
    MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), at.data(), MPI_DOUBLE,
                   comm_);
    return all;
  }

  //! What Zoltan's query functions read: the particles' positions, ids and weights.
  struct ZoltanView {
    const double* x;  //!< positions, dims doubles a particle
    int dims;
    const std::uint32_t* id;
    const float* weight;
    int count;
  };

  template <class P>
  void zoltan_destinations(const P& p, const std::vector<float>& weights,
                           std::vector<int>& destination) {
    if (!zoltan_) {
      float version = 0.0f;
      if (Zoltan_Initialize(0, nullptr, &version) != ZOLTAN_OK) {
        throw std::runtime_error("MpiDomain: Zoltan_Initialize failed");
      }
      zoltan_.reset(Zoltan_Create(comm_));
      Zoltan_Set_Param(zoltan_.get(), "DEBUG_LEVEL", "0");
      Zoltan_Set_Param(zoltan_.get(), "LB_METHOD", "RCB");
      Zoltan_Set_Param(zoltan_.get(), "NUM_GID_ENTRIES", "1");
      Zoltan_Set_Param(zoltan_.get(), "NUM_LID_ENTRIES", "1");
      Zoltan_Set_Param(zoltan_.get(), "OBJ_WEIGHT_DIM", "1");
      Zoltan_Set_Param(zoltan_.get(), "RETURN_LISTS", "EXPORT");
      Zoltan_Set_Param(zoltan_.get(), "IMBALANCE_TOL", "1.02");
      Zoltan_Set_Param(zoltan_.get(), "RCB_REUSE", "1");  // cuts moved, not made from nothing
    }
    constexpr int dims = static_cast<int>(P::Vector::RowsAtCompileTime);
    ZoltanView view{p.x.empty() ? nullptr : p.x[0].data(), dims, p.id.data(), weights.data(),
                    static_cast<int>(p.size())};
    Zoltan_Set_Num_Obj_Fn(zoltan_.get(), &count_of, &view);
    Zoltan_Set_Obj_List_Fn(zoltan_.get(), &list_of, &view);
    Zoltan_Set_Num_Geom_Fn(zoltan_.get(), &dims_of, &view);
    Zoltan_Set_Geom_Multi_Fn(zoltan_.get(), &positions_of, &view);
    int changes = 0, gid_entries = 0, lid_entries = 0, imports = 0, exports = 0;
    ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr,
                  export_lids = nullptr;
    int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr,
        *export_parts = nullptr;
    const int status =
        Zoltan_LB_Partition(zoltan_.get(), &changes, &gid_entries, &lid_entries, &imports,
                            &import_gids, &import_lids, &import_procs, &import_parts, &exports,
                            &export_gids, &export_lids, &export_procs, &export_parts);
    if (status != ZOLTAN_OK) throw std::runtime_error("MpiDomain: Zoltan_LB_Partition failed");
    for (int k = 0; k < exports; ++k) destination[export_lids[k]] = export_procs[k];
    Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
    Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
  }

  static int count_of(void* data, int* error) {
    *error = ZOLTAN_OK;
    return static_cast<ZoltanView*>(data)->count;
  }
  static int dims_of(void* data, int* error) {
    *error = ZOLTAN_OK;
    return static_cast<ZoltanView*>(data)->dims;
  }
  static void list_of(void* data, int, int, ZOLTAN_ID_PTR global, ZOLTAN_ID_PTR local, int,
                      float* weights, int* error) {
    const auto* v = static_cast<ZoltanView*>(data);
    for (int k = 0; k < v->count; ++k) {
      global[k] = v->id[k];
      local[k] = static_cast<ZOLTAN_ID_TYPE>(k);
      weights[k] = v->weight[k];
    }
    *error = ZOLTAN_OK;
  }
  static void positions_of(void* data, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR local,
                           int dims, double* out, int* error) {
    const auto* v = static_cast<ZoltanView*>(data);
    for (int k = 0; k < count; ++k) {
      for (int d = 0; d < dims; ++d) out[k * dims + d] = v->x[local[k] * v->dims + d];
    }
    *error = ZOLTAN_OK;
  }

  struct ZoltanFree {
    void operator()(Zoltan_Struct* z) const { Zoltan_Destroy(&z); }
  };

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  double tolerance_;
  int check_every_;
  std::size_t owned_ = 0, halo_ = 0, migrations_ = 0;
  std::vector<std::vector<std::uint32_t>> halo_send_;  //!< the particles sent as each rank's halo
  Partners halo_partners_;                             //!< the ranks the halo is exchanged with
  DuplicateCommunicator messages_;    //!< the exchanges' point-to-point messages, apart from the
                                      //!< program's own on comm_
  mutable unsigned discoveries_ = 0;  //!< exchanges made with NBX (their tags alternate)
  std::size_t repartitioned_at_ = 0;  //!< the step at whose start the particles last moved
  bool rebalanced_ = false;           //!< whether they have moved since distribute()
  double worst_after_ = 1.0;
  std::unique_ptr<Zoltan_Struct, ZoltanFree> zoltan_;
};

}  // namespace hvsph
