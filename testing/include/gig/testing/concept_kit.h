// The solution-concept conformance kit, on random MAS instances with players
// of the built-in mas-operator (or options.player) and the jamming-exact
// follower (or options.attacker).
// A subgame concept (gig::SubgameConcept):
//   - responds with a move of the leader's robots only (a Displacement), with
//     and without a follower;
//   - the same state gives the same move.
// A dynamics concept (gig::DynamicsConcept), run with two players:
//   - reports step 0 first, then steps 1, 2, ... without gaps, and returns as
//     many steps as it reported;
//   - every move it reports is of a player of the game,
//     and the state it reports at step k is the state of step k−1 changed by
//     exactly the moves it reports for step k (nothing else moves anything);
//   - a player moves only at steps that are multiples of its period
//     (options.respects_periods).
//
//   gig::testing::Failures f = gig::testing::CheckConcept("nash", "{schedule: {max_steps: 4}}");
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "gig/concept.h"
#include "gig/config.h"
#include "gig/mas/state.h"
#include "gig/testing/kit.h"
#include "gig/testing/mas_fixture.h"

namespace gig::testing {

struct ConceptKitOptions {
  int instances = 2;
  unsigned seed = 31;
  std::string player = "mas-operator";
  std::string player_params = "{formulation: linearized}";  // controls are added
  std::string attacker = "jamming-exact";
  std::string attacker_params = "{budget: 1}";
  std::string subgame = "stackelberg";  // the players' subgame, for a dynamics concept
  std::string solver = "csdp";
  bool respects_periods = true;
  const Registry* registry = nullptr;
};

namespace detail {

inline std::string WithControls(const std::string& params_yaml, const std::string& layer) {
  YAML::Node node = YAML::Load(params_yaml.empty() ? "{}" : params_yaml);
  if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
  node["controls"] = YAML::Load("[" + layer + "]");
  return EmitYaml(node);
}

class StepLog : public RunObserver {
 public:
  struct Step {
    int step;
    Eigen::MatrixXd positions;
    std::vector<MoveRecord> moves;
  };
  void OnStep(int step, const State& state, const std::vector<MoveRecord>& moves) override {
    steps.push_back({step, mas::AsMas(state).positions(), moves});
  }
  std::vector<Step> steps;
};

}  // namespace detail

inline Failures CheckConcept(const std::string& name, const std::string& params_yaml,
                             const ConceptKitOptions& options = {}) {
  const Registry& registry = options.registry ? *options.registry : DefaultRegistry();
  Failures failures;
  for (int i = 0; i < options.instances; ++i) {
    const unsigned seed = options.seed + static_cast<unsigned>(i);
    const std::string where = name + " on random instance " + std::to_string(seed) + ": ";
    auto fail = [&](const std::string& what) { failures.push_back(where + what); };
    try {
      auto game = MakeMasGame(registry, RandomMasModel(seed));
      auto solver = MakePlugin<Solver>(registry, kind::kSolver, options.solver, "{}", nullptr);
      auto concept_object = MakePlugin<PluginObject>(registry, kind::kConcept, name, params_yaml, game);
      std::optional<FollowerNode> follower;
      if (!options.attacker.empty())
        follower = ComposeFollower(MakePlugin<Follower>(registry, kind::kFollower, options.attacker,
                                                        options.attacker_params, game),
                                   options.attacker);
      auto make_player = [&](const std::string& layer) {
        return MakePlugin<Player>(registry, kind::kPlayer, options.player,
                                  detail::WithControls(options.player_params, layer), game);
      };
      const std::vector<int>& ugvs = game->model().layers()[1].robots;

      if (auto subgame = std::dynamic_pointer_cast<SubgameConcept>(concept_object)) {
        auto state = game->InitialState();
        for (bool with_follower : {true, false}) {
          PlayerNode leader = ComposePlayer("leader", 1, make_player("ugv"));
          if (with_follower) leader.follower = follower;
          const bool f = leader.follower.has_value();
          const std::string with = f ? " (with a follower)" : " (without a follower)";
          const Response r = subgame->Respond(leader, *state, *solver);
          auto* d = dynamic_cast<const mas::Displacement*>(r.move.get());
          if (!d) {
            fail("the response has no Displacement move" + with);
            continue;
          }
          for (int robot : d->robots())
            if (std::find(ugvs.begin(), ugvs.end(), robot) == ugvs.end())
              fail("the response moves " + game->model().robot_ids()[robot] +
                   ", not the leader's" + with);
          const Response again = subgame->Respond(leader, *state, *solver);
          auto* d2 = dynamic_cast<const mas::Displacement*>(again.move.get());
          if (!d2 || d2->robots() != d->robots() || (d2->deltas() - d->deltas()).norm() > 1e-9)
            fail("two responses to the same state differ" + with);
        }
      } else if (auto dynamics = std::dynamic_pointer_cast<DynamicsConcept>(concept_object)) {
        std::vector<PlayerNode> players;
        const char* layers[2] = {"uav", "ugv"};
        for (int p = 0; p < 2; ++p) {
          players.push_back(ComposePlayer(std::string("P") + layers[p], p + 1, make_player(layers[p])));
          players[p].subgame = MakePlugin<SubgameConcept>(registry, kind::kConcept,
                                                          options.subgame, "{}", game);
          players[p].follower = follower;
        }
        auto state = game->InitialState();
        detail::StepLog log;
        const RunOutcome outcome = dynamics->Run(players, *state, *solver, EventSchedule{}, log);
        if (log.steps.empty() || log.steps[0].step != 0) {
          fail("the first step reported is not step 0");
          continue;
        }
        if (!log.steps[0].positions.isApprox(mas::AsMas(*game->InitialState()).positions()))
          fail("step 0 is not the initial state");
        if (outcome.steps != static_cast<int>(log.steps.size()) - 1)
          fail("it returned " + std::to_string(outcome.steps) + " steps and reported " +
               std::to_string(log.steps.size() - 1));
        for (std::size_t k = 1; k < log.steps.size(); ++k) {
          const auto& step = log.steps[k];
          const std::string at = "step " + std::to_string(step.step) + ": ";
          if (step.step != static_cast<int>(k)) fail(at + "expected step " + std::to_string(k));
          mas::MasState expected(log.steps[k - 1].positions);
          for (const MoveRecord& m : step.moves) {
            int index = -1;
            for (int p = 0; p < 2; ++p)
              if (players[p].name == m.player) index = p;
            if (index < 0) {
              fail(at + "a move of unknown player '" + m.player + "'");
              continue;
            }
            if (options.respects_periods && !m.skipped && step.step % players[index].period != 0)
              fail(at + m.player + " moved, its period is " +
                   std::to_string(players[index].period));
            if (!m.skipped && m.response.move) m.response.move->ApplyTo(expected);
          }
          if ((expected.positions() - step.positions).cwiseAbs().maxCoeff() > 1e-12)
            fail(at + "the state is not the previous one changed by the reported moves");
        }
        if (!log.steps.empty() &&
            (log.steps.back().positions - mas::AsMas(*state).positions()).cwiseAbs().maxCoeff() > 0)
          fail("the state after the run is not the last state reported");
      } else {
        fail("made an object that is neither a SubgameConcept nor a DynamicsConcept");
      }
    } catch (const std::exception& e) {
      fail(std::string("threw: ") + e.what());
    }
  }
  return failures;
}

}  // namespace gig::testing
