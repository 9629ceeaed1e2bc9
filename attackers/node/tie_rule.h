// The tie rule every search here shares with attackers/jamming/cut_search.h:
// among the sets whose λ₂ is within 1e-12 relative (to max(1, |λ₂*|)) of the
// least λ₂* found, the lexicographically first wins, whatever the search
// order. A set is compared as its ascending list of item keys (search.h says
// which keys: robot indices, or link indices then robots after every link).
#pragma once

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "cut_search.h"
#include "gig/error.h"

namespace gig::mas {

class TieKeeper {
 public:
  void Offer(const std::vector<int>& keys, double value) {
    if (value < best_) {
      best_ = value;
      std::erase_if(near_, [&](const auto& e) { return !WithinTieTolerance(e.second, best_); });
    }
    if (WithinTieTolerance(value, best_)) near_.emplace_back(keys, value);
  }
  double best() const { return best_; }
  // The value below which a set could still win or tie (plus a safety margin).
  double Threshold(double margin) const {
    return best_ + 1e-12 * std::max(1.0, std::abs(best_)) + margin;
  }
  // The winner: keys and value; throws when nothing finite was offered.
  const std::pair<std::vector<int>, double>& Winner(const char* who) const {
    if (near_.empty())
      throw Error(std::string(who) +
                  ": λ₂ is not a number after every attack (the link weights are not finite)");
    return *std::min_element(near_.begin(), near_.end(),
                             [](const auto& x, const auto& y) { return x.first < y.first; });
  }

 private:
  double best_ = std::numeric_limits<double>::infinity();
  std::vector<std::pair<std::vector<int>, double>> near_;
};

}  // namespace gig::mas
