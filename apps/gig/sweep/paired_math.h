// The statistics of paired differences d_i = a_i − b_i, free of any sweep:
// the median, the Wilcoxon signed-rank test and a bootstrap interval of the
// median. docs/config.md ("Paired comparisons") states each method.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gig::sweep {

// The median (the mean of the two middle values for an even count). `xs` non-empty.
double Median(std::vector<double> xs);

// The exact distribution is enumerated up to this many non-zero differences.
inline constexpr std::size_t kWilcoxonExactMax = 25;

struct WilcoxonResult {
  std::size_t n = 0;        // non-zero differences (zeros are dropped, as Wilcoxon does)
  double w_plus = 0;        // the sum of the (mid-)ranks of |d| over the positive differences
  std::optional<double> p;  // two-sided; none when every difference is zero
  std::string method;       // "exact", "exact (mid-ranks)", "normal approximation ...", "none ..."
};

// Two-sided Wilcoxon signed-rank test of d's median being 0. n ≤ 25: the
// exact distribution of W+ over the 2^n sign assignments of the (mid-)ranks,
// p = min(1, 2·min(P(W+ ≤ w), P(W+ ≥ w))). n > 25: the normal approximation
// with the tie correction of the variance and a continuity correction of ½.
WilcoxonResult WilcoxonSignedRank(const std::vector<double>& d);

// The percentile bootstrap 95 % interval of the median of `d` (non-empty):
// `resamples` resamples of size n drawn with replacement by mt19937_64
// seeded with `seed` (index ⌊n·u⌋, u = (x >> 11)·2⁻⁵³ of each draw x), the
// median of each, and the order statistics of rank ⌈0.025·B⌉ and ⌈0.975·B⌉
// of those B medians.
struct Interval {
  double low = 0, high = 0;
};
Interval BootstrapMedianInterval(const std::vector<double>& d, int resamples, std::uint64_t seed);

}  // namespace gig::sweep
