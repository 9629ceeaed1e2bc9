// The recursive part of composition (engine.cpp): a game node's players,
// each a plugin's player (anticipating a follower plugin, a follower that is
// a game, or nothing) or a game node itself, to any depth. Validated whole
// first (ValidateGame), then built (TreeBuilder), then checked.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gig/concept.h"
#include "gig/config.h"
#include "gig/game_node.h"
#include "gig/registry.h"
#include "gig/slot.h"

namespace gig::compose {

// Deeper trees are refused: a config is untrusted, and recursion needs a bound.
inline constexpr int kMaxDepth = 16;

struct GameSlots;

// One validated entry of a game's `players`.
struct PlayerSlots {
  std::string path;     // e.g. "game.players[0]"
  SlotSection player;   // the player plugin's section, or (a game) the node's own
  std::shared_ptr<GameSlots> game;           // the entry is a game node
  std::optional<SlotSection> subgame;        // anticipates: {concept: ...}
  std::optional<SlotSection> follower;       // ... its follower plugin
  std::shared_ptr<GameSlots> follower_game;  // ... or its follower that is a game
  std::optional<SlotSection> solver;         // its own `solver:`
  // Filled while building: the solver it solves with, and that solver's slot.
  std::shared_ptr<Solver> effective_solver;
  const SlotSection* effective_solver_slot = nullptr;
};

struct GameSlots {
  std::string path;      // "game", or e.g. "game.players[0].anticipates.follower"
  SlotSection dynamics;  // normalized: every child's normalized section in place
  std::vector<PlayerSlots> players;
  std::optional<SlotSection> solver;  // its own `solver:` (nested nodes only)
};

// `node` at `path` as a game node ({concept: <dynamics>, ..., players: [...]}).
// `top`: the document's `game` (its solver is the document's `solver`).
GameSlots ValidateGame(const Registry& registry, const YAML::Node& node, const std::string& path,
                       const SourceInfo& src, bool top, int depth = 1);

// Builds validated slots into nodes, recording every plugin used (in tree
// order) and the first follower plugin any player anticipates.
class TreeBuilder {
 public:
  TreeBuilder(const Registry& registry, const SourceInfo& src, std::shared_ptr<Game> game,
              Json& plugins)
      : registry_(registry), src_(src), game_(std::move(game)), plugins_(plugins) {}

  // The players of a game whose players solve with `solver` (made from `slot`).
  std::vector<PlayerNode> BuildPlayers(std::vector<PlayerSlots>& slots,
                                       const std::shared_ptr<Solver>& solver,
                                       const SlotSection& slot);
  std::shared_ptr<Follower> first_follower() const { return first_follower_; }

 private:
  PlayerNode BuildPlayer(PlayerSlots& slots, const std::shared_ptr<Solver>& solver,
                         const SlotSection& slot);
  std::shared_ptr<GameNode> BuildGame(GameSlots& slots, const std::shared_ptr<Solver>& solver,
                                      const SlotSection& slot);
  void Record(const PluginSpec& spec);

  const Registry& registry_;
  const SourceInfo& src_;
  std::shared_ptr<Game> game_;
  Json& plugins_;
  std::shared_ptr<Follower> first_follower_;
};

// Calls `visit` for every plugin's player of the tree (game nodes' players
// included, game nodes themselves not), depth first, in config order.
void ForEachLeaf(std::vector<PlayerNode>& players, std::vector<PlayerSlots>& slots,
                 const std::function<void(PlayerNode&, PlayerSlots&)>& visit);

// What each player's best response needs against its solver and against
// what its subgame concept and follower (or follower game) offer.
void CheckFits(std::vector<PlayerNode>& players, std::vector<PlayerSlots>& slots);

// No part of the state may have two players anywhere in the tree; the
// notes on players that declare nothing and on what nobody controls.
std::vector<std::string> CheckControl(const Game& game, std::vector<PlayerNode>& players,
                                      std::vector<PlayerSlots>& slots, const SourceInfo& src);

}  // namespace gig::compose
