#include "compose_tree.h"

#include <map>
#include <utility>

#include "gig/error.h"
#include "gig/follower_check.h"
#include "gig/subgame_decision.h"

namespace gig::compose {

namespace {

Schema PlayerKeys() {
  Schema s;
  s.String("name", "the player's name, as recorded").Required().AsName();
  s.Int("period", "the player updates at steps that are multiples of this").Default(1).Min(1);
  s.Any("anticipates",
        "none, or {concept: stackelberg, follower: {plugin: <follower>, ...}}; the follower may "
        "be a game: {concept: nash, players: [...]}")
      .Default("none");
  s.Any("solver", "this player's own solver: {plugin: <solver>, ...}; absent: its game's");
  return s;
}

// A player slot that holds a game node: a game among players acting as one
// player of the game above.
Schema GamePlayerKeys() {
  Schema s;
  s.String("name", "the game's name as a player of the game above, as recorded")
      .Required()
      .AsName();
  s.Int("period", "it plays at steps that are multiples of this").Default(1).Min(1);
  s.Any("players", "the players of this game").Required();
  s.Any("solver", "the solver of this game's players: {plugin: <solver>, ...}; absent: inherited");
  return s;
}

Schema AnticipationKeys() {
  Schema s;
  s.Any("follower",
        "the follower anticipated: {plugin: <follower>, ...}, or a game: {concept: nash, "
        "players: [...]}")
      .Required();
  return s;
}

Schema GameKeys(bool top) {
  Schema s;
  s.Any("players", top ? "the players of the top game" : "the players of this game").Required();
  if (!top)
    s.Any("solver",
          "the solver of this game's players: {plugin: <solver>, ...}; absent: inherited");
  return s;
}

bool IsGameNode(const YAML::Node& node) { return node.IsMap() && node["concept"]; }

std::optional<SlotSection> OwnSolver(const Registry& registry, SlotSection& section,
                                     const std::string& path, const SourceInfo& src) {
  const YAML::Node given = section.normalized["solver"];
  if (!given || given.IsNull()) return std::nullopt;
  SlotSection solver =
      ValidateSlot(registry, kind::kSolver, given, JoinPath(path, "solver"), src);
  section.normalized["solver"] = solver.normalized;
  return solver;
}

void CheckDepth(int depth, const std::string& path, const YAML::Node& node, const SourceInfo& src) {
  if (depth > kMaxDepth)
    throw ConfigError(path,
                      "games are nested more than " + std::to_string(kMaxDepth) + " levels deep",
                      LineOf(node), src.file);
}

PlayerSlots ValidatePlayer(const Registry& registry, const YAML::Node& node, const std::string& path,
                           const SourceInfo& src, int depth);

// The players (and own solver) of a validated game node.
void ValidateBody(const Registry& registry, GameSlots& g, const SourceInfo& src, int depth) {
  const std::string players_path = JoinPath(g.path, "players");
  const YAML::Node players = g.dynamics.normalized["players"];
  if (!players.IsSequence() || players.size() == 0)
    throw ConfigError(players_path, "expected a non-empty list of players", LineOf(players),
                      src.file);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < players.size(); ++i) {
    PlayerSlots ps = ValidatePlayer(registry, players[i],
                                    JoinPath(players_path, static_cast<int>(i)), src, depth);
    const std::string name = ps.player.params.GetString("name");
    for (const auto& other : names)
      if (other == name) throw ps.player.params.Error("name", "two players are named '" + name + "'");
    names.push_back(name);
    g.dynamics.normalized["players"][i] = ps.player.normalized;
    g.players.push_back(std::move(ps));
  }
}

PlayerSlots ValidatePlayer(const Registry& registry, const YAML::Node& node, const std::string& path,
                           const SourceInfo& src, int depth) {
  PlayerSlots ps;
  ps.path = path;
  if (IsGameNode(node)) {
    if (node["plugin"])
      throw ConfigError(path,
                        "a player is either a plugin ({name, plugin: ...}) or a game ({name, "
                        "concept: nash, players: [...]}), not both",
                        LineOf(node), src.file);
    CheckDepth(depth + 1, path, node, src);
    const Schema keys = GamePlayerKeys();
    ps.player = ValidateSlot(registry, kind::kConcept, node, path, src, "concept", &keys);
    ps.game = std::make_shared<GameSlots>();
    ps.game->path = path;
    ps.game->dynamics = ps.player;
    ps.game->solver = OwnSolver(registry, ps.game->dynamics, path, src);
    ValidateBody(registry, *ps.game, src, depth + 1);
    ps.player.normalized = ps.game->dynamics.normalized;
    return ps;
  }
  const Schema player_keys = PlayerKeys();
  ps.player = ValidateSlot(registry, kind::kPlayer, node, path, src, "plugin", &player_keys);
  ps.solver = OwnSolver(registry, ps.player, path, src);
  const YAML::Node ant = ps.player.normalized["anticipates"];
  if (ant.IsScalar() && ant.Scalar() == "none") return ps;
  const std::string apath = JoinPath(path, "anticipates");
  if (!ant.IsMap())
    throw ConfigError(apath, "expected none or a map {concept: stackelberg, follower: {...}}",
                      LineOf(ant), src.file);
  const Schema anticipation_keys = AnticipationKeys();
  ps.subgame = ValidateSlot(registry, kind::kConcept, ant, apath, src, "concept", &anticipation_keys);
  const std::string fpath = JoinPath(apath, "follower");
  const YAML::Node follower = ps.subgame->normalized["follower"];
  if (IsGameNode(follower)) {
    CheckDepth(depth + 1, fpath, follower, src);
    ps.follower_game = std::make_shared<GameSlots>(
        ValidateGame(registry, follower, fpath, src, /*top=*/false, depth + 1));
    ps.subgame->normalized["follower"] = ps.follower_game->dynamics.normalized;
  } else {
    ps.follower = ValidateSlot(registry, kind::kFollower, follower, fpath, src);
    ps.subgame->normalized["follower"] = ps.follower->normalized;
  }
  ps.player.normalized["anticipates"] = ps.subgame->normalized;
  return ps;
}

// A player that anticipates nothing still needs a subgame concept: plain
// best response, i.e. the leader alone.
class Alone : public SubgameConcept {
 public:
  Response Respond(const PlayerNode& leader, const State& state, Solver& solver) override {
    return leader.player->BestResponse(state, {}, solver);
  }
};

// A player with a solver of its own: its subgame gets that solver, whatever
// solver its game's dynamics passes.
class WithOwnSolver : public SubgameConcept {
 public:
  explicit WithOwnSolver(std::shared_ptr<SubgameConcept> inner) : inner_(std::move(inner)) {}
  Response Respond(const PlayerNode& leader, const State& state, Solver& solver) override {
    return inner_->Respond(leader, state, leader.solver ? *leader.solver : solver);
  }
  std::optional<Anticipation> Uses() const override { return inner_->Uses(); }
  bool LeadsGames() const override { return inner_->LeadsGames(); }

 private:
  std::shared_ptr<SubgameConcept> inner_;
};

}  // namespace

GameSlots ValidateGame(const Registry& registry, const YAML::Node& node, const std::string& path,
                       const SourceInfo& src, bool top, int depth) {
  GameSlots g;
  g.path = path;
  const Schema keys = GameKeys(top);
  g.dynamics = ValidateSlot(registry, kind::kConcept, node, path, src, "concept", &keys);
  if (!top) g.solver = OwnSolver(registry, g.dynamics, path, src);
  ValidateBody(registry, g, src, depth);
  return g;
}

void TreeBuilder::Record(const PluginSpec& spec) {
  const PluginInfo* info = registry_.Find(spec.name);
  plugins_.push_back(Json{{"name", spec.name},
                          {"kind", spec.kind},
                          {"version", spec.version},
                          {"library", info ? info->library_path : ""}});
}

std::vector<PlayerNode> TreeBuilder::BuildPlayers(std::vector<PlayerSlots>& slots,
                                                  const std::shared_ptr<Solver>& solver,
                                                  const SlotSection& slot) {
  std::vector<PlayerNode> nodes;
  for (PlayerSlots& ps : slots) nodes.push_back(BuildPlayer(ps, solver, slot));
  return nodes;
}

std::shared_ptr<GameNode> TreeBuilder::BuildGame(GameSlots& slots,
                                                 const std::shared_ptr<Solver>& solver,
                                                 const SlotSection& slot) {
  auto g = std::make_shared<GameNode>();
  g->path = slots.path;
  g->concept_name = slots.dynamics.spec->name;
  g->dynamics = std::dynamic_pointer_cast<DynamicsConcept>(
      CreateFromSlot<PluginObject>(registry_, kind::kConcept, slots.dynamics, game_));
  if (!g->dynamics)
    throw slots.dynamics.params.Error(
        "concept", "'" + slots.dynamics.spec->name +
                       "' solves a player's subgame, not a game among players (use e.g. nash)");
  Record(*slots.dynamics.spec);
  std::shared_ptr<Solver> mine = solver;
  const SlotSection* mine_slot = &slot;
  if (slots.solver) {
    mine = CreateFromSlot<Solver>(registry_, kind::kSolver, *slots.solver, nullptr);
    Record(*slots.solver->spec);
    mine_slot = &*slots.solver;
  }
  g->solver = mine;
  g->perturbation = dynamic_cast<const StatePerturbation*>(game_.get());
  g->players = BuildPlayers(slots.players, mine, *mine_slot);
  return g;
}

PlayerNode TreeBuilder::BuildPlayer(PlayerSlots& ps, const std::shared_ptr<Solver>& solver,
                                    const SlotSection& slot) {
  const std::string name = ps.player.params.GetString("name");
  const int period = ps.player.params.GetInt("period");
  if (ps.game) {
    ps.effective_solver = solver;
    ps.effective_solver_slot = &slot;
    std::shared_ptr<GameNode> g = BuildGame(*ps.game, solver, slot);
    PlayerNode node = ComposePlayer(name, period, GameAsPlayer(g));
    node.as_game = std::move(g);
    node.subgame = std::make_shared<Alone>();
    return node;
  }
  std::shared_ptr<Solver> mine = solver;
  const SlotSection* mine_slot = &slot;
  PlayerNode node =
      ComposePlayer(name, period, CreateFromSlot<Player>(registry_, kind::kPlayer, ps.player, game_));
  Record(*ps.player.spec);
  if (ps.solver) {
    mine = CreateFromSlot<Solver>(registry_, kind::kSolver, *ps.solver, nullptr);
    Record(*ps.solver->spec);
    mine_slot = &*ps.solver;
  }
  ps.effective_solver = mine;
  ps.effective_solver_slot = mine_slot;
  if (ps.subgame) {
    node.subgame = std::dynamic_pointer_cast<SubgameConcept>(
        CreateFromSlot<PluginObject>(registry_, kind::kConcept, *ps.subgame, nullptr));
    if (!node.subgame)
      throw ps.subgame->params.Error(
          "concept", "'" + ps.subgame->spec->name +
                         "' runs a top game, not a player's subgame (use e.g. stackelberg)");
    Record(*ps.subgame->spec);
    if (ps.follower_game) {
      node.follower_game = BuildGame(*ps.follower_game, mine, *mine_slot);
    } else {
      node.follower = ComposeFollower(
          CreateFromSlot<Follower>(registry_, kind::kFollower, *ps.follower, game_),
          ps.follower->spec->name);
      Record(*ps.follower->spec);
      if (!first_follower_) first_follower_ = node.follower->follower;
    }
  } else {
    node.subgame = std::make_shared<Alone>();
  }
  if (ps.solver) {
    node.solver = mine;
    node.subgame = std::make_shared<WithOwnSolver>(std::move(node.subgame));
  }
  return node;
}

void ForEachLeaf(std::vector<PlayerNode>& players, std::vector<PlayerSlots>& slots,
                 const std::function<void(PlayerNode&, PlayerSlots&)>& visit) {
  for (std::size_t i = 0; i < players.size(); ++i) {
    if (slots[i].game) {
      ForEachLeaf(players[i].as_game->players, slots[i].game->players, visit);
      continue;
    }
    visit(players[i], slots[i]);
    if (slots[i].follower_game)
      ForEachLeaf(players[i].follower_game->players, slots[i].follower_game->players, visit);
  }
}

namespace {

// A player whose follower is a game leads it through its decisions, valued
// by its CertifiableValue; the concept must know how.
void CheckLeads(const PlayerNode& node, const PlayerSlots& ps, const std::string& who) {
  const Params& sub = ps.subgame->params;
  if (!node.subgame->LeadsGames())
    throw sub.Error("concept", "'" + ps.subgame->spec->name +
                                   "' cannot lead a follower that is a game (use stackelberg)");
  const bool given = sub.Has("response");
  const std::string response =
      given ? sub.GetString("response") : (node.finite_decisions ? "enumerate" : "local");
  const std::string key = given ? "response" : "follower";
  if (response == "enumerate" && !node.finite_decisions)
    throw sub.Error(key, who + " leads a game but lists no decisions to enumerate "
                               "(gig::FiniteDecisions)" +
                               std::string(node.continuous_decisions ? "; use response: local" : ""));
  if (response == "local" && !node.continuous_decisions)
    throw sub.Error(key, who + " leads a game but has no continuous decision to search "
                               "(gig::ContinuousDecisions)" +
                               std::string(node.finite_decisions ? "; use response: enumerate" : ""));
  if (response == "plugin") {
    const auto* own = dynamic_cast<const SubgameDecision*>(node.player.get());
    if (!own)
      throw sub.Error("response", who + " leads a game but computes no decision of its own "
                                        "(gig::SubgameDecision); use response: enumerate or local");
    if (const std::string why = own->Refuses(*node.follower_game); !why.empty())
      throw sub.Error("follower", who + " cannot lead the game at " + node.follower_game->path +
                                      ": " + why);
  }
  if (!node.certifiable)
    throw sub.Error("follower", who + " leads a game but offers no value of a state to compare "
                                      "its decisions by (gig::CertifiableValue)");
  if (sub.Has("selection") && sub.GetString("selection") != "dynamics" &&
      !node.follower_game->perturbation)
    throw sub.Error("selection", "selection: " + sub.GetString("selection") +
                                     " plays the game from perturbed states, and this game offers "
                                     "no perturbation of a state (gig::StatePerturbation)");
}

}  // namespace

void CheckFits(std::vector<PlayerNode>& players, std::vector<PlayerSlots>& slots) {
  ForEachLeaf(players, slots, [](PlayerNode& node, PlayerSlots& ps) {
    const std::string who = "player '" + node.name + "' (" + ps.player.spec->name + ", " + ps.path + ")";
    const Solver& solver = *ps.effective_solver;
    const SlotSection& solver_slot = *ps.effective_solver_slot;
    const ProgramClass program = node.properties.program;
    if (solver.Family() != program)
      throw solver_slot.params.Error(
          "plugin", "'" + solver_slot.spec->name + "' is a " + FamilyName(solver.Family()) +
                        " solver; " + who + " solves " + ToString(program) +
                        " programs for its best responses: choose a " + FamilyName(program) +
                        " solver (gig plugins lists them by family)");
    if (ps.follower_game) return CheckLeads(node, ps, who);
    if (!node.follower || !ps.subgame) return;
    if (const auto* check = dynamic_cast<const FollowerCheck*>(node.player.get()))
      if (const std::optional<std::string> why = check->CannotAnticipate(node.follower->properties))
        throw ps.follower->params.Error("plugin", who + " cannot anticipate the follower '" +
                                                      ps.follower->spec->name + "': " + *why);
    const std::optional<Anticipation> used = node.subgame->Uses();
    if (!used) return;
    const Params& sub = ps.subgame->params;
    if (sub.Has("response"))
      throw sub.Error("response", "response applies to a leader whose follower is a game; " +
                                      who + " anticipates the follower '" +
                                      ps.follower->spec->name + "' (use anticipation)");
    const std::string key = sub.Has("anticipation") ? "anticipation" : "concept";
    const std::string follower = "the follower '" + ps.follower->spec->name + "'";
    const auto fits = [&](Anticipation a) {
      return node.properties.Understands(a) && node.follower->Offers(a);
    };
    if (fits(*used)) return;
    std::string message = !node.properties.Understands(*used)
                              ? who + " cannot anticipate a follower through " + ToString(*used)
                              : follower + " cannot be anticipated through " + ToString(*used);
    for (Anticipation other : {Anticipation::kActionSet, Anticipation::kReaction})
      if (other != *used && fits(other)) message += "; use " + std::string(ToString(other));
    throw sub.Error(key, message);
  });
}

std::vector<std::string> CheckControl(const Game& game, std::vector<PlayerNode>& players,
                                      std::vector<PlayerSlots>& slots, const SourceInfo& src) {
  std::vector<std::pair<PlayerNode*, PlayerSlots*>> leaves;
  ForEachLeaf(players, slots, [&](PlayerNode& n, PlayerSlots& s) { leaves.emplace_back(&n, &s); });
  std::map<std::string, std::size_t> owner;
  std::vector<std::string> controlled;
  const auto path_of = [&](std::size_t k) {
    const YAML::Node node = leaves[k].second->player.normalized;
    return node["controls"] ? leaves[k].second->path + ".controls" : leaves[k].second->path;
  };
  const auto line_of = [&](std::size_t k) {
    const YAML::Node node = leaves[k].second->player.normalized;
    return LineOf(node["controls"] ? node["controls"] : node);
  };
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    const PlayerNode& p = *leaves[i].first;
    if (!p.control) continue;
    for (const std::string& part : p.control->Controls()) {
      auto [it, fresh] = owner.emplace(part, i);
      if (fresh) {
        controlled.push_back(part);
        continue;
      }
      const std::size_t first = it->second;
      std::string where = path_of(first);
      if (line_of(first) > 0) where += ", line " + std::to_string(line_of(first));
      throw ConfigError(path_of(i),
                        "'" + part + "' is controlled by two players, '" +
                            leaves[first].first->name + "' (" + where + ") and '" + p.name +
                            "': each " + game.Language().part +
                            " (part of the state) must have at most one player",
                        line_of(i), src.file);
    }
  }
  std::vector<std::string> notes;
  for (const auto& [p, s] : leaves)
    if (const auto* own = dynamic_cast<const PlayerNotes*>(p->player.get()))
      for (const std::string& note : own->Notes()) notes.push_back("player '" + p->name + "': " + note);
  for (const auto& [p, s] : leaves)
    if (!p->control)
      notes.push_back("player '" + p->name +
                      "' does not declare which parts of the state it controls "
                      "(gig::StateControl): no check that it shares none with another player");
  if (const auto* game_notes = dynamic_cast<const ControlNotes*>(&game)) {
    const std::vector<std::string> more = game_notes->UncontrolledNotes(controlled);
    notes.insert(notes.end(), more.begin(), more.end());
  }
  return notes;
}

}  // namespace gig::compose
