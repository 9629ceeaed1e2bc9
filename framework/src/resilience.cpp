#include "gig/resilience.h"

#include <algorithm>
#include <cmath>

namespace gig {

Resilience MeasureResilience(const std::vector<double>& values, const EventWindow& window) {
  Resilience r;
  const int last = static_cast<int>(values.size()) - 1;
  const int before_step = window.start - 1;
  if (before_step < 0 || before_step > last) return r;
  const double before = values[before_step];
  r.before = before;
  const int last_active = window.end < 0 ? last : std::min(window.end, last);
  for (int s = window.start; s <= last_active; ++s) {
    r.minimum = r.minimum ? std::min(*r.minimum, values[s]) : values[s];
    r.deficit += std::max(0.0, before - values[s]);
  }
  // Within 5 % of a negative or zero value means not below it.
  const double threshold = before > 0.0 ? kRecoveryFraction * before : before;
  const int from = window.end < 0 ? window.start : window.end + 1;
  for (int s = from; s <= last; ++s)
    if (values[s] >= threshold) {
      r.steps_to_recover = s - window.start;
      break;
    }
  return r;
}

}  // namespace gig
