#include "gig/engine.h"
#include "gig/memory_estimate.h"
#include "gig/leader_decisions.h"
#include "gig/move_rules.h"
#include "gig/program_memory.h"
#include "compose_tree.h"
#include "node_marks.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>

#include "gig/deferred_solver.h"
#include "gig/error.h"
#include "gig/slot.h"

namespace gig {

namespace {

// The key the framework owns in each `compare` follower slot.
Schema CompareKeys() {
  Schema s;
  s.String("name", "recorded per step as compared.<name>.{value, action}, e.g. greedy")
      .Required()
      .AsName();
  return s;
}

Schema EventKeys() {
  Schema s;
  s.String("name", "the event's name, as recorded (absent: <plugin>-<position in the list>)")
      .AsName();
  s.Int("start", "the first step at which the event acts").Required().Min(1);
  s.Int("duration", "how many steps it lasts (absent: for good)").Min(1);
  return s;
}

Json PluginRecord(const PluginSpec& spec, const std::string& library) {
  return Json{{"name", spec.name}, {"kind", spec.kind}, {"version", spec.version}, {"library", library}};
}

Json PluginRecord(const Registry& registry, const PluginSpec& spec) {
  const PluginInfo* info = registry.Find(spec.name);
  return PluginRecord(spec, info ? info->library_path : "");
}

// The top solver when it can be made at its first solve instead of now: its
// section names an indexed conic solver and nothing else ({plugin: auto}, as
// a run that names no solver gets it), so that the whole section, nested
// tiers included, is known from the indexes (IndexedDefaultSection) and
// nothing about it can fail that composition would have to report. A game
// that solves no conic program (a finite game) then loads no solver plugin.
struct WaitingSolver {
  SlotSection slot;     // as ValidateSlot makes it
  PluginSpec spec;      // name, kind, version and family from the index
  std::string library;  // the file its plugin is in (run.json's record)
};

std::unique_ptr<WaitingSolver> SolverThatCanWait(const Registry& registry, const YAML::Node& section,
                                                 const SourceInfo& src) {
  if (!section.IsMap() || !section["plugin"] || !section["plugin"].IsScalar()) return nullptr;
  const std::string name = section["plugin"].Scalar();
  const IndexedPlugin* indexed = registry.IndexedDefaults(name, kind::kSolver);
  if (indexed == nullptr || indexed->family != "conic") return nullptr;
  YAML::Node normalized = IndexedDefaultSection(registry, kind::kSolver, section);
  if (!normalized) return nullptr;
  // The section's and its name's lines, for composition's errors about the
  // solver (a conic solver for a nonlinear game, CheckFits).
  internal::SetMarkLike(normalized, section);
  normalized["plugin"] = internal::CopyKeepingMarks(section["plugin"]);
  auto waiting = std::make_unique<WaitingSolver>();
  for (const PluginInfo& info : registry.List(kind::kSolver))
    if (info.name == name) waiting->library = info.library_path;
  PluginSpec& spec = waiting->spec;
  spec.name = name;
  spec.kind = kind::kSolver;
  spec.version = indexed->version;
  spec.summary = indexed->summary;
  spec.interface_version = indexed->interface_version;
  spec.family = indexed->family;
  spec.family_default = indexed->family_default;
  waiting->slot.spec = &spec;
  waiting->slot.normalized = normalized;
  waiting->slot.params = Params(normalized, "solver", src);
  return waiting;
}

// The waiting solver, made through the registry (which outlives the run's
// solves: it holds the plugin libraries) at its first Solve or WorkingMemory.
std::shared_ptr<Solver> MadeAtFirstSolve(const Registry& registry, const WaitingSolver& waiting) {
  return std::make_shared<DeferredConicSolver>(
      [registry = &registry, params = waiting.slot.params, name = waiting.spec.name] {
        return registry->Create<ConicSolver>(name, kind::kSolver, CreateContext{params, nullptr, registry});
      });
}

// Makes the events, checks them against the step limit and against each
// other (in start order, on a scratch state), and hands them to the dynamics.
void BuildEvents(const Registry& registry, const std::vector<SlotSection>& slots, Composition& c,
                 Json& plugins) {
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const Params& p = slots[i].params;
    ScheduledEvent e;
    e.plugin = slots[i].spec->name;
    e.name = p.Has("name") ? p.GetString("name") : e.plugin + "-" + std::to_string(i + 1);
    for (const auto& other : c.events)
      if (other.name == e.name)
        throw p.Error("name", "two events are named '" + e.name + "' (give each its own name)");
    e.window = WindowOf(p);
    const int limit = c.dynamics->StepLimit();
    if (limit >= 0 && e.window.start > limit)
      throw p.Error("start", "the event starts at step " + std::to_string(e.window.start) +
                                 ", after the run's last step (max_steps = " +
                                 std::to_string(limit) + ")");
    e.event = CreateFromSlot<Event>(registry, kind::kEvent, slots[i], c.game);
    plugins.push_back(PluginRecord(registry, *slots[i].spec));
    // Plugins the event is made of (e.g. a jamming event's attacker).
    for (const ParamSpec& key : slots[i].spec->schema.specs()) {
      const YAML::Node sub = slots[i].normalized[key.key];
      if (key.slot_kind.empty() || !sub.IsMap() || !sub["plugin"]) continue;
      plugins.push_back(PluginRecord(
          registry, registry.Require(sub["plugin"].Scalar(), key.slot_kind, JoinPath(p.path(), key.key))));
    }
    c.events.push_back(std::move(e));
  }
  std::vector<const ScheduledEvent*> by_start;
  for (const auto& e : c.events) by_start.push_back(&e);
  std::stable_sort(by_start.begin(), by_start.end(),
                   [](auto* a, auto* b) { return a->window.start < b->window.start; });
  std::unique_ptr<State> scratch = c.game->InitialState();
  for (const auto* e : by_start) e->event->Preflight(*scratch);
  c.schedule = EventSchedule(c.events);
}

}  // namespace

Schema TopLevelSchema() {
  Schema s;
  s.Any("model", "the game's model: {game: <game plugin>, ...}").Required();
  s.Any("game", "the top game: {concept: nash, schedule: {...}, players: [...]}").Required();
  s.Any("solver",
        "the solver of the players' programs: {plugin: <solver>, ...}; default: the default "
        "solver of the family of programs the game's players solve (conic: csdp, nonlinear: "
        "ipopt)")
      .DefaultNode(YAML::Load("~"));
  s.Any("events", "attacks that really happen during the run").DefaultNode(YAML::Load("[]"));
  s.Any("compare",
        "more followers recorded at every step beside the assessed one, each "
        "{name: <name>, plugin: <follower>, ...}: compared.<name>.{value, action}")
      .DefaultNode(YAML::Load("[]"));
  s.Any("assess",
        "the follower whose best response is recorded at every step: {plugin: <follower>, ...}; "
        "default: the first follower a player anticipates")
      .DefaultNode(YAML::Load("~"));
  s.Bool("verify",
         "certify the final state at the end of the run (how far from a meta-equilibrium), "
         "recorded as run.json's certificate; the same as gig verify on the run.json written")
      .Default(false);
  return s;
}

namespace {

// What the process holds and what every plugin of the tree that says so
// plans to hold, each object once (RequireMemory counts the kept parts and
// the largest transient one), with each player's solver's working memory.
MemoryPlan PlannedMemory(Composition& c, std::vector<compose::PlayerSlots>& slots) {
  MemoryPlan plan{{ResidentBytes(), "already held by gig and its plugins"}};
  std::set<const void*> counted;
  const auto add = [&](const auto& object, const std::string& who) {
    const auto* estimate = dynamic_cast<const MemoryEstimate*>(object.get());
    if (!estimate || !counted.insert(object.get()).second) return;
    for (MemoryItem& item : estimate->PlannedMemory()) {
      item.what += " (" + who + ")";
      plan.push_back(std::move(item));
    }
  };
  add(c.game, "model");
  compose::ForEachLeaf(c.players, slots, [&](PlayerNode& p, compose::PlayerSlots& ps) {
    add(p.player, "player '" + p.name + "'");
    for (MemoryItem& item : ProgramWorkingMemory(*p.player, *ps.effective_solver)) {
      item.what += " (the solver of player '" + p.name + "')";
      plan.push_back(std::move(item));
    }
    if (p.follower) add(p.follower->follower, "the follower of '" + p.name + "'");
  });
  add(c.assessor, "assess");
  for (const auto& compared : c.compared) add(compared.follower, "compare '" + compared.name + "'");
  return plan;
}

}  // namespace

Composition Compose(const Registry& registry, const Document& document) {
  const SourceInfo& src = document.source;
  const YAML::Node top = Validate(document.root, TopLevelSchema(), "", src);
  Composition c;
  Json plugins = Json::array();

  // 1. Validate every section, the whole tree of games included, before any
  // factory runs.
  SlotSection model = ValidateSlot(registry, kind::kGame, top["model"], "model", src, "game");
  compose::GameSlots tree = compose::ValidateGame(registry, top["game"], "game", src, /*top=*/true);
  SlotSection& dynamics = tree.dynamics;
  std::optional<SlotSection> assess;
  if (top["assess"] && !top["assess"].IsNull())
    assess = ValidateSlot(registry, kind::kFollower, top["assess"], "assess", src);

  const YAML::Node compare = top["compare"];
  if (!compare.IsSequence())
    throw ConfigError("compare", "expected a list of followers, [{name: ..., plugin: ...}, ...]",
                      LineOf(compare), src.file);
  std::vector<SlotSection> compare_slots;
  const Schema compare_keys = CompareKeys();
  std::set<std::string> compare_names;
  for (std::size_t i = 0; i < compare.size(); ++i) {
    const std::string path = JoinPath("compare", static_cast<int>(i));
    compare_slots.push_back(
        ValidateSlot(registry, kind::kFollower, compare[i], path, src, "plugin", &compare_keys));
    const std::string name = compare_slots.back().params.GetString("name");
    const bool word = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char ch) {
      return std::isalnum(ch) || ch == '_';
    });
    if (!word)
      throw compare_slots.back().params.Error(
          "name", "expected a name of letters, digits and '_', got '" + name + "'");
    if (!compare_names.insert(name).second)
      throw compare_slots.back().params.Error("name", "'" + name + "' is used twice in compare");
  }

  const YAML::Node events = top["events"];
  if (!events.IsSequence())
    throw ConfigError("events", "expected a list of events", LineOf(events), src.file);
  std::vector<SlotSection> event_slots;
  const Schema event_keys = EventKeys();
  for (std::size_t i = 0; i < events.size(); ++i)
    event_slots.push_back(ValidateSlot(registry, kind::kEvent, events[i],
                                       JoinPath("events", static_cast<int>(i)), src, "plugin",
                                       &event_keys));

  // 2. Build. The game first: players and followers are made for it, and
  // its class of programs names the default solver.
  c.game = CreateFromSlot<Game>(registry, kind::kGame, model, nullptr);
  plugins.push_back(PluginRecord(registry, *model.spec));
  const YAML::Node given_solver = top["solver"];
  const bool solver_given = given_solver && !given_solver.IsNull();
  YAML::Node default_solver(YAML::NodeType::Map);
  if (!solver_given)
    default_solver["plugin"] = registry.DefaultSolver(FamilyName(c.game->Properties().programs),
                                                      "solver", src.file);
  const YAML::Node solver_section = solver_given ? given_solver : default_solver;
  const std::unique_ptr<WaitingSolver> waiting = SolverThatCanWait(registry, solver_section, src);
  SlotSection solver =
      waiting ? waiting->slot : ValidateSlot(registry, kind::kSolver, solver_section, "solver", src);
  c.dynamics = std::dynamic_pointer_cast<DynamicsConcept>(
      CreateFromSlot<PluginObject>(registry, kind::kConcept, dynamics, c.game));
  if (!c.dynamics)
    throw ConfigError("game.concept",
                      "'" + dynamics.spec->name +
                          "' solves a player's subgame, not the top game (use e.g. nash)",
                      LineOf(top["game"]["concept"]), src.file);
  plugins.push_back(PluginRecord(registry, *dynamics.spec));
  // The solver is made before the players (a game inside the tree is handed
  // it), and recorded where it always was, after the followers.
  c.solver = waiting ? MadeAtFirstSolve(registry, *waiting)
                     : CreateFromSlot<Solver>(registry, kind::kSolver, solver, nullptr);
  compose::TreeBuilder builder(registry, src, c.game, plugins);
  c.players = builder.BuildPlayers(tree.players, c.solver, solver);
  c.assessor = builder.first_follower();
  if (assess) {
    // A follower of its own, e.g. to see how a design that anticipates
    // nothing fares under attack.
    c.assessor = CreateFromSlot<Follower>(registry, kind::kFollower, *assess, c.game);
    plugins.push_back(PluginRecord(registry, *assess->spec));
  }
  c.notes = compose::CheckControl(*c.game, c.players, tree.players, src);
  for (const auto& slot : compare_slots) {
    c.compared.push_back(
        {slot.params.GetString("name"),
         CreateFromSlot<Follower>(registry, kind::kFollower, slot, c.game)});
    plugins.push_back(PluginRecord(registry, *slot.spec));
  }
  plugins.push_back(waiting ? PluginRecord(waiting->spec, waiting->library)
                            : PluginRecord(registry, *solver.spec));
  compose::CheckFits(c.players, tree.players);
  BuildEvents(registry, event_slots, c, plugins);
  RequireMemory(PlannedMemory(c, tree.players), "model", LineOf(top["model"]), src.file);
  // Last, once every capability has been queried from the players themselves:
  // every response is checked against the game's rules, whoever computed it.
  if (const auto* rules = dynamic_cast<const MoveRules*>(c.game.get()))
    compose::ForEachLeaf(c.players, tree.players, [&](PlayerNode& node, compose::PlayerSlots& ps) {
      node.player = WithMoveRules(std::move(node.player), *rules, ToJson(ps.player.normalized),
                                  node.control ? node.control->Controls() : std::vector<std::string>{});
      // A leader's decisions are checked by the same rules (the wrapper
      // offers them only as the player does).
      if (node.finite_decisions) node.finite_decisions = dynamic_cast<const FiniteDecisions*>(node.player.get());
      if (node.continuous_decisions)
        node.continuous_decisions = dynamic_cast<const ContinuousDecisions*>(node.player.get());
    });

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
  YAML::Node echoed_events(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < event_slots.size(); ++i) {
    YAML::Node e = event_slots[i].normalized;
    e["name"] = c.events[i].name;
    echoed_events.push_back(e);
  }
  echo["events"] = echoed_events;
  if (assess) echo["assess"] = assess->normalized;
  YAML::Node echoed_compare(YAML::NodeType::Sequence);
  for (const auto& slot : compare_slots) echoed_compare.push_back(slot.normalized);
  echo["compare"] = echoed_compare;
  c.config = ToJson(echo);
  c.verify = top["verify"].as<bool>();
  return c;
}

}  // namespace gig
