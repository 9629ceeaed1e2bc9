// The failure patterns of m items that each fail independently with
// probability p: all 2^m of them with their probabilities (enumeration), or
// N independent draws (Monte Carlo). Each pattern is valued once by the
// caller's function (λ₂ of what remains); a pattern drawn again is not
// valued again.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace gig::mas {

struct FailurePattern {
  std::vector<int> failed;  // the items that fail, ascending
  double weight = 0.0;      // its probability (enumeration); 1 per draw (Monte Carlo)
  double value = 0.0;       // the caller's value of it
};

using PatternValue = std::function<double(const std::vector<int>& failed)>;

struct FailurePatterns {
  std::vector<FailurePattern> patterns;
  long evaluations = 0;  // calls of the value function
};

// Every pattern of probability > 0 (p^k (1−p)^(m−k) for k failures, 0 skipped
// before it is valued), in binary order: pattern b fails items[i] when bit i
// of b is set. At most 62 items.
FailurePatterns EveryPattern(const std::vector<int>& items, double p, const PatternValue& value);

// `samples` draws from gig::SeededEngine(seed): in each, item after item
// fails when UniformUnit < p. The same seed gives the same draws on every
// machine (gig/seeded_random.h).
FailurePatterns SampledPatterns(const std::vector<int>& items, double p, int samples,
                                std::uint64_t seed, const PatternValue& value);

}  // namespace gig::mas
