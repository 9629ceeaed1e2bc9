#include "gig/engine.h"

#include <optional>

#include "gig/error.h"
#include "gig/slot.h"

namespace gig {

namespace {

Schema PlayerKeys() {
  Schema s;
  s.String("name", "the player's name, as recorded").Required();
  s.Int("period", "the player updates at steps that are multiples of this").Default(1).Min(1);
  s.Any("anticipates", "none, or {concept: stackelberg, follower: {plugin: <attacker>, ...}}")
      .Default("none");
  return s;
}

Schema AnticipationKeys() {
  Schema s;
  s.Any("follower", "the follower anticipated: {plugin: <attacker>, ...}").Required();
  return s;
}

Schema DynamicsKeys() {
  Schema s;
  s.Any("players", "the players of the top game").Required();
  return s;
}

Json PluginRecord(const Registry& registry, const PluginSpec& spec) {
  const PluginInfo* info = registry.Find(spec.name);
  return Json{{"name", spec.name},
              {"kind", spec.kind},
              {"version", spec.version},
              {"library", info ? info->library_path : ""}};
}

}  // namespace

Schema TopLevelSchema() {
  Schema s;
  s.Any("model", "the game's model: {game: <game plugin>, ...}").Required();
  s.Any("game", "the top game: {concept: nash, schedule: {...}, players: [...]}").Required();
  s.Any("solver", "the convex solver: {plugin: csdp, ...}").DefaultNode(YAML::Load("{plugin: csdp}"));
  s.Any("events", "attacks that really happen during the run").DefaultNode(YAML::Load("[]"));
  s.Any("assess",
        "the attacker whose best response is recorded at every step: {plugin: <attacker>, ...}; "
        "default: the first follower a player anticipates")
      .DefaultNode(YAML::Load("~"));
  return s;
}

Composition Compose(const Registry& registry, const Document& document) {
  const SourceInfo& src = document.source;
  const YAML::Node top = Validate(document.root, TopLevelSchema(), "", src);
  Composition c;
  Json plugins = Json::array();

  // 1. Validate every section before any factory runs.
  SlotSection model = ValidateSlot(registry, kind::kGame, top["model"], "model", src, "game");
  const Schema dyn_keys = DynamicsKeys();
  SlotSection dynamics =
      ValidateSlot(registry, kind::kConcept, top["game"], "game", src, "concept", &dyn_keys);
  SlotSection solver = ValidateSlot(registry, kind::kSolver, top["solver"], "solver", src);
  std::optional<SlotSection> assess;
  if (top["assess"] && !top["assess"].IsNull())
    assess = ValidateSlot(registry, kind::kAttacker, top["assess"], "assess", src);

  const YAML::Node events = top["events"];
  if (!events.IsSequence())
    throw ConfigError("events", "expected a list of events", LineOf(events), src.file);
  if (events.size() > 0)
    throw ConfigError("events[0]", "realised events are not supported by this version of gig yet",
                      LineOf(events[0]), src.file);

  const YAML::Node players = dynamics.normalized["players"];
  if (!players.IsSequence() || players.size() == 0)
    throw ConfigError("game.players", "expected a non-empty list of players", LineOf(players),
                      src.file);
  struct PlayerSlots {
    SlotSection player;
    std::optional<SlotSection> subgame;
    std::optional<SlotSection> follower;
  };
  std::vector<PlayerSlots> player_slots;
  const Schema player_keys = PlayerKeys();
  const Schema anticipation_keys = AnticipationKeys();
  std::vector<std::string> names;
  for (std::size_t i = 0; i < players.size(); ++i) {
    const std::string path = JoinPath("game.players", static_cast<int>(i));
    PlayerSlots ps{ValidateSlot(registry, kind::kPlayer, players[i], path, src, "plugin",
                                &player_keys),
                   std::nullopt, std::nullopt};
    const std::string name = ps.player.params.GetString("name");
    for (const auto& other : names)
      if (other == name) throw ps.player.params.Error("name", "two players are named '" + name + "'");
    names.push_back(name);
    const YAML::Node ant = ps.player.normalized["anticipates"];
    if (!(ant.IsScalar() && ant.Scalar() == "none")) {
      const std::string apath = JoinPath(path, "anticipates");
      if (!ant.IsMap())
        throw ConfigError(apath, "expected none or a map {concept: stackelberg, follower: {...}}",
                          LineOf(ant), src.file);
      ps.subgame = ValidateSlot(registry, kind::kConcept, ant, apath, src, "concept",
                                &anticipation_keys);
      ps.follower = ValidateSlot(registry, kind::kAttacker, ps.subgame->normalized["follower"],
                                 JoinPath(apath, "follower"), src);
      ps.subgame->normalized["follower"] = ps.follower->normalized;
    }
    dynamics.normalized["players"][i] = ps.player.normalized;
    if (ps.subgame) dynamics.normalized["players"][i]["anticipates"] = ps.subgame->normalized;
    player_slots.push_back(std::move(ps));
  }

  // 2. Build. The game first: players and attackers are made for it.
  c.game = CreateFromSlot<Game>(registry, kind::kGame, model, nullptr);
  plugins.push_back(PluginRecord(registry, *model.spec));
  c.dynamics = std::dynamic_pointer_cast<DynamicsConcept>(
      CreateFromSlot<PluginObject>(registry, kind::kConcept, dynamics, nullptr));
  if (!c.dynamics)
    throw ConfigError("game.concept",
                      "'" + dynamics.spec->name +
                          "' solves a player's subgame, not the top game (use e.g. nash)",
                      LineOf(top["game"]["concept"]), src.file);
  plugins.push_back(PluginRecord(registry, *dynamics.spec));
  for (auto& ps : player_slots) {
    PlayerNode node;
    node.name = ps.player.params.GetString("name");
    node.period = ps.player.params.GetInt("period");
    node.player = CreateFromSlot<Player>(registry, kind::kPlayer, ps.player, c.game);
    plugins.push_back(PluginRecord(registry, *ps.player.spec));
    if (ps.subgame) {
      node.subgame = std::dynamic_pointer_cast<SubgameConcept>(
          CreateFromSlot<PluginObject>(registry, kind::kConcept, *ps.subgame, nullptr));
      if (!node.subgame)
        throw ps.subgame->params.Error(
            "concept", "'" + ps.subgame->spec->name +
                           "' runs a top game, not a player's subgame (use e.g. stackelberg)");
      node.follower = CreateFromSlot<Attacker>(registry, kind::kAttacker, *ps.follower, c.game);
      plugins.push_back(PluginRecord(registry, *ps.subgame->spec));
      plugins.push_back(PluginRecord(registry, *ps.follower->spec));
      if (!c.assessor) c.assessor = node.follower;
    } else {
      // A player that anticipates nothing still needs a subgame concept:
      // plain best response, i.e. the leader alone.
      struct Alone : SubgameConcept {
        Response Respond(Player& leader, const Attacker*, const State& state,
                         Solver& solver) override {
          return leader.BestResponse(state, {}, solver);
        }
      };
      node.subgame = std::make_shared<Alone>();
    }
    c.players.push_back(std::move(node));
  }
  if (assess) {
    // An attacker of its own, e.g. to see how a design that anticipates
    // nothing fares under attack.
    c.assessor = CreateFromSlot<Attacker>(registry, kind::kAttacker, *assess, c.game);
    plugins.push_back(PluginRecord(registry, *assess->spec));
  }
  c.solver = CreateFromSlot<Solver>(registry, kind::kSolver, solver, nullptr);
  plugins.push_back(PluginRecord(registry, *solver.spec));

  // Deduplicate plugin records (several players may use the same plugin).
  Json unique = Json::array();
  for (const auto& p : plugins) {
    bool seen = false;
    for (const auto& u : unique) seen = seen || u["name"] == p["name"];
    if (!seen) unique.push_back(p);
  }
  c.plugins = unique;

  YAML::Node echo = top;
  echo["model"] = model.normalized;
  echo["game"] = dynamics.normalized;
  echo["solver"] = solver.normalized;
  if (assess) echo["assess"] = assess->normalized;
  c.config = ToJson(echo);
  return c;
}

}  // namespace gig
