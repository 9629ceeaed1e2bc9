#include "gig/finite/finite_model_reader.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "gig/finite/game_generators.h"
#include "gig/finite/memory_plan.h"
#include "gig/finite/security_game.h"
#include "gig/finite/textbook_games.h"
#include "gig/text.h"

namespace gig::finite {
namespace {

const std::vector<std::string> kTextbook{"matching-pennies", "battle-of-the-sexes",
                                         "prisoners-dilemma", "rock-paper-scissors"};

std::string Join(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

std::string Kind(const YAML::Node& node) {
  return node.IsSequence() ? "a list" : node.IsMap() ? "a map" : "\"" + Printable(node.Scalar()) + "\"";
}

// A flat list of numbers at `path`, validated by the framework's own rules
// (numbers finite, the same messages as every schema key).
std::vector<double> NumbersAt(const YAML::Node& list, const std::string& path,
                              const SourceInfo& source) {
  Schema schema;
  schema.NumberList(path, "numbers");
  YAML::Node wrapper(YAML::NodeType::Map);
  wrapper[path] = list;
  return Params(Validate(wrapper, schema, "", source), "", source).GetNumberList(path);
}

ConfigError ErrorAt(const std::string& path, const YAML::Node& at, const std::string& message,
                    const SourceInfo& source) {
  return ConfigError(path, message, LineOf(at), source.file);
}

// One player's table, nested one level per player (level 0: the first
// player's action), appended in flat profile order.
void ReadNested(const YAML::Node& node, const std::vector<std::vector<std::string>>& actions,
                const std::vector<std::string>& players, std::size_t level, const std::string& path,
                const SourceInfo& source, std::vector<double>& out) {
  const std::size_t count = actions[level].size();
  const std::string what = "one per action of " + players[level] + " (" + Join(actions[level]) + ")";
  if (level + 1 == actions.size()) {
    const std::vector<double> numbers = NumbersAt(node, path, source);
    if (numbers.size() != count)
      throw ErrorAt(path, node,
                    "expected " + std::to_string(count) + " payoffs, " + what + ", got " +
                        std::to_string(numbers.size()),
                    source);
    for (std::size_t i = 0; i < numbers.size(); ++i)
      if (std::abs(numbers[i]) > kMaxPayoff)
        throw ErrorAt(JoinPath(path, static_cast<int>(i)), node[i],
                      "expected a payoff within ±1e150 (larger ones could overflow the "
                      "arithmetic: rescale the game), got " + detail::ShortestDouble(numbers[i]),
                      source);
    out.insert(out.end(), numbers.begin(), numbers.end());
    return;
  }
  if (!node.IsSequence() || node.size() != count)
    throw ErrorAt(path, node,
                  "expected a list of " + std::to_string(count) + " " +
                      (level + 2 == actions.size() ? "rows" : "tables") + ", " + what + ", got " +
                      (node.IsSequence() ? "a list of " + std::to_string(node.size())
                                         : Kind(node)),
                  source);
  for (std::size_t i = 0; i < count; ++i)
    ReadNested(node[i], actions, players, level + 1, JoinPath(path, static_cast<int>(i)), source,
               out);
}

void ReadGiven(const Params& p, NamedGame& g) {
  if (!p.Has("payoffs"))
    throw p.Error("players", "the players are given but not their payoffs (payoffs: {" +
                                 std::string("<player>: <table>, ...})"));
  for (const Params& player : p.Children("players")) {
    const std::string name = player.GetString("name");
    if (g.PlayerIndex(name) >= 0) throw player.Error("name", "two players are named '" + name + "'");
    std::vector<std::string> actions;
    const YAML::Node list = player.Raw("actions");
    for (std::size_t a = 0; a < list.size(); ++a) actions.push_back(list[a].Scalar());
    if (actions.empty()) throw player.Error("actions", "expected at least one action");
    std::set<std::string> seen;
    for (const std::string& a : actions)
      if (!seen.insert(a).second)
        throw player.Error("actions", "two actions of '" + name + "' are named '" + a + "'");
    g.players.push_back(name);
    g.actions.push_back(std::move(actions));
  }
  if (g.players.empty()) throw p.Error("players", "expected at least one player");
  std::vector<int> counts;
  for (const auto& a : g.actions) counts.push_back(static_cast<int>(a.size()));
  try {
    CountProfiles(counts);
  } catch (const Error& e) {
    throw p.Error("players", e.what());
  }

  const YAML::Node payoffs = p.Raw("payoffs");
  const std::string path = JoinPath(p.path(), "payoffs");
  if (!payoffs.IsMap())
    throw ErrorAt(path, payoffs,
                  "expected a map of one table per player {" + g.PlayerList() + "}, got " +
                      Kind(payoffs),
                  p.source());
  std::set<std::string> keys;
  for (const auto& kv : payoffs) {
    const std::string key = kv.first.Scalar();
    if (!keys.insert(key).second)
      throw ErrorAt(JoinPath(path, Printable(key)), kv.first,
                    "duplicate key '" + Printable(key) + "'", p.source());
    if (g.PlayerIndex(key) < 0)
      throw ErrorAt(JoinPath(path, Printable(key)), kv.first,
                    "no player '" + Printable(key) + "' (players: " + g.PlayerList() + ")",
                    p.source());
  }
  std::vector<std::vector<double>> tables;
  for (const std::string& player : g.players) {
    const YAML::Node table = payoffs[player];
    if (!table.IsDefined() || table.IsNull())
      throw ErrorAt(path, payoffs, "missing the table of player '" + player + "'", p.source());
    tables.emplace_back();
    ReadNested(table, g.actions, g.players, 0, JoinPath(path, player), p.source(), tables.back());
    const auto [lo, hi] = std::minmax_element(tables.back().begin(), tables.back().end());
    if (const std::string problem = PayoffRangeProblem(*lo, *hi); !problem.empty())
      throw ErrorAt(JoinPath(path, player), table, "the payoffs of '" + player + "' " + problem,
                    p.source());
  }
  g.game = NormalFormGame(counts, std::move(tables));
}

std::vector<std::string> Numbered(const std::string& prefix, int n) {
  std::vector<std::string> names;
  for (int i = 1; i <= n; ++i) names.push_back(prefix + std::to_string(i));
  return names;
}

// The keys of `generate`.
Schema GenerateSchema() {
  Schema generate;
  generate.Enum("kind", {"random", "zero-sum", "coordination"},
                "random: every payoff drawn; zero-sum: the last player gets minus the others' "
                "sum; coordination: all get w_a when all play a, else 0")
      .Required();
  generate.ListOfScalars("actions", ParamType::kInt, "each player's number of actions, [m, n]")
      .Required()
      .Min(1);
  generate.Int("seed", "the seed: the same game on every machine").Default(1).Min(0);
  generate.Int("low", "the smallest payoff drawn").Default(1).Min(-1000000).Max(1000000);
  generate.Int("high", "the largest payoff drawn").Default(9).Min(-1000000).Max(1000000);
  return generate;
}

void ReadGenerated(const Params& p, NamedGame& g) {
  const std::string path = JoinPath(p.path(), "generate");
  const Params gen(Validate(p.Raw("generate"), GenerateSchema(), path, p.source()), path,
                   p.source());
  std::vector<int> counts;
  for (double c : gen.GetNumberList("actions")) counts.push_back(static_cast<int>(c));
  if (counts.empty()) throw gen.Error("actions", "expected at least one player's action count");
  const int low = gen.GetInt("low"), high = gen.GetInt("high");
  if (low > high) throw gen.Error("high", "expected high ≥ low = " + std::to_string(low));
  const std::string kind = gen.GetString("kind");
  const auto seed = static_cast<std::uint64_t>(gen.GetInt("seed"));
  try {
    CountProfiles(counts);
  } catch (const Error& e) {
    throw gen.Error("actions", e.what());
  }
  // Refused before the tables are drawn when they could not be held.
  MemoryPlan plan = TableMemory(counts);
  plan.push_back({ResidentBytes(), "already held by gig and its plugins"});
  RequireMemory(plan, JoinPath(path, "actions"), LineOf(gen.Raw("actions")), p.source().file);
  if (kind == "random") {
    g.game = RandomIntegerGame(counts, low, high, seed);
  } else if (kind == "zero-sum") {
    g.game = RandomZeroSumGame(counts, low, high, seed);
  } else {
    for (int c : counts)
      if (c != counts[0])
        throw gen.Error("actions", "a coordination game gives every player the same number of "
                                   "actions");
    if (low < 1) throw gen.Error("low", "a coordination game's rewards must be ≥ 1");
    g.game = RandomCoordinationGame(static_cast<int>(counts.size()), counts[0], low, high, seed);
  }
  g.players = counts.size() == 2 ? std::vector<std::string>{"row", "col"}
                                 : Numbered("p", static_cast<int>(counts.size()));
  for (int c : counts) g.actions.push_back(Numbered("a", c));
}

void ReadTextbook(const Params& p, NamedGame& g) {
  const std::string name = p.GetString("textbook");
  std::vector<std::string> actions;
  if (name == "matching-pennies") {
    g.game = MatchingPennies();
    actions = {"heads", "tails"};
  } else if (name == "battle-of-the-sexes") {
    g.game = BattleOfTheSexes();
    actions = {"opera", "football"};
  } else if (name == "prisoners-dilemma") {
    g.game = PrisonersDilemma();
    actions = {"cooperate", "defect"};
  } else {
    g.game = RockPaperScissors();
    actions = {"rock", "paper", "scissors"};
  }
  g.players = {"row", "col"};
  g.actions = {actions, actions};
}

// The keys of `security`.
Schema SecuritySchema() {
  auto target = std::make_shared<Schema>();
  target->String("name", "the target's name (the attacker's action)").Required().AsName();
  target->Double("defender_covered", "the defender's payoff when this target is attacked and covered")
      .Required()
      .Min(-kMaxPayoff)
      .Max(kMaxPayoff);
  target->Double("defender_uncovered", "the defender's payoff when it is attacked uncovered")
      .Required()
      .Min(-kMaxPayoff)
      .Max(kMaxPayoff);
  target->Double("attacker_covered", "the attacker's payoff when it attacks this target covered")
      .Required()
      .Min(-kMaxPayoff)
      .Max(kMaxPayoff);
  target->Double("attacker_uncovered", "the attacker's payoff when it attacks it uncovered")
      .Required()
      .Min(-kMaxPayoff)
      .Max(kMaxPayoff);
  Schema security;
  security.Int("resources", "the defender's identical resources, each covering one target")
      .Default(1)
      .Min(0);
  security.ListOf("targets", target, "the targets and their payoffs").Required();
  return security;
}

// A Stackelberg security game (gig/finite/security_game.h) in normal form:
// player `defender`, one action per set of `resources` targets (the targets'
// names joined by "_", "none" for no resource), player `attacker`, one
// action per target.
void ReadSecurity(const Params& p, NamedGame& g) {
  const std::string path = JoinPath(p.path(), "security");
  const Params sec(Validate(p.Raw("security"), SecuritySchema(), path, p.source()), path,
                   p.source());
  SecurityGame game;
  game.resources = sec.GetInt("resources");
  std::vector<std::string> targets;
  for (const Params& t : sec.Children("targets")) {
    const std::string name = t.GetString("name");
    if (std::find(targets.begin(), targets.end(), name) != targets.end())
      throw t.Error("name", "two targets are named '" + name + "'");
    targets.push_back(name);
    game.targets.push_back({t.GetDouble("defender_covered"), t.GetDouble("defender_uncovered"),
                            t.GetDouble("attacker_covered"), t.GetDouble("attacker_uncovered")});
  }
  if (targets.empty()) throw sec.Error("targets", "expected at least one target");
  if (game.resources > static_cast<int>(targets.size()))
    throw sec.Error("resources", "expected at most one resource per target (" +
                                     std::to_string(targets.size()) + " targets), got " +
                                     std::to_string(game.resources));
  std::vector<std::vector<int>> sets;
  try {
    sets = DefenderAllocations(game);
  } catch (const Error& e) {
    throw sec.Error("resources", e.what());
  }
  try {
    g.game = SecurityNormalForm(game);
  } catch (const Error& e) {  // payoffs the normal form refuses (normal_form.h)
    throw sec.Error("targets", e.what());
  }
  std::vector<std::string> allocations;
  std::set<std::string> seen;
  for (const std::vector<int>& set : sets) {
    std::string name;
    for (int t : set) name += (name.empty() ? "" : "_") + targets[t];
    if (name.empty()) name = "none";
    if (!seen.insert(name).second)
      throw sec.Error("targets", "two allocations would both be named '" + name +
                                     "' (targets' names joined by '_'): rename the targets");
    allocations.push_back(name);
  }
  g.players = {"defender", "attacker"};
  g.actions = {allocations, targets};
}

void ReadStart(const Params& p, NamedGame& g) {
  g.start = UniformProfile(g.game);
  if (!p.Has("start")) return;
  const YAML::Node start = p.Raw("start");
  const std::string path = JoinPath(p.path(), "start");
  if (!start.IsMap())
    throw ErrorAt(path, start, "expected a map {<player>: [probabilities], ...}, got " + Kind(start),
                  p.source());
  std::set<std::string> keys;
  for (const auto& kv : start) {
    const std::string key = kv.first.Scalar();
    const int player = g.PlayerIndex(key);
    const std::string at = JoinPath(path, Printable(key));
    if (!keys.insert(key).second)
      throw ErrorAt(at, kv.first, "duplicate key '" + Printable(key) + "'", p.source());
    if (player < 0)
      throw ErrorAt(at, kv.first, "no player '" + Printable(key) + "' (players: " + g.PlayerList() + ")",
                    p.source());
    const std::vector<double> x = NumbersAt(kv.second, at, p.source());
    const std::size_t n = g.actions[player].size();
    if (x.size() != n)
      throw ErrorAt(at, kv.second,
                    "expected " + std::to_string(n) + " probabilities, one per action (" +
                        Join(g.actions[player]) + "), got " + std::to_string(x.size()),
                    p.source());
    double sum = 0;
    for (double v : x) {
      if (v < 0) throw ErrorAt(at, kv.second, "expected probabilities ≥ 0", p.source());
      sum += v;
    }
    if (std::abs(sum - 1.0) > 1e-9)
      throw ErrorAt(at, kv.second,
                    "expected probabilities that sum to 1, got a sum of " +
                        detail::ShortestDouble(sum),
                    p.source());
    g.start[player] = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(n));
  }
}

}  // namespace

Schema FiniteModelSchema() {
  auto player = std::make_shared<Schema>();
  player->String("name", "the player's name (payoffs, start and players refer to it)")
      .Required()
      .AsName();
  player->ListOfScalars("actions", ParamType::kString, "the names of its actions").Required().AsName();
  Schema s;
  s.ListOf("players", player, "the players and their actions (with payoffs)");
  s.Any("payoffs", "one table per player, {<player>: nested lists, row's action outermost}");
  // Validated when read (GenerateSchema): an object key would put its
  // required keys into every example section of `gig plugins finite`.
  s.Any("generate",
        "a game drawn from a seed instead of players and payoffs: {kind: random | zero-sum | "
        "coordination, actions: [m, n], seed: 1, low: 1, high: 9}");
  s.Enum("textbook", kTextbook, "a textbook game by name instead of players and payoffs");
  s.Any("security",
        "a Stackelberg security game instead of players and payoffs: {resources: 1, targets: "
        "[{name: t, defender_covered: 1, defender_uncovered: -1, attacker_covered: -1, "
        "attacker_uncovered: 1}, ...]}; players defender and attacker");
  s.Any("start", "initial mixed strategies {<player>: [probabilities]} (absent: uniform)");
  return s;
}

NamedGame ReadFiniteModel(const Params& p) {
  std::vector<std::string> given;
  for (const char* key : {"players", "generate", "textbook", "security"})
    if (p.Has(key)) given.push_back(key);
  if (given.empty() && p.Has("payoffs"))
    throw p.Error("payoffs", "payoffs are given without their players (players: [{name: ..., "
                             "actions: [...]}, ...])");
  if (given.empty())
    throw ConfigError(p.path(),
                      "expected the game: players and payoffs, generate: {...}, textbook: <name> or "
                      "security: {...}",
                      LineOf(p.node()), p.source().file);
  if (given.size() > 1)
    throw p.Error(given[1], "the game is given twice (" + given[0] + " and " + given[1] +
                                "): give one of players and payoffs, generate, textbook, security");
  if (given[0] != "players" && p.Has("payoffs"))
    throw p.Error("payoffs", "payoffs belong with players, not with " + given[0]);
  NamedGame g{NormalFormGame({1}, {{0.0}}), {}, {}, {}};
  g.source = JoinPath(p.path(), given[0] == "players" ? "payoffs" : given[0]);
  if (given[0] == "players") ReadGiven(p, g);
  else if (given[0] == "generate") ReadGenerated(p, g);
  else if (given[0] == "security") ReadSecurity(p, g);
  else ReadTextbook(p, g);
  ReadStart(p, g);
  return g;
}

}  // namespace gig::finite
