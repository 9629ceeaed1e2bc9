// Resilience figures of one event, from the game's value per recorded step:
//   before:           the value at step start − 1 (the last step the event
//                     had not touched);
//   minimum:          the least value over the event's steps start … end
//                     (… the last recorded step when for good or cut short);
//   steps_to_recover: s − start for the first step s after the event's last
//                     step (for an event for good: from its start on) whose
//                     value is back within 5 % of `before` (≥ 0.95 · before);
//                     empty if no recorded step is;
//   deficit:          Σ max(0, before − value(s)) over the event's steps.
#pragma once

#include <optional>
#include <vector>

#include "gig/event.h"

namespace gig {

struct Resilience {
  std::optional<double> before;
  std::optional<double> minimum;
  std::optional<int> steps_to_recover;
  double deficit = 0.0;
};

inline constexpr double kRecoveryFraction = 0.95;

// values[s] is the value recorded at step s (s = 0, 1, …, last recorded).
Resilience MeasureResilience(const std::vector<double>& values, const EventWindow& window);

}  // namespace gig
