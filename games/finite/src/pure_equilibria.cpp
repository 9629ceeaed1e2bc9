#include "gig/finite/pure_equilibria.h"

#include <algorithm>
#include <set>
#include <string>

#include "gig/error.h"
#include "gig/finite/best_reply.h"

namespace gig::finite {

const char* ToString(EquilibriumRule rule) {
  return rule == EquilibriumRule::kPessimistic ? "pessimistic" : "optimistic";
}

MixedProfile WithPureActions(const MixedProfile& profile, const std::vector<int>& among,
                             const std::vector<int>& actions) {
  MixedProfile p = profile;
  for (std::size_t i = 0; i < among.size(); ++i)
    p.at(among[i]) = Eigen::VectorXd::Unit(p.at(among[i]).size(), actions.at(i));
  return p;
}

bool IsPureEquilibriumAmong(const NormalFormGame& game, const MixedProfile& profile,
                            const std::vector<int>& among, const std::vector<int>& actions) {
  const MixedProfile at = WithPureActions(profile, among, actions);
  for (std::size_t i = 0; i < among.size(); ++i) {
    const Eigen::VectorXd values = ActionValues(game, at, among[i]);
    if (values.maxCoeff() > values[actions[i]] + kTieTolerance * PayoffRange(game, among[i]))
      return false;
  }
  return true;
}

std::vector<std::vector<int>> PureEquilibriaAmong(const NormalFormGame& game,
                                                  const MixedProfile& profile,
                                                  const std::vector<int>& among) {
  if (among.empty()) throw Error("pure equilibria: no players to play among");
  std::set<int> seen;
  std::size_t count = 1;
  for (int p : among) {
    if (p < 0 || p >= game.num_players() || !seen.insert(p).second)
      throw Error("pure equilibria: player " + std::to_string(p) +
                  " is not a player of the game, or is named twice");
    count *= static_cast<std::size_t>(game.num_actions(p));
    if (count > kMaxPureProfilesAmong)
      throw Error("pure equilibria: more than " + std::to_string(kMaxPureProfilesAmong) +
                  " pure profiles to enumerate");
  }
  ValidateMixedProfile(game, profile);
  std::vector<std::vector<int>> found;
  std::vector<int> actions(among.size(), 0);
  for (std::size_t k = 0; k < count; ++k) {
    if (IsPureEquilibriumAmong(game, profile, among, actions)) found.push_back(actions);
    for (int i = static_cast<int>(among.size()) - 1; i >= 0; --i) {  // odometer, last fastest
      if (++actions[i] < game.num_actions(among[i])) break;
      actions[i] = 0;
    }
  }
  return found;
}

std::optional<SelectedEquilibrium> SelectPureEquilibrium(const NormalFormGame& game,
                                                         const MixedProfile& profile,
                                                         const std::vector<int>& among, int favour,
                                                         EquilibriumRule rule) {
  const std::vector<std::vector<int>> found = PureEquilibriaAmong(game, profile, among);
  if (found.empty()) return std::nullopt;
  SelectedEquilibrium s;
  s.equilibria = found.size();
  if (favour < 0) {
    s.actions = found.front();
    return s;
  }
  if (favour >= game.num_players())
    throw Error("pure equilibria: no favoured player " + std::to_string(favour));
  // favour's value at each; the sign makes "best" the largest under both rules.
  const double sign = rule == EquilibriumRule::kPessimistic ? -1.0 : 1.0;
  std::vector<double> score;
  for (const std::vector<int>& e : found)
    score.push_back(sign * ExpectedPayoffs(game, WithPureActions(profile, among, e))[favour]);
  const double best = *std::max_element(score.begin(), score.end());
  const double tie = kTieTolerance * PayoffRange(game, favour);
  for (std::size_t k = 0; k < found.size(); ++k)
    if (score[k] >= best - tie) {
      s.actions = found[k];
      s.favoured_value = sign * score[k];
      break;
    }
  return s;
}

}  // namespace gig::finite
