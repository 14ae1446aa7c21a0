#pragma once
//! Loop pragmas that vanish when OpenMP is not enabled (no -Wunknown-pragmas noise). Every
//! parallel region of the library opens with HVSPH_TEAM, so it takes detail::team_threads()
//! threads: the OpenMP setting, or fewer while other processes keep cores busy (threads.hpp).
//! HVSPH_PRAGMA(text): any other OpenMP pragma, e.g. HVSPH_PRAGMA(omp parallel for HVSPH_TEAM ...).
//! HVSPH_PARALLEL_FOR_MIN(var): a static loop with a min-reduction of `var`; the minimum does
//! not depend on the order in which the threads combine, so results stay thread-count free.
#include <algorithm>
#include <atomic>
#include <limits>
#if defined(_OPENMP)
#include <omp.h>
#define HVSPH_PRAGMA(text) _Pragma(#text)
#define HVSPH_TEAM num_threads(::hvsph::detail::team_threads())
#define HVSPH_PARALLEL_FOR HVSPH_PRAGMA(omp parallel for schedule(static) HVSPH_TEAM)
#define HVSPH_PARALLEL_FOR_DYNAMIC HVSPH_PRAGMA(omp parallel for schedule(dynamic, 256) HVSPH_TEAM)
#define HVSPH_PARALLEL_FOR_BLOCKS HVSPH_PRAGMA(omp parallel for schedule(dynamic, 1) HVSPH_TEAM)
// An OpenMP clause takes a bare variable name: `var` cannot be parenthesised.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define HVSPH_PARALLEL_FOR_MIN(var) \
  HVSPH_PRAGMA(omp parallel for schedule(static) reduction(min : var) HVSPH_TEAM)
// NOLINTEND(bugprone-macro-parentheses)
#else
#define HVSPH_PRAGMA(text)
#define HVSPH_TEAM
#define HVSPH_PARALLEL_FOR
#define HVSPH_PARALLEL_FOR_DYNAMIC
#define HVSPH_PARALLEL_FOR_BLOCKS
#define HVSPH_PARALLEL_FOR_MIN(var)
#endif

namespace hvsph::detail {
//! The most threads the library's parallel regions take, whatever OpenMP allows: the cores
//! that other processes leave free, as the load-aware team last measured them (threads.hpp);
//! no limit until it does.
inline std::atomic<int>& team_limit() {
  static std::atomic<int> limit{std::numeric_limits<int>::max()};
  return limit;
}

//! The share of the node's cores that the default team takes when other processes of the run
//! share the node (hvsph::share_cores_among, threads.hpp), and the OpenMP setting
//! (omp_get_max_threads) it was made for: it holds only while that setting is unchanged, so that a
//! count the user sets afterwards stands. 0 and 0: no share.
struct CoreShare {
  std::atomic<int> threads{0};
  std::atomic<int> for_setting{0};
};
inline CoreShare& core_share() {
  static CoreShare share;
  return share;
}

//! Threads the library's next parallel region takes: OpenMP's setting (omp_get_max_threads),
//! at most team_limit(), and at most the node's share while that setting is the one the share
//! was made for; 1 without OpenMP.
inline int team_threads() {
#if defined(_OPENMP)
  const int setting = omp_get_max_threads();
  int most = std::min(setting, team_limit().load(std::memory_order_relaxed));
  const CoreShare& share = core_share();
  if (setting == share.for_setting.load(std::memory_order_relaxed)) {
    most = std::min(most, share.threads.load(std::memory_order_relaxed));
  }
  return std::max(1, most);
#else
  return 1;
#endif
}
}  // namespace hvsph::detail
