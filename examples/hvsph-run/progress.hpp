#pragma once
// Progress of a run on stderr: a bar redrawn in place when stderr is a terminal, plain lines
// every few seconds otherwise, nothing with --quiet.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace runner {

//! "1 h 02 min", "3 min 05 s", "12 s": a duration for people.
inline std::string duration_text(double seconds) {
  char out[48];
  if (!(seconds >= 0.0) || seconds > 1e8) return "?";
  const auto s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) {
    std::snprintf(out, sizeof out, "%ld h %02ld min", s / 3600, (s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(out, sizeof out, "%ld min %02ld s", s / 60, s % 60);
  } else {
    std::snprintf(out, sizeof out, "%ld s", s);
  }
  return out;
}

//! Reports simulated time, step, time step, steps per second (seconds per step below one) and
//! the estimated time left.
class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  //! A report of a run from scene time `t_start` to `t_end`; `quiet` silences it.
  Progress(bool quiet, double t_start, double t_end)
      : quiet_(quiet),
        terminal_(isatty(fileno(stderr)) != 0),
        t_start_(t_start),
        t_end_(t_end),
        start_(Clock::now()),
        last_(start_) {}

  //! After a step: scene time t, steps taken, last time step dt.
  void update(double t, std::size_t steps, double dt) {
    if (quiet_) return;
    if (first_step_ == 0) first_step_ = steps;
    const Clock::time_point now = Clock::now();
    if (recent_.empty()) recent_.push_back({now, t});  // where the pace is measured from
    const double since = std::chrono::duration<double>(now - last_).count();
    if (since < (terminal_ ? 0.2 : 10.0)) return;
    last_ = now;
    print(t, steps, dt, now);
  }

  //! A line at an output time (kept on screen above the bar).
  void note(const std::string& text) {
    if (quiet_) return;
    if (terminal_) std::fprintf(stderr, "\r\033[K");
    std::fprintf(stderr, "%s\n", text.c_str());
  }

  //! Ends the bar's line.
  void finish(double t, std::size_t steps, double dt) {
    if (quiet_) return;
    print(t, steps, dt, Clock::now());
    if (terminal_) std::fprintf(stderr, "\n");
  }

 private:
  void print(double t, std::size_t steps, double dt, Clock::time_point now) {
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double done =
        t_end_ > t_start_ ? std::clamp((t - t_start_) / (t_end_ - t_start_), 0.0, 1.0) : 1.0;
    const double rate = wall > 0.0 ? static_cast<double>(steps - first_step_) / wall : 0.0;
    // The time left at the pace of the last minute or so of simulated time per wall second, not
    // the whole run's: the time step grows or shrinks with the flow (a blast's grows tenfold).
    while (recent_.size() > 1 &&
           std::chrono::duration<double>(now - recent_[1].wall).count() > pace_window_seconds) {
      recent_.erase(recent_.begin());
    }
    recent_.push_back({now, t});
    const double span = std::chrono::duration<double>(now - recent_.front().wall).count();
    const double pace = span > 0.0 ? (t - recent_.front().t) / span : 0.0;
    const std::string left = done >= 1.0  ? duration_text(0.0)
                             : pace > 0.0 ? duration_text((t_end_ - t) / pace)
                                          : "?";
    char speed[32];
    if (rate >= 1.0 || rate == 0.0) {
      std::snprintf(speed, sizeof speed, "%.0f steps/s", rate);
    } else {
      std::snprintf(speed, sizeof speed, "%.3g s/step", 1.0 / rate);
    }
    char line[256];
    std::snprintf(line, sizeof line, "t = %-10.4g of %.4g  step %zu  dt %.3g  %s  %s left", t,
                  t_end_, steps, dt, speed, left.c_str());
    if (terminal_) {
      constexpr int width = 30;
      const int filled = static_cast<int>(done * width + 0.5);
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(width, '.');
      std::fprintf(stderr, "\r\033[K[%s] %3.0f%%  %s", bar.c_str(), 100.0 * done, line);
      std::fflush(stderr);
    } else {
      std::fprintf(stderr, "%3.0f%%  %s\n", 100.0 * done, line);
    }
  }

  struct Sample {
    Clock::time_point wall;
    double t;
  };
  static constexpr double pace_window_seconds = 60.0;

  bool quiet_, terminal_;
  double t_start_, t_end_;
  Clock::time_point start_, last_;
  std::size_t first_step_ = 0;
  std::vector<Sample> recent_;  //!< the reports of the last pace_window_seconds (and one before)
};

}  // namespace runner
