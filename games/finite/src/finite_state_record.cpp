// A recorded step of the finite game as a state again (gig::StateFromRecord):
// what `gig verify` certifies a finite run at.
#include <cmath>

#include "gig/error.h"
#include "gig/finite/finite_game.h"

namespace gig::finite {

std::unique_ptr<State> FiniteGame::RestoreState(const Json& record, const std::string& path) const {
  const std::string where = path + ".profile";
  if (!record.is_object() || !record.contains("profile") || !record["profile"].is_object())
    throw ConfigError(where, "expected each player's mixed strategy, {player: {action: probability}}");
  const Json& given = record["profile"];
  if (given.size() != named_.players.size())
    throw ConfigError(where, "expected exactly the game's players (" + named_.PlayerList() + ")");
  MixedProfile profile;
  for (std::size_t p = 0; p < named_.players.size(); ++p) {
    const std::string at = where + "." + named_.players[p];
    if (!given.contains(named_.players[p]) || !given[named_.players[p]].is_object())
      throw ConfigError(at, "expected {action: probability} for every action");
    const Json& s = given[named_.players[p]];
    const std::vector<std::string>& actions = named_.actions[p];
    if (s.size() != actions.size())
      throw ConfigError(at, "expected exactly its " + std::to_string(actions.size()) + " actions");
    Eigen::VectorXd x(static_cast<Eigen::Index>(actions.size()));
    for (std::size_t a = 0; a < actions.size(); ++a) {
      if (!s.contains(actions[a]) || !s[actions[a]].is_number())
        throw ConfigError(at + "." + actions[a], "expected a probability");
      x[static_cast<Eigen::Index>(a)] = s[actions[a]].get<double>();
    }
    if (!x.allFinite() || x.minCoeff() < -1e-9 || std::abs(x.sum() - 1.0) > 1e-9)
      throw ConfigError(at, "expected probabilities ≥ 0 summing to 1");
    profile.push_back(x.cwiseMax(0.0) / x.cwiseMax(0.0).sum());
  }
  return std::make_unique<FiniteState>(std::move(profile));
}

}  // namespace gig::finite
