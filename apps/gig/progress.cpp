#include "progress.h"

#include <cmath>

namespace gig::app {

namespace {

std::string Clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[32];
  if (seconds < 59.95)
    std::snprintf(buf, sizeof buf, "%.1f s", std::max(0.0, seconds));
  else if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

std::string Value(const Json& step, const char* key) {
  if (!step.contains(key) || !step[key].is_number()) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", step[key].get<double>());
  return buf;
}

}  // namespace

bool ParseLogLevel(const std::string& text, LogLevel& level) {
  if (text == "error") level = LogLevel::kError;
  else if (text == "warning") level = LogLevel::kWarning;
  else if (text == "info") level = LogLevel::kInfo;
  else if (text == "debug") level = LogLevel::kDebug;
  else return false;
  return true;
}

Progress::Progress(bool line, int max_steps, LogLevel level, std::FILE* out, std::FILE* err)
    : line_(line), max_steps_(max_steps), level_(level), out_(out), err_(err) {}

double Progress::Elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::Line(const Json& step, int max_steps, double elapsed,
                           const std::string& symbol) {
  const int k = step.value("step", 0);
  std::string text = "step " + std::to_string(k);
  if (max_steps > 0) text += "/" + std::to_string(max_steps);
  // The game's value is the first key after "step" (λ₂ for the MAS game, the
  // price for a market), and "follower_value" its value once the assessed
  // follower has acted.
  std::string value = "value";
  for (auto it = step.begin(); it != step.end(); ++it)
    if (it.key() != "step") {
      value = it.key();
      break;
    }
  text += "  " + (symbol.empty() ? value : symbol) + " " + Value(step, value.c_str());
  if (step.contains("follower_value")) text += "  follower " + Value(step, "follower_value");
  text += "  elapsed " + Clock(elapsed);
  // The run may stop earlier (a fixed point): the estimate is for the step limit.
  if (max_steps > 0 && k > 0) text += "  ETA " + Clock(elapsed / k * std::max(0, max_steps - k));
  return text;
}

void Progress::Message(LogLevel level, const std::string& text) {
  if (level > level_) return;
  if (drawn_) {
    std::fputs("\r\033[K", out_);  // clear the line; it is drawn again after the message
    std::fflush(out_);
    drawn_ = false;
  }
  std::fprintf(err_, "gig run: %s\n", text.c_str());
  std::fflush(err_);
}

void Progress::OnStep(const Json& step) {
  const int k = step.value("step", 0);
  // By reference: the moves hold their details (Json::value would copy them).
  static const Json kNoMoves = Json::array();
  const auto moves = step.find("moves");
  for (const auto& m : moves != step.end() && moves->is_array() ? *moves : kNoMoves) {
    const std::string player = m.value("player", "?");
    if (m.value("skipped", false)) {
      Message(LogLevel::kDebug, "step " + std::to_string(k) + ": " + player + " skipped (" + m.value("reason", "") + ")");
      continue;
    }
    const std::string status = m.value("status", "");
    if (status == "optimal" || status == "reduced-accuracy") {
      char buf[160];
      // A player that is a game has no value of its own (null).
      const double value = m.contains("value") && m["value"].is_number() ? m["value"].get<double>() : NAN;
      std::snprintf(buf, sizeof buf, "step %d: %s updated (%s, value %.5g, %d iterations, %.3f s, move %.3g)", k,
                    player.c_str(), status.c_str(), value, m.value("iterations", 0),
                    m.value("seconds", 0.0), m.value("move_size", 0.0));
      Message(LogLevel::kInfo, buf);
    } else {
      Message(LogLevel::kWarning, "warning: step " + std::to_string(k) + ": " + player + "'s solve failed (" + status +
                                      ", code " + std::to_string(m.value("solver_code", 0)) + ": " +
                                      m.value("solver_message", "") + "); it stays");
    }
  }
  Message(LogLevel::kDebug, "step " + std::to_string(k) + ": follower value " +
                                Value(step, "follower_value"));
  if (!line_) return;
  std::fprintf(out_, "\r\033[K%s", Line(step, max_steps_, Elapsed(), symbol_).c_str());
  std::fflush(out_);
  drawn_ = true;
}

void Progress::Finish() {
  if (!drawn_) return;
  std::fputs("\r\033[K", out_);
  std::fflush(out_);
  drawn_ = false;
}

}  // namespace gig::app
