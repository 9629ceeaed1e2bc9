// The player conformance kit: what every player of the MAS game must
// satisfy, on random instances, with and without anticipated attacks.
//   - the response has a move, a Displacement of robots the player controls
//     (its `controls` parameter, when it has one), no robot twice;
//   - applied, the move changes no altitude and no robot it does not control;
//   - each robot moves at most `max_move` (when the player has that parameter);
//   - every minimum distance (ρ_γ in a layer, ρ₁₂ across) holds afterwards at
//     the true positions;
//   - a response whose solve is not usable is "stay" (size 0); a usable one
//     has a finite value;
//   - the same state gives the same move.
//
//   gig::testing::Failures f = gig::testing::CheckPlayer("mas-operator", "{controls: [ugv]}");
#pragma once

#include <optional>
#include <set>
#include <string>

#include "gig/attacker.h"
#include "gig/player.h"
#include "gig/mas/state.h"
#include "gig/testing/kit.h"
#include "gig/testing/mas_fixture.h"

namespace gig::testing {

struct PlayerKitOptions {
  int instances = 3;
  unsigned seed = 11;
  int uavs = 3, ugvs = 3;
  int protected_links = 1;
  // The anticipated actions come from this attacker's Actions() ("" = none);
  // each instance is also checked with no anticipation.
  std::string attacker = "jamming-exact";
  std::string attacker_params = "{budget: 1}";
  std::string solver = "csdp";
  std::string solver_params = "{}";
  double tolerance = 1e-6;  // relative, on distances and move lengths
  const Registry* registry = nullptr;
};

inline Failures CheckPlayer(const std::string& name, const std::string& params_yaml,
                            const PlayerKitOptions& options = {}) {
  const Registry& registry = options.registry ? *options.registry : DefaultRegistry();
  const double tol = options.tolerance;
  Failures failures;
  for (int i = 0; i < options.instances; ++i) {
    const unsigned seed = options.seed + static_cast<unsigned>(i);
    try {
      auto game = MakeMasGame(registry, RandomMasModel(seed, options.uavs, options.ugvs,
                                                       options.protected_links));
      const mas::Model& model = game->model();
      SlotSection slot;
      auto player = MakePlugin<Player>(registry, kind::kPlayer, name, params_yaml, game, &slot);
      auto solver = MakePlugin<Solver>(registry, kind::kSolver, options.solver,
                                       options.solver_params, nullptr);
      std::set<int> controlled;
      if (slot.spec->schema.Find("controls"))
        for (int r : game->ResolveRobots(slot.params, "controls")) controlled.insert(r);
      std::optional<double> max_move;
      if (slot.spec->schema.Find("max_move")) max_move = slot.params.GetDouble("max_move");

      std::vector<std::vector<std::shared_ptr<const Action>>> anticipations(1);
      if (!options.attacker.empty())
        anticipations.push_back(MakePlugin<Attacker>(registry, kind::kFollower, options.attacker,
                                                     options.attacker_params, game)
                                    ->Actions(*game->InitialState()));
      for (std::size_t a = 0; a < anticipations.size(); ++a) {
        const std::string where = name + " on random instance " + std::to_string(seed) +
                                  (a == 0 ? " (no anticipation)" : " (anticipating " +
                                                                       options.attacker + ")") +
                                  ": ";
        auto fail = [&](const std::string& what) { failures.push_back(where + what); };
        auto state = game->InitialState();
        const Eigen::MatrixXd before = mas::AsMas(*state).positions();
        const Response response = player->BestResponse(*state, anticipations[a], *solver);
        if (!response.move) {
          fail("the response has no move (an empty move means stay)");
          continue;
        }
        auto* displacement = dynamic_cast<const mas::Displacement*>(response.move.get());
        if (!displacement) {
          fail("the move is not a gig::mas::Displacement");
          continue;
        }
        std::set<int> moved;
        for (int r : displacement->robots()) {
          if (!moved.insert(r).second) fail("robot " + model.robot_ids()[r] + " appears twice");
          if (!controlled.empty() && !controlled.count(r))
            fail("it moves robot " + model.robot_ids()[r] + ", which it does not control");
        }
        auto after_state = state->Clone();
        response.move->ApplyTo(*after_state);
        const Eigen::MatrixXd after = mas::AsMas(*after_state).positions();
        for (int r = 0; r < model.num_robots(); ++r) {
          const double step = (after.row(r) - before.row(r)).norm();
          if (after(r, 2) != before(r, 2)) fail("robot " + model.robot_ids()[r] + " changed altitude");
          if (!moved.count(r) && step != 0.0)
            fail("robot " + model.robot_ids()[r] + " is not in the move but moved");
          if (max_move && step > *max_move * (1 + tol) + 1e-12)
            fail("robot " + model.robot_ids()[r] + " moved " + std::to_string(step) +
                 " > max_move " + std::to_string(*max_move));
        }
        for (int p = 0; p < model.num_robots(); ++p)
          for (int q = p + 1; q < model.num_robots(); ++q) {
            const double rho = model.MinDistance(p, q);
            const double d = (after.row(p) - after.row(q)).norm();
            if (d < rho * (1 - tol))
              fail(model.robot_ids()[p] + " and " + model.robot_ids()[q] + " end " +
                   std::to_string(d) + " apart, the minimum is " + std::to_string(rho));
          }
        if (!IsUsable(response.solve.status) && response.move->Size() != 0.0)
          fail(std::string("the solve was not usable (") + ToString(response.solve.status) +
               ") but the move is not stay");
        if (IsUsable(response.solve.status) && !std::isfinite(response.value))
          fail("a usable solve with a value that is not finite");
        const Response again = player->BestResponse(*state, anticipations[a], *solver);
        auto* second = dynamic_cast<const mas::Displacement*>(again.move.get());
        const bool same = second && second->robots() == displacement->robots() &&
                          (second->deltas() - displacement->deltas()).norm() <= 1e-9;
        if (!same) fail("two responses to the same state differ");
      }
    } catch (const std::exception& e) {
      failures.push_back(name + " on random instance " + std::to_string(seed) +
                         ": threw: " + e.what());
    }
  }
  return failures;
}

}  // namespace gig::testing
