// What `gig run` says while a run goes on: a one-line progress display that
// redraws in place on a terminal (step k / max, λ₂ and λ₂ under attack,
// elapsed and estimated time), and messages filtered by a log level.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include "gig/game.h"

namespace gig::app {

enum class LogLevel { kError, kWarning, kInfo, kDebug };

// "error", "warning", "info", "debug"; false for anything else.
bool ParseLogLevel(const std::string& text, LogLevel& level);

class Progress {
 public:
  // `line` = draw the progress line (a terminal, not --quiet); `max_steps`
  // <= 0 when unknown. Messages go to `err`, the line to `out`.
  Progress(bool line, int max_steps, LogLevel level, std::FILE* out = stdout, std::FILE* err = stderr);

  void set_max_steps(int max_steps) { max_steps_ = max_steps; }
  // The game's symbol for its value (λ₂), shown on the line; default: its key.
  void set_value_symbol(std::string symbol) { symbol_ = std::move(symbol); }

  // After every recorded step: messages for its moves, then the line.
  void OnStep(const Json& step);
  // Removes the line (before the final summary).
  void Finish();

  // The line for `step` after `elapsed` seconds (no control characters).
  static std::string Line(const Json& step, int max_steps, double elapsed,
                          const std::string& symbol = "");

 private:
  void Message(LogLevel level, const std::string& text);
  double Elapsed() const;

  bool line_;
  int max_steps_;
  LogLevel level_;
  std::FILE* out_;
  std::FILE* err_;
  bool drawn_ = false;
  std::string symbol_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace gig::app
