#include "gig/finite/game_generators.h"

#include <cmath>
#include <string>
#include <utility>

#include "gig/error.h"
#include "gig/finite/seeded_random.h"

namespace gig::finite {
namespace {

void CheckIntegerRange(std::int64_t lo, std::int64_t hi) {
  // Payoffs are doubles: keep them exact.
  constexpr std::int64_t kExact = std::int64_t{1} << 53;
  if (lo > hi || lo < -kExact || hi > kExact)
    throw Error("random game: payoff range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                "] is empty or not exact in a double");
}

}  // namespace

NormalFormGame RandomIntegerGame(const std::vector<int>& action_counts, std::int64_t lo,
                                 std::int64_t hi, std::uint64_t seed) {
  CheckIntegerRange(lo, hi);
  const std::size_t profiles = CountProfiles(action_counts);
  SeededEngine engine(seed);
  std::vector<std::vector<double>> tables(action_counts.size(), std::vector<double>(profiles));
  for (auto& table : tables)
    for (double& u : table) u = static_cast<double>(UniformInt(engine, lo, hi));
  return NormalFormGame(action_counts, std::move(tables));
}

NormalFormGame RandomRealGame(const std::vector<int>& action_counts, double lo, double hi,
                              std::uint64_t seed) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    throw Error("random game: payoff range must be finite with lo < hi");
  const std::size_t profiles = CountProfiles(action_counts);
  SeededEngine engine(seed);
  std::vector<std::vector<double>> tables(action_counts.size(), std::vector<double>(profiles));
  for (auto& table : tables)
    for (double& u : table) u = UniformReal(engine, lo, hi);
  return NormalFormGame(action_counts, std::move(tables));
}

NormalFormGame RandomZeroSumGame(const std::vector<int>& action_counts, std::int64_t lo,
                                 std::int64_t hi, std::uint64_t seed) {
  CheckIntegerRange(lo, hi);
  const std::size_t profiles = CountProfiles(action_counts);
  SeededEngine engine(seed);
  const std::size_t n = action_counts.size();
  std::vector<std::vector<double>> tables(n, std::vector<double>(profiles, 0.0));
  for (std::size_t p = 0; p + 1 < n; ++p)
    for (std::size_t k = 0; k < profiles; ++k) {
      tables[p][k] = static_cast<double>(UniformInt(engine, lo, hi));
      tables[n - 1][k] -= tables[p][k];
    }
  return NormalFormGame(action_counts, std::move(tables));
}

NormalFormGame RandomCoordinationGame(int num_players, int num_actions, std::int64_t lo,
                                      std::int64_t hi, std::uint64_t seed) {
  CheckIntegerRange(lo, hi);
  if (lo < 1) throw Error("coordination game: the rewards must be ≥ 1");
  if (num_players < 1) throw Error("coordination game: at least one player is needed");
  const std::vector<int> counts(num_players, num_actions);
  const std::size_t profiles = CountProfiles(counts);
  SeededEngine engine(seed);
  std::vector<double> reward(num_actions);
  for (double& w : reward) w = static_cast<double>(UniformInt(engine, lo, hi));
  std::vector<std::vector<double>> tables(num_players, std::vector<double>(profiles, 0.0));
  // Profile (a, a, ..., a) has flat index a·(1 + k + k² + ... + k^{N−1}).
  std::size_t stride = 0;
  for (int p = 0; p < num_players; ++p) stride = stride * num_actions + 1;
  for (int a = 0; a < num_actions; ++a)
    for (auto& table : tables) table[a * stride] = reward[a];
  return NormalFormGame(counts, std::move(tables));
}

}  // namespace gig::finite
