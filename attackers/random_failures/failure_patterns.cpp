#include "failure_patterns.h"

#include <bitset>
#include <cmath>
#include <map>

#include "gig/error.h"
#include "gig/seeded_random.h"

namespace gig::mas {

FailurePatterns EveryPattern(const std::vector<int>& items, double p, const PatternValue& value) {
  const std::size_t m = items.size();
  if (m > 62) throw Error("EveryPattern: more than 62 items");
  FailurePatterns out;
  const std::uint64_t count = std::uint64_t{1} << m;
  for (std::uint64_t b = 0; b < count; ++b) {
    const int k = static_cast<int>(std::bitset<64>(b).count());
    const double weight = std::pow(p, k) * std::pow(1.0 - p, static_cast<int>(m) - k);
    if (!(weight > 0.0)) continue;
    FailurePattern pattern;
    for (std::size_t i = 0; i < m; ++i)
      if (b >> i & 1U) pattern.failed.push_back(items[i]);
    pattern.weight = weight;
    pattern.value = value(pattern.failed);
    ++out.evaluations;
    out.patterns.push_back(std::move(pattern));
  }
  return out;
}

FailurePatterns SampledPatterns(const std::vector<int>& items, double p, int samples,
                                std::uint64_t seed, const PatternValue& value) {
  FailurePatterns out;
  SeededEngine engine(seed);
  std::map<std::vector<int>, double> seen;
  out.patterns.reserve(static_cast<std::size_t>(samples));
  for (int s = 0; s < samples; ++s) {
    FailurePattern pattern;
    for (int item : items)
      if (UniformUnit(engine) < p) pattern.failed.push_back(item);
    auto it = seen.find(pattern.failed);
    if (it == seen.end()) {
      it = seen.emplace(pattern.failed, value(pattern.failed)).first;
      ++out.evaluations;
    }
    pattern.value = it->second;
    pattern.weight = 1.0;
    out.patterns.push_back(std::move(pattern));
  }
  return out;
}

}  // namespace gig::mas
