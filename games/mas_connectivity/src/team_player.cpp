// MasGame's TeamComposition: the one operator of `gig designs`' team variant.
#include <algorithm>

#include "gig/error.h"
#include "gig/mas/mas_game.h"

namespace gig::mas {

Json MasGame::TeamPlayer(const std::vector<Json>& players) const {
  if (players.empty()) throw ConfigError("game.players", "there is no player to make a team of");
  const Json& first = players.front();
  Json team = first;
  team["name"] = "team";
  team["controls"] = Json::array();
  for (std::size_t i = 0; i < players.size(); ++i) {
    const Json& player = players[i];
    const std::string path = "game.players[" + std::to_string(i) + "]";
    // One program for all robots: the keys that shape it must be the same.
    for (const auto& [key, value] : player.items()) {
      if (key == "name" || key == "controls" || key == "period") continue;
      if (!first.contains(key) || first[key] != value)
        throw ConfigError(path + "." + key,
                          "differs from " + first.value("name", std::string("the first player")) +
                              "'s; a team player has one " + key);
    }
    for (const auto& [key, value] : first.items())
      if (!player.contains(key)) throw ConfigError(path + "." + key, "missing; the first player has it");
    for (const Json& part : player["controls"]) team["controls"].push_back(part);
    // It moves whenever any of its members would (the shortest period).
    team["period"] = std::min(team["period"].get<int>(), player["period"].get<int>());
  }
  return team;
}

}  // namespace gig::mas
