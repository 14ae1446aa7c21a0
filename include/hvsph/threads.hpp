#pragma once
//! How many threads the solver's loops use on a shared machine. OpenMP sets the most
//! (OMP_NUM_THREADS, omp_set_num_threads); while other processes keep cores busy, the solver
//! uses only the cores they leave free. With threads waiting for a core that another process
//! holds, each of the solver's parallel regions ends only when that core comes back, so two
//! threads beside one busy process on two cores ran 1.8-3.2 times slower than one thread
//! (docs/performance.md, "A busy machine"). Results do not depend on the thread count.
//!
//! Linux only: the load is the "procs_running" count of /proc/stat (proc(5)) less the running
//! threads of this process (/proc/self/task/*/stat), sampled between steps at most every
//! `interval` (every `first_interval` for the first samples); the busy cores are the lower median
//! of the last `window` samples. Elsewhere, or with OMP_DYNAMIC=false (OpenMP's "do not adjust the
//! team"), the team is OpenMP's setting alone.
//!
//! Several processes of one run on a machine (MPI ranks: MpiDomain calls share_cores_among) share
//! its cores: OpenMP's default team, every core, in each would put ranks × cores threads on the
//! cores. The default then takes the rank's share, max(1, cores / processes); a count the user
//! sets (OMP_NUM_THREADS, omp_set_num_threads, before or after) stands.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>
#if defined(__linux__)
#include <unistd.h>
#endif

#include "hvsph/detail/openmp.hpp"

namespace hvsph {
namespace detail {

//! The number on the "procs_running" line of a /proc/stat text: threads of the whole machine
//! that are running or ready to run (proc(5)); nullopt where the line is missing.
inline std::optional<int> procs_running(std::string_view stat) {
  constexpr std::string_view key = "procs_running ";
  for (std::size_t at = stat.find(key); at != std::string_view::npos; at = stat.find(key, at + 1)) {
    if (at != 0 && stat[at - 1] != '\n') continue;
    int count = 0;
    std::size_t k = at + key.size();
    if (k >= stat.size() || stat[k] < '0' || stat[k] > '9') return std::nullopt;
    for (; k < stat.size() && stat[k] >= '0' && stat[k] <= '9'; ++k)
      count = 10 * count + (stat[k] - '0');
    return count;
  }
  return std::nullopt;
}

//! Whether a /proc/<pid>/task/<tid>/stat line is of a running (or runnable) thread, state R.
//! The name field between parentheses may itself hold spaces and ')', so the state is the
//! first field after the last ')'.
inline bool running_state(std::string_view task_stat) {
  const std::size_t close = task_stat.rfind(')');
  if (close == std::string_view::npos) return false;
  const std::size_t state = task_stat.find_first_not_of(' ', close + 1);
  return state != std::string_view::npos && task_stat[state] == 'R';
}

//! The cores that other processes keep busy, from samples of how many of their threads were
//! running: the lower median, so that a process that passes in one sample of five is not
//! counted, while a CPU-bound one, running or ready in every sample, is.
inline int busy_cores(std::span<const int> others) {
  if (others.empty()) return 0;
  std::vector<int> sorted(others.begin(), others.end());
  std::sort(sorted.begin(), sorted.end());
  return std::max(0, sorted[(sorted.size() - 1) / 2]);
}

//! The team for `cores` online cores while other processes keep `busy` of them busy: the cores
//! they leave free, at least 1.
inline int free_core_team(int cores, int busy) { return std::max(1, cores - std::max(0, busy)); }

//! Samples the machine's load and sets team_limit() to the cores other processes leave free.
class LoadAwareTeam {
 public:
  static constexpr std::chrono::milliseconds interval{100};  //!< least time between samples
  //! ... until the first `window` are taken: a short run learns the load in its first steps.
  static constexpr std::chrono::milliseconds first_interval{10};
  static constexpr int window = 5;  //!< samples the median is of

  //! Off where OMP_DYNAMIC says false or /proc/stat cannot be read (then team_limit() stays
  //! without limit).
  LoadAwareTeam() {
    const char* dynamic = std::getenv("OMP_DYNAMIC");
    const std::string value = dynamic ? dynamic : "";
    const bool fixed_by_user =
        value == "false" || value == "FALSE" || value == "False" || value == "0";
    enabled_ = !fixed_by_user && can_follow();
  }

  //! Samples the load when `interval` has passed since the last sample (cheap otherwise: one
  //! clock read); a call while another thread samples returns at once.
  void poll() {
    if (!enabled_.load(std::memory_order_relaxed)) return;
    const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::steady_clock::now().time_since_epoch())
                                 .count();
    if (now < next_sample_ns_.load(std::memory_order_relaxed)) return;
    if (sampling_.test_and_set(std::memory_order_acquire)) return;
    next_sample_ns_.store(
        now + std::chrono::nanoseconds(taken_ < window ? first_interval : interval).count(),
        std::memory_order_relaxed);
    sample();
    sampling_.clear(std::memory_order_release);
  }

  //! Takes one sample now and, from the second on, sets team_limit() from the last `window`.
  void sample() {
    if (!enabled_.load(std::memory_order_relaxed)) return;
    const std::optional<int> running = machine_running();
    if (!running) return;
    others_[static_cast<std::size_t>(taken_ % window)] = std::max(0, *running - own_running());
    ++taken_;
    if (taken_ < 2) return;  // one sample alone may be the shell that started the run
    const auto count = static_cast<std::size_t>(std::min(taken_, window));
    const int busy = busy_cores(std::span<const int>(others_.data(), count));
    team_limit().store(free_core_team(cores(), busy), std::memory_order_relaxed);
  }

  //! Turns the following on (where it can work) or off (the team is OpenMP's setting again).
  void enable(bool on) {
    enabled_ = on && can_follow();
    taken_ = 0;
    team_limit().store(std::numeric_limits<int>::max(), std::memory_order_relaxed);
  }
  bool enabled() const { return enabled_; }

  //! Whether following can work: more than one core, and a /proc/stat to read.
  static bool can_follow() { return cores() > 1 && machine_running().has_value(); }

  //! The online cores of the machine (1 where unknown).
  static int cores() {
#if defined(__linux__)
    return static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
#else
    return 1;
#endif
  }

  //! Threads of the whole machine running or ready to run; nullopt without /proc/stat.
  static std::optional<int> machine_running() {
    std::ifstream in("/proc/stat");
    if (!in) return std::nullopt;
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    return procs_running(text);
  }

  //! Threads of this process that are running or ready to run (the caller among them).
  static int own_running() {
    int count = 0;
    std::error_code error;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", error)) {
      std::ifstream in(task.path() / "stat");
      std::string line;
      if (in && std::getline(in, line) && running_state(line)) ++count;
    }
    return std::max(1, count);
  }

 private:
  std::atomic<bool> enabled_{false};
  std::atomic<std::int64_t> next_sample_ns_{0};
  std::atomic_flag sampling_ = ATOMIC_FLAG_INIT;
  std::array<int, window> others_{};
  int taken_ = 0;
};

//! The process's one load-aware team (the load is the machine's, so one is enough).
inline LoadAwareTeam& load_aware_team() {
  static LoadAwareTeam team;
  return team;
}

//! A process's share of `cores` cores that `processes` processes share: max(1, cores / processes).
inline int core_share_team(int cores, int processes) {
  return std::max(1, cores / std::max(1, processes));
}

}  // namespace detail

//! Shares the machine's cores among `processes` processes of one run on it (MpiDomain calls it
//! with its ranks on this node; the latest call holds): while OpenMP's setting is its default,
//! the solver's team takes at most max(1, cores / processes) threads. A count the user sets stands:
//! with OMP_NUM_THREADS set, or omp_set_num_threads already called for another count than
//! OpenMP's default (omp_get_num_procs), there is no share, and a later omp_set_num_threads for
//! another count lifts it. `processes` = 1 lifts it too.
inline void share_cores_among(int processes) {
  detail::CoreShare& share = detail::core_share();
  share.threads.store(0, std::memory_order_relaxed);
  share.for_setting.store(0, std::memory_order_relaxed);
  if (processes <= 1) return;
#if defined(_OPENMP)
  const char* count = std::getenv("OMP_NUM_THREADS");
  const bool user_set =
      (count != nullptr && *count != '\0') || omp_get_max_threads() != omp_get_num_procs();
  if (user_set) return;
  share.threads.store(detail::core_share_team(detail::LoadAwareTeam::cores(), processes),
                      std::memory_order_relaxed);
  share.for_setting.store(omp_get_max_threads(), std::memory_order_relaxed);
#endif
}

//! Whether the solver's parallel loops leave the cores that other processes keep busy (on by
//! default where the load can be read: Linux, unless OMP_DYNAMIC=false); results are the same
//! either way. Solver::step samples the load at most ten times a second (every 10 ms over its first
//! samples).
inline void follow_machine_load(bool on) { detail::load_aware_team().enable(on); }
inline bool follows_machine_load() { return detail::load_aware_team().enabled(); }

//! Threads the solver's next parallel loop takes.
inline int solver_threads() { return detail::team_threads(); }

}  // namespace hvsph
