// The attacker conformance kit: what every attacker of the MAS game must
// satisfy, checked on random instances (kit.h's RandomMasModel). An attacker
// declares what its actions hold and how its value follows from the state
// (FollowerProperties::action, gig/mas/attack.h: items "links" and/or
// "robots", rule "remaining-network" or its own), and the kit holds it to
// that declaration:
//   - BestResponse returns a gig::mas::NetworkAttack (a LinkCut is one) whose
//     items are the declared kinds only: links distinct, of the model, not
//     protected in the state, not already removed; robots distinct, alive in
//     the state, none of the attacker's `protected_robots` (when it has that
//     parameter);
//   - it holds `budget` items (links, robots, or both together), or whatever
//     AttackerKitOptions::action_rule says;
//   - under the rule "remaining-network" the value it reports is λ₂ of the
//     state's network (gig::mas::StateNetwork) after the attack, removed
//     robots gone (gig::mas::Lambda2AfterAttack), not isolated vertices; an
//     attacker whose rule is its own ("") is never revalued;
//   - every action of Actions() is such an attack, and the best response's
//     is one of them;
//   - the same state gives the same response (seeded attackers included);
//   - ValueAfter(state, action), where the attacker implements it, is the
//     declared rule's value of that action;
//   - on a state a leader anticipates (its own link weights, a link already
//     jammed and, for a robot attacker, a robot already lost) it judges that
//     state's network, not the positions;
//   - when the attacker claims to best-respond (options.claims_best_response),
//     its value is no higher than greedy's: removing, one at a time, the item
//     (link or robot, as declared) whose loss lowers λ₂ most, among every
//     item it may take (or, with options.greedy_over_actions, among the items
//     of its Actions()), as many links and robots as its own attack holds
//     (`budget` items when it has no action_rule; with one, greedy's attack
//     is compared only when the rule accepts it).
//
//   gig::testing::Failures f = gig::testing::CheckAttacker("jamming-exact", "{budget: 2}");
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "gig/attacker.h"
#include "gig/mas/attack.h"
#include "gig/mas/network.h"
#include "gig/mas/state.h"
#include "gig/testing/kit.h"
#include "gig/testing/mas_fixture.h"

namespace gig::testing {

// What makes an attack valid beyond the kit's own checks: the reason it is
// not ("" when it is), given the model, the state it answers and the attack.
// A rule written for link cuts only, (model, LinkCut), is accepted too: it
// then sees the attack's links, and an attack that removes robots is not one.
class ActionRule {
 public:
  using Check = std::function<std::string(const mas::Model&, const mas::MasState&,
                                          const mas::NetworkAttack&)>;
  ActionRule() = default;
  template <typename F,
            std::enable_if_t<std::is_invocable_r_v<std::string, F&, const mas::Model&,
                                                   const mas::MasState&, const mas::NetworkAttack&>,
                             int> = 0>
  ActionRule(F f) : check_(std::move(f)) {}  // NOLINT: implicit, as a std::function
  template <typename F,
            std::enable_if_t<std::is_invocable_r_v<std::string, F&, const mas::Model&,
                                                   const mas::LinkCut&> &&
                                 !std::is_invocable_r_v<std::string, F&, const mas::Model&,
                                                        const mas::MasState&, const mas::NetworkAttack&>,
                             int> = 0>
  ActionRule(F f)  // NOLINT: implicit, so that existing options keep compiling
      : check_([f = std::move(f)](const mas::Model& model, const mas::MasState&,
                                  const mas::NetworkAttack& attack) mutable -> std::string {
          if (!attack.robots().empty())
            return "it removes robots, and its action rule judges link cuts only";
          return f(model, mas::LinkCut(attack.links(), attack.ToJson()));
        }) {}
  explicit operator bool() const { return static_cast<bool>(check_); }
  std::string operator()(const mas::Model& model, const mas::MasState& state,
                         const mas::NetworkAttack& attack) const {
    return check_(model, state, attack);
  }

 private:
  Check check_;
};

struct AttackerKitOptions {
  int instances = 4;                  // random models checked
  unsigned seed = 1;                  // of the first one
  int uavs = 3, ugvs = 3;             // robots per layer
  int protected_links = 2;
  bool claims_best_response = true;   // compare against greedy
  bool greedy_over_actions = false;   // greedy among its Actions()' items only
  const Registry* registry = nullptr;  // null: DefaultRegistry()
  // When set, what makes an attack valid instead of "exactly `budget`
  // items"; the kit's own checks (the declared items, distinct, of the
  // model, none protected or already gone) hold either way, and the attacker
  // then needs no `budget` parameter.
  ActionRule action_rule;
};

namespace detail {

// An attack's items, sorted: what two responses are compared by.
struct AttackItems {
  std::vector<int> links, robots;
  bool operator==(const AttackItems& o) const { return links == o.links && robots == o.robots; }
};

inline AttackItems ItemsOf(const Action* action) {
  AttackItems items;
  if (const auto* attack = dynamic_cast<const mas::NetworkAttack*>(action)) {
    items.links = attack->links();
    items.robots = attack->robots();
  }
  std::sort(items.links.begin(), items.links.end());
  std::sort(items.robots.begin(), items.robots.end());
  return items;
}

inline std::vector<int> SortedLinks(const Action* action) { return ItemsOf(action).links; }

// What a valid attack must respect in one state.
struct AttackContext {
  const mas::Model* model = nullptr;
  const mas::MasState* state = nullptr;
  mas::NetworkOf network;                // of `state`
  std::vector<bool> is_protected;        // per model link, in `state`
  std::set<int> protected_robots;        // the attacker's own parameter
  ActionDeclaration declaration;
  int budget = 0;                        // when there is no rule
  const ActionRule* rule = nullptr;
};

inline AttackContext ContextOf(const mas::Model& model, const mas::MasState& state,
                               const ActionDeclaration& declaration, std::set<int> protected_robots,
                               int budget, const ActionRule* rule) {
  AttackContext c;
  c.model = &model;
  c.state = &state;
  c.network = mas::StateNetwork(model, state);
  c.is_protected = mas::ProtectedLinks(model, state);
  c.protected_robots = std::move(protected_robots);
  c.declaration = declaration;
  c.budget = budget;
  c.rule = rule && *rule ? rule : nullptr;
  return c;
}

inline std::string LinkName(const mas::Model& model, int k) {
  return model.robot_ids()[model.links()[k].i] + "–" + model.robot_ids()[model.links()[k].j];
}

// Why `action` is not a valid attack in `c` (empty: it is).
inline std::string AttackProblem(const AttackContext& c, const Action* action) {
  const mas::Model& model = *c.model;
  const auto* attack = dynamic_cast<const mas::NetworkAttack*>(action);
  if (!attack) return "the action is not a network attack (gig::mas::NetworkAttack or LinkCut)";
  const bool links_declared = mas::DeclaresItem(c.declaration, mas::kLinksItem);
  const bool robots_declared = mas::DeclaresItem(c.declaration, mas::kRobotsItem);
  if (!attack->links().empty() && !links_declared)
    return "it cuts links, but declares that its actions are robots only (declare \"links\" too, "
           "FollowerProperties::action)";
  if (!attack->robots().empty() && !robots_declared)
    return "it removes robots, but declares that its actions are links only (declare \"robots\", "
           "FollowerProperties::action)";
  std::set<int> links;
  for (int k : attack->links()) {
    if (k < 0 || k >= static_cast<int>(model.links().size()))
      return "link index " + std::to_string(k) + " is not a link of the model";
    if (c.is_protected[k]) return "it cuts protected link " + LinkName(model, k);
    if (c.network.removed[k])
      return "it cuts link " + LinkName(model, k) + ", which the state has already removed "
             "(jammed, or of a lost robot)";
    if (!links.insert(k).second) return "it cuts link " + LinkName(model, k) + " twice";
  }
  std::set<int> robots;
  for (int r : attack->robots()) {
    if (r < 0 || r >= model.num_robots()) return "robot index " + std::to_string(r) + " is not a robot of the model";
    const std::string& id = model.robot_ids()[r];
    if (!std::binary_search(c.network.alive.begin(), c.network.alive.end(), r))
      return "it removes robot " + id + ", which the state has already lost";
    if (c.protected_robots.count(r)) return "it removes robot " + id + ", one of its protected_robots";
    if (!robots.insert(r).second) return "it removes robot " + id + " twice";
  }
  if (c.rule) return (*c.rule)(model, *c.state, *attack);
  const int items = static_cast<int>(links.size() + robots.size());
  if (items != c.budget) {
    const std::string took = links_declared && robots_declared
                                 ? "it takes " + std::to_string(items) + " links and robots"
                             : robots_declared ? "it removes " + std::to_string(items) + " robots"
                                               : "it cuts " + std::to_string(items) + " links";
    return took + ", the budget is " + std::to_string(c.budget);
  }
  return "";
}

// The value of `items` under the declared rule, in `c`'s state.
inline double RuleValue(const AttackContext& c, const AttackItems& items) {
  return mas::Lambda2AfterAttack(*c.model, c.network, items.links, items.robots);
}

// Greedy: `total` rounds, each removing the candidate (a link while fewer
// than `max_links` are taken, a robot while fewer than `max_robots`) whose
// loss lowers λ₂ most; the attack it ends with.
inline AttackItems GreedyAttack(const AttackContext& c, std::vector<int> link_candidates,
                                std::vector<int> robot_candidates, int max_links, int max_robots,
                                int total) {
  AttackItems taken;
  for (int round = 0; round < total; ++round) {
    double best = std::numeric_limits<double>::infinity();
    int best_link = -1, best_robot = -1;
    if (static_cast<int>(taken.links.size()) < max_links)
      for (int k : link_candidates) {
        AttackItems trial = taken;
        trial.links.push_back(k);
        if (const double v = RuleValue(c, trial); v < best) best = v, best_link = k, best_robot = -1;
      }
    if (static_cast<int>(taken.robots.size()) < max_robots)
      for (int r : robot_candidates) {
        AttackItems trial = taken;
        trial.robots.push_back(r);
        if (const double v = RuleValue(c, trial); v < best) best = v, best_robot = r, best_link = -1;
      }
    if (best_link >= 0) {
      taken.links.push_back(best_link);
      link_candidates.erase(std::find(link_candidates.begin(), link_candidates.end(), best_link));
    } else if (best_robot >= 0) {
      taken.robots.push_back(best_robot);
      robot_candidates.erase(std::find(robot_candidates.begin(), robot_candidates.end(), best_robot));
    } else {
      break;  // no candidate left
    }
  }
  std::sort(taken.links.begin(), taken.links.end());
  std::sort(taken.robots.begin(), taken.robots.end());
  return taken;
}

// A state a leader anticipates: its own link weights (those of the positions,
// each scaled by 0.5 to 1.5), one unprotected link already jammed and, when
// `lose_robot`, one robot (not protected, away from that link) already lost.
inline std::unique_ptr<State> AnticipatedState(const mas::Model& model, const State& start,
                                               unsigned seed, bool lose_robot = false,
                                               const std::set<int>& protected_robots = {}) {
  std::unique_ptr<State> state = start.Clone();
  auto& s = dynamic_cast<mas::MasState&>(*state);
  Eigen::VectorXd w = mas::LinkWeights(model, s.positions());
  for (Eigen::Index k = 0; k < w.size(); ++k)
    w(k) *= 1.0 + 0.5 * std::sin(1.7 * static_cast<double>(k) + seed);
  s.set_weights_override(w);
  int jammed = -1;
  for (int k = 0; k < static_cast<int>(model.links().size()); ++k)
    if (!model.links()[k].is_protected) {
      s.jammed().insert(k);
      jammed = k;
      break;
    }
  if (lose_robot)
    for (int r = model.num_robots() - 1; r >= 0; --r) {
      const bool on_jammed = jammed >= 0 && (model.links()[jammed].i == r || model.links()[jammed].j == r);
      if (!protected_robots.count(r) && !on_jammed) {
        s.failed().insert(r);
        break;
      }
    }
  return state;
}

}  // namespace detail

// Checks attacker plugin `name` made with parameters `params_yaml` (which
// must give it a `budget`, or its schema a default one, unless the options
// give an action_rule).
inline Failures CheckAttacker(const std::string& name, const std::string& params_yaml,
                              const AttackerKitOptions& options = {}) {
  const Registry& registry = options.registry ? *options.registry : DefaultRegistry();
  Failures failures;
  for (int i = 0; i < options.instances; ++i) {
    const unsigned seed = options.seed + static_cast<unsigned>(i);
    const std::string where = name + " on random instance " + std::to_string(seed) + ": ";
    auto fail = [&](const std::string& what) { failures.push_back(where + what); };
    try {
      auto game = MakeMasGame(registry, RandomMasModel(seed, options.uavs, options.ugvs,
                                                       options.protected_links));
      SlotSection slot;
      auto attacker = MakePlugin<Attacker>(registry, kind::kFollower, name, params_yaml, game, &slot);
      if (!options.action_rule && !slot.spec->schema.Find("budget")) {
        fail("the attacker has no `budget` parameter, which the kit needs (or give the kit "
             "its action_rule)");
        return failures;
      }
      const ActionDeclaration declaration = attacker->Properties().action;
      if (!mas::IsMasAttackDeclaration(declaration)) {
        std::string items;
        for (const auto& item : declaration.items) items += (items.empty() ? "" : ", ") + item;
        fail("it declares actions of [" + items + "] valued by rule '" + declaration.value_rule +
             "': a MAS attacker's items are \"links\" and/or \"robots\", its rule "
             "\"remaining-network\" or its own (\"\") (gig/mas/attack.h)");
        return failures;
      }
      const bool robots_declared = mas::DeclaresItem(declaration, mas::kRobotsItem);
      const bool links_declared = mas::DeclaresItem(declaration, mas::kLinksItem);
      // Its own rule: the kit cannot revalue it (nor compare it with greedy).
      const bool revalue = declaration.value_rule == mas::kRemainingNetworkRule;
      const int budget = options.action_rule ? 0 : slot.params.GetInt("budget");
      std::set<int> protected_robots;
      if (slot.spec->schema.Find("protected_robots") && slot.params.Has("protected_robots"))
        for (int r : game->ResolveRobots(slot.params, "protected_robots")) protected_robots.insert(r);
      const mas::Model& model = game->model();
      auto state = game->InitialState();
      const detail::AttackContext start = detail::ContextOf(
          model, mas::AsMas(*state), declaration, protected_robots, budget, &options.action_rule);

      const AttackResponse response = attacker->BestResponse(*state);
      if (!response.action) {
        fail("BestResponse returned no action");
        continue;
      }
      if (std::string p = detail::AttackProblem(start, response.action.get()); !p.empty()) {
        fail("BestResponse: " + p);
        continue;
      }
      const detail::AttackItems items = detail::ItemsOf(response.action.get());
      const double truth = detail::RuleValue(start, items);
      const std::string rule_says =
          robots_declared ? "λ₂ of the network that remains (removed robots gone, not isolated "
                            "vertices: gig::mas::Lambda2AfterAttack)"
                          : "λ₂ without its links";
      if (revalue && !Near(response.value, truth))
        fail("BestResponse reports λ₂ " + std::to_string(response.value) + " but its declared rule "
             "(remaining-network) gives " + std::to_string(truth) + ": " + rule_says);

      // ValueAfter is an optional capability: checked when offered.
      if (const auto* evaluation = dynamic_cast<const ActionEvaluation*>(attacker.get())) {
        const double after = evaluation->ValueAfter(*state, *response.action);
        if (revalue && !Near(after, truth))
          fail("ValueAfter of its own attack is " + std::to_string(after) + ", its declared rule gives " +
               std::to_string(truth));
        if (!revalue && !Near(after, response.value))
          fail("ValueAfter of its own attack is " + std::to_string(after) + ", its BestResponse says " +
               std::to_string(response.value));
      }

      const auto again = attacker->BestResponse(*state);
      if (!(detail::ItemsOf(again.action.get()) == items))
        fail("two BestResponse calls on the same state attack different items");

      const auto actions = attacker->Actions(*state);
      if (actions.empty()) fail("Actions() is empty");
      std::set<int> action_links, action_robots;
      bool contains_best = false;
      for (const auto& action : actions) {
        if (std::string p = detail::AttackProblem(start, action.get()); !p.empty()) {
          fail("an action of Actions(): " + p);
          break;
        }
        const detail::AttackItems these = detail::ItemsOf(action.get());
        action_links.insert(these.links.begin(), these.links.end());
        action_robots.insert(these.robots.begin(), these.robots.end());
        contains_best = contains_best || these == items;
      }
      if (!actions.empty() && !contains_best)
        fail("the best response's attack is not one of Actions()");

      if (options.claims_best_response && revalue) {
        std::vector<int> links(action_links.begin(), action_links.end());
        std::vector<int> robots(action_robots.begin(), action_robots.end());
        if (!options.greedy_over_actions) {
          links.clear(), robots.clear();
          if (links_declared)
            for (int k = 0; k < static_cast<int>(model.links().size()); ++k)
              if (!start.is_protected[k] && !start.network.removed[k]) links.push_back(k);
          if (robots_declared)
            for (int r : start.network.alive)
              if (!protected_robots.count(r)) robots.push_back(r);
        }
        // Greedy takes as many links and robots as the attacker's own attack
        // under a rule; else `budget` items of the kinds it declares.
        const int own_links = static_cast<int>(items.links.size());
        const int own_robots = static_cast<int>(items.robots.size());
        const detail::AttackItems compared =
            options.action_rule
                ? detail::GreedyAttack(start, links, robots, own_links, own_robots, own_links + own_robots)
                : detail::GreedyAttack(start, links, robots, links_declared ? budget : 0,
                                       robots_declared ? budget : 0, budget);
        bool comparable = true;
        if (options.action_rule) {
          const mas::NetworkAttack greedy_attack(compared.links, compared.robots, Json::array());
          comparable = detail::AttackProblem(start, &greedy_attack).empty();
        }
        const double greedy_value = detail::RuleValue(start, compared);
        if (comparable && truth > greedy_value + 1e-9 * std::max(1.0, std::abs(greedy_value)))
          fail("its best response leaves λ₂ " + std::to_string(truth) + ", greedy over the same " +
               (robots_declared ? (links_declared ? "links and robots" : "robots") : "links") +
               " leaves " + std::to_string(greedy_value));
      }

      // The network of an anticipated state, not of its positions.
      const std::unique_ptr<State> anticipated =
          detail::AnticipatedState(model, *state, seed, robots_declared, protected_robots);
      const detail::AttackContext there_context = detail::ContextOf(
          model, mas::AsMas(*anticipated), declaration, protected_robots, budget, &options.action_rule);
      const AttackResponse there = attacker->BestResponse(*anticipated);
      if (std::string p = detail::AttackProblem(there_context, there.action.get()); !p.empty()) {
        fail("on an anticipated state, BestResponse: " + p);
      } else if (revalue) {
        const double expected = detail::RuleValue(there_context, detail::ItemsOf(there.action.get()));
        if (!Near(there.value, expected))
          fail("on an anticipated state (the leader's weights, a link jammed" +
               std::string(robots_declared ? ", a robot lost" : "") + "), BestResponse reports λ₂ " +
               std::to_string(there.value) + " but that state's network (gig::mas::StateNetwork) " +
               "after its attack has " + std::to_string(expected) +
               ": judge the state's network, not its positions");
      }
    } catch (const std::exception& e) {
      fail(std::string("threw: ") + e.what());
    }
  }
  return failures;
}

}  // namespace gig::testing
