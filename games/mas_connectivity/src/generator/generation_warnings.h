// What a generated network does to its players that the run would only show
// step by step, said once by `gig generate` (and `gig sweep`) as warnings:
//   frozen      a `paper` player whose fixed robots span 3-D has no move
//               (the EDM constraint's reduced move space is empty: the
//               operator's own ReduceEdm gives p = 0, docs/model.md §3);
//   degenerate  the anticipated attacker can disconnect the network (a cut
//               of ≤ ψ of its links), so every robust λ₂ is 0 whatever the
//               robots do and mas-operator marks every solve degenerate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "link_rule.h"

namespace gig::mas::gen {

// A note that is a warning starts with this; `gig generate` and `gig sweep`
// say it as a warning.
inline constexpr const char* kWarningPrefix = "warning: ";

// True when a player moving `controlled` (robot indices) of `points` has no
// move under formulation paper.
bool FrozenUnderPaper(const std::vector<Point>& points, const std::vector<int>& controlled);

// A set of at most `budget` links with cuttable[k] whose removal disconnects
// the network, found by unit-capacity augmenting paths (a global minimum cut,
// non-cuttable links uncuttable); nullopt when there is none, or when the
// search would cost more than `max_work` (robots × links × budget).
std::optional<std::vector<int>> DisconnectingCut(int num_points, const std::vector<Pair>& links,
                                                 const std::vector<bool>& cuttable, int budget,
                                                 double max_work = 3e8);

}  // namespace gig::mas::gen
