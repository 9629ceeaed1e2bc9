// Conformance of a follower plugin of any game family, on instances of that
// family's fixture (kit.h's GameFixture: MasFixture, MarketsFixture, ...).
// The rules every follower must keep, whatever its game:
//   - its declared properties agree with the capabilities it implements
//     (finite_actions with FiniteActionSet, reaction with ReactionFunction);
//   - its best response is deterministic (the same state, the same action
//     and value) and its value is a finite number;
//   - with finite actions: it has at least one, and its best response is one
//     of them;
//   - with ActionEvaluation: the value after its own action is its value;
//   - declaring zero-sum and exact, with finite actions and ActionEvaluation:
//     no action leaves the leader's value lower (its reply is the minimum);
//   - with a reaction: the reaction is an action (not null).
// Use:
//   gig::testing::Failures f =
//       gig::testing::CheckFollower(gig::testing::MasFixture(), "jamming-exact", "{budget: 2}");
#pragma once

#include <cmath>
#include <string>

#include "gig/follower.h"
#include "gig/testing/kit.h"

namespace gig::testing {

struct FollowerKitOptions {
  int instances = 4;
  unsigned seed = 1;
  const Registry* registry = nullptr;  // null: DefaultRegistry()
  double tolerance = 1e-9;             // relative, for values that must agree
};

inline Failures CheckFollower(const GameFixture& fixture, const std::string& name,
                              const std::string& params_yaml,
                              const FollowerKitOptions& options = {}) {
  const Registry& registry = options.registry ? *options.registry : DefaultRegistry();
  Failures failures;
  for (int i = 0; i < options.instances; ++i) {
    const unsigned seed = options.seed + static_cast<unsigned>(i);
    const std::string where = name + " on " + fixture.name() + " " + std::to_string(seed) + ": ";
    auto fail = [&](const std::string& what) { failures.push_back(where + what); };
    try {
      auto game = fixture.MakeGame(registry, seed);
      auto object = MakePlugin<Follower>(registry, kind::kFollower, name, params_yaml, game);
      FollowerNode node;
      try {
        node = ComposeFollower(object, name);
      } catch (const PluginError& e) {
        fail(e.what());
        continue;
      }
      const std::unique_ptr<State> state = fixture.MakeState(*game, seed);
      const FollowerResponse reply = object->BestResponse(*state);
      const FollowerResponse again = object->BestResponse(*state);
      const Json action = reply.action ? reply.action->ToJson() : Json();
      if (!std::isfinite(reply.value)) fail("its value is not a finite number");
      if ((again.action ? again.action->ToJson() : Json()) != action ||
          !Near(again.value, reply.value, options.tolerance))
        fail("two best responses to the same state differ");

      if (node.action_set) {
        const auto actions = node.action_set->Actions(*state);
        if (actions.empty()) fail("it declares finite actions but lists none");
        bool listed = false;
        for (const auto& a : actions) listed = listed || (a && a->ToJson() == action);
        if (!actions.empty() && !listed)
          fail("its best response " + action.dump() + " is not one of the actions it lists");
        if (node.evaluation && reply.action) {
          const double own = node.evaluation->ValueAfter(*state, *reply.action);
          if (!Near(own, reply.value, options.tolerance))
            fail("the value after its own action is " + std::to_string(own) +
                 ", its best response says " + std::to_string(reply.value));
          if (node.properties.minimises_leader_value && node.properties.exact)
            for (const auto& a : actions) {
              const double v = node.evaluation->ValueAfter(*state, *a);
              if (v < reply.value - options.tolerance * std::max(1.0, std::abs(reply.value))) {
                fail("it declares an exact zero-sum reply (" + std::to_string(reply.value) +
                     ") but action " + a->ToJson().dump() + " leaves " + std::to_string(v));
                break;
              }
            }
        }
      }
      if (node.reaction && !node.reaction->Reaction(*state)) fail("its reaction is null");
    } catch (const std::exception& e) {
      fail(std::string("threw: ") + e.what());
    }
  }
  return failures;
}

}  // namespace gig::testing
