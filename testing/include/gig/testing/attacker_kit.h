// The attacker conformance kit: what every jamming attacker of the MAS game
// must satisfy, checked on random instances (kit.h's RandomMasModel).
//   - BestResponse returns a link cut of exactly `budget` distinct links of
//     the model, none of them protected;
//   - the value it reports is λ₂ of the network without those links;
//   - every action of Actions() is such a cut, and the best response's cut is
//     one of them;
//   - the same state gives the same response (seeded attackers included);
//   - ValueAfter(state, cut), where the attacker implements it, is λ₂
//     without that cut;
//   - when the attacker claims to best-respond (options.claims_best_response),
//     its λ₂ is no higher than greedy's: cutting, one at a time, the link
//     whose loss lowers λ₂ most, among every unprotected link (or, with
//     options.greedy_over_actions, among the links of its Actions(), for an
//     attacker whose parameters restrict what it may cut).
//
//   gig::testing::Failures f = gig::testing::CheckAttacker("jamming-exact", "{budget: 2}");
#pragma once

#include <algorithm>
#include <limits>
#include <set>
#include <string>

#include "gig/attacker.h"
#include "gig/mas/state.h"
#include "gig/testing/kit.h"
#include "gig/testing/mas_fixture.h"

namespace gig::testing {

struct AttackerKitOptions {
  int instances = 4;                  // random models checked
  unsigned seed = 1;                  // of the first one
  int uavs = 3, ugvs = 3;             // robots per layer
  int protected_links = 2;
  bool claims_best_response = true;   // compare against greedy
  bool greedy_over_actions = false;   // greedy among its Actions()' links only
  const Registry* registry = nullptr;  // null: DefaultRegistry()
};

namespace detail {

// Greedy: `budget` times, cut the link of `candidates` whose loss lowers λ₂ most.
inline double GreedyAttackValue(const mas::Model& model, const Eigen::MatrixXd& x,
                                std::vector<int> candidates, int budget) {
  std::vector<int> cut;
  double value = Lambda2Without(model, x, cut);
  for (int round = 0; round < budget && !candidates.empty(); ++round) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_at = 0;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      cut.push_back(candidates[c]);
      const double v = Lambda2Without(model, x, cut);
      cut.pop_back();
      if (v < best) best = v, best_at = c;
    }
    cut.push_back(candidates[best_at]);
    candidates.erase(candidates.begin() + static_cast<long>(best_at));
    value = best;
  }
  return value;
}

// Why `action` is not a valid cut of `budget` links (empty: it is).
inline std::string CutProblem(const mas::Model& model, const Action* action, int budget) {
  auto* cut = dynamic_cast<const mas::LinkCut*>(action);
  if (!cut) return "the action is not a link cut (gig::mas::LinkCut)";
  std::set<int> distinct;
  for (int k : cut->links()) {
    if (k < 0 || k >= static_cast<int>(model.links().size()))
      return "link index " + std::to_string(k) + " is not a link of the model";
    if (model.links()[k].is_protected)
      return "it cuts protected link " + model.robot_ids()[model.links()[k].i] + "–" +
             model.robot_ids()[model.links()[k].j];
    if (!distinct.insert(k).second) return "it cuts link " + std::to_string(k) + " twice";
  }
  if (static_cast<int>(distinct.size()) != budget)
    return "it cuts " + std::to_string(distinct.size()) + " links, the budget is " +
           std::to_string(budget);
  return "";
}

inline std::vector<int> SortedLinks(const Action* action) {
  auto* cut = dynamic_cast<const mas::LinkCut*>(action);
  std::vector<int> links = cut ? cut->links() : std::vector<int>{};
  std::sort(links.begin(), links.end());
  return links;
}

}  // namespace detail

// Checks attacker plugin `name` made with parameters `params_yaml` (which
// must give it a `budget`, or its schema a default one).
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
      if (!slot.spec->schema.Find("budget")) {
        fail("the attacker has no `budget` parameter, which the kit needs");
        return failures;
      }
      const int budget = slot.params.GetInt("budget");
      const mas::Model& model = game->model();
      auto state = game->InitialState();
      const Eigen::MatrixXd& x = mas::AsMas(*state).positions();

      const AttackResponse response = attacker->BestResponse(*state);
      if (!response.action) {
        fail("BestResponse returned no action");
        continue;
      }
      if (std::string p = detail::CutProblem(model, response.action.get(), budget); !p.empty()) {
        fail("BestResponse: " + p);
        continue;
      }
      const std::vector<int> links = detail::SortedLinks(response.action.get());
      const double truth = Lambda2Without(model, x, links);
      if (!Near(response.value, truth))
        fail("BestResponse reports λ₂ " + std::to_string(response.value) +
             " but λ₂ without its links is " + std::to_string(truth));

      // ValueAfter is an optional capability: checked when offered.
      if (const auto* evaluation = dynamic_cast<const ActionEvaluation*>(attacker.get())) {
        const double after = evaluation->ValueAfter(*state, *response.action);
        if (!Near(after, truth))
          fail("ValueAfter of its own cut is " + std::to_string(after) + ", λ₂ without it is " +
               std::to_string(truth));
      }

      const auto again = attacker->BestResponse(*state);
      if (detail::SortedLinks(again.action.get()) != links)
        fail("two BestResponse calls on the same state cut different links");

      const auto actions = attacker->Actions(*state);
      if (actions.empty()) fail("Actions() is empty");
      std::set<int> action_links;
      bool contains_best = false;
      for (const auto& action : actions) {
        if (std::string p = detail::CutProblem(model, action.get(), budget); !p.empty()) {
          fail("an action of Actions(): " + p);
          break;
        }
        const std::vector<int> these = detail::SortedLinks(action.get());
        action_links.insert(these.begin(), these.end());
        contains_best = contains_best || these == links;
      }
      if (!actions.empty() && !contains_best)
        fail("the best response's cut is not one of Actions()");

      if (options.claims_best_response) {
        std::vector<int> candidates(action_links.begin(), action_links.end());
        if (!options.greedy_over_actions) {
          candidates.clear();
          for (int k = 0; k < static_cast<int>(model.links().size()); ++k)
            if (!model.links()[k].is_protected) candidates.push_back(k);
        }
        const double greedy = detail::GreedyAttackValue(model, x, candidates, budget);
        if (truth > greedy + 1e-9 * std::max(1.0, std::abs(greedy)))
          fail("its best response leaves λ₂ " + std::to_string(truth) +
               ", greedy over the same links leaves " + std::to_string(greedy));
      }
    } catch (const std::exception& e) {
      fail(std::string("threw: ") + e.what());
    }
  }
  return failures;
}

}  // namespace gig::testing
