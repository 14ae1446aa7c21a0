#pragma once
// Ctrl-C and kill: the first SIGINT or SIGTERM lets the run finish its step and write a
// checkpoint (run.hpp); a second one ends the program at once (the default action again).
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string>

namespace runner {

//! The signal that asked the run to stop (0: none yet).
inline volatile std::sig_atomic_t interrupted_by = 0;

//! Thrown between steps once a signal asked the run to stop.
struct Interrupted {
  int signal;
};

extern "C" inline void on_interrupt(int signal) {
  interrupted_by = signal;
  std::signal(signal, SIG_DFL);  // a second Ctrl-C stops at once
  constexpr char text[] =
      "\nhvsph-run: interrupted: finishing the step to write a checkpoint (again to stop now)\n";
  [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, text, sizeof text - 1);
}

//! Installs on_interrupt for SIGINT and SIGTERM.
inline void catch_interrupts() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

//! The signal that asked the run to stop, or 0, after step `steps`. For the tests, the
//! environment's HVSPH_RUN_INTERRUPT_AT_STEP=N raises SIGINT itself after step N (the same path
//! as Ctrl-C).
inline int interrupt_signal(std::size_t steps) {
  static const long raise_at = [] {
    const char* text = std::getenv("HVSPH_RUN_INTERRUPT_AT_STEP");
    return text ? std::strtol(text, nullptr, 10) : -1L;
  }();
  if (raise_at >= 0 && steps == static_cast<std::size_t>(raise_at)) std::raise(SIGINT);
  return interrupted_by;
}

//! `word` as one word of a POSIX shell's command line: as it is when it is plain, else in single
//! quotes (a quote inside as '\'').
inline std::string shell_word(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-+=./:,@%") == std::string::npos;
  if (plain) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

//! "SIGINT", "SIGTERM" or "signal N".
inline std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace runner
