// The MAS connectivity game (plugin "mas-connectivity"): the model of
// multi-layer robot networks and what is recorded of a configuration.
//
// Config (section `model`):
//   weight:          {plugin: exponential-decay, ...} the link weight f
//   layers:          list of {name, altitude, min_distance, links, robots}
//                    robots: [[x, y], ...] (z is the layer's altitude);
//                    robot ids are <layer>.<k>, k from 1
//                    links: complete | none | [[a, b], ...] (a, b: k or id)
//   cross_layer:     {links: complete | none | [[id, id], ...], min_distance}
//   protected_links: [[id, id], ...] links no attacker may cut
#pragma once

#include <memory>

#include "gig/action_rules.h"
#include "gig/game.h"
#include "gig/mas/model.h"
#include "gig/mas/state.h"
#include "gig/params.h"
#include "gig/plugin.h"
#include "gig/exploration.h"
#include "gig/state_perturbation.h"
#include "gig/memory_estimate.h"
#include "gig/move_rules.h"
#include "gig/team_composition.h"

namespace gig::mas {

class GIG_API MasGame : public Game,
                        public ControlNotes,
                        public TeamComposition,
                        public Exploration,
                        public StatePerturbation,
                        public StateFromRecord,
                        public MemoryEstimate,
                        public MoveRules,
                        public ActionRules {
 public:
  explicit MasGame(std::shared_ptr<const Model> model) : model_(std::move(model)) {}

  std::unique_ptr<State> InitialState() const override;
  Json Describe(const State& state) const override;
  Json DescribeModel() const override;
  std::vector<std::pair<std::string, double>> Columns(const State& state) const override;
  std::string ValueName() const override { return "lambda2"; }
  GameLanguage Language() const override {
    return {"λ₂", "algebraic connectivity", "cut", "lambda2 under the worst anticipated attack", "robot"};
  }
  double Value(const State& state) const override;
  // One note per layer with robots no player controls (they stay fixed).
  std::vector<std::string> UncontrolledNotes(
      const std::vector<std::string>& controlled) const override;
  // The team of `gig designs`: one player controlling every robot the
  // players control, at the shortest of their periods; every other key
  // (plugin, max_move, formulation, anticipates, ...) must agree.
  Json TeamPlayer(const std::vector<Json>& players) const override;
  // `gig explore`: each robot's start moved within a disc of radius `scale`
  // in its layer's plane, keeping every minimum distance the start kept;
  // final states compared after the rigid motion of the plane (translation,
  // rotation, reflection) that aligns them best, robots matched by id.
  Json PerturbedModel(const Json& model, std::uint64_t seed, double scale) const override;
  // The robots among `parts` (ids) that can move, each displaced in the
  // plane by at most `scale`, keeping every minimum distance the state kept.
  std::unique_ptr<State> PerturbedState(const State& state, const std::vector<std::string>& parts,
                                        std::uint64_t seed, double scale) const override;
  double DistanceModuloSymmetry(const Json& step_a, const Json& step_b) const override;
  std::string Symmetries() const override;
  // The model and one λ₂ evaluation (memory_plan.h).
  MemoryPlan PlannedMemory() const override;
  // Every player's move keeps its layer's plane, the player's own robots, its
  // max_move (when its config has one) and the minimum distances
  // (move_rules.cpp).
  std::string MoveViolation(const State& before, const Move& move, const Json& player_config,
                            const std::vector<std::string>& controls) const override;
  // The state a recorded step describes (state_record.cpp).
  std::unique_ptr<State> RestoreState(const Json& record, const std::string& path) const override;
  // An attack as run.json records it: a link cut as its links' names (as
  // ever), an attack that removes robots as {links: [...], robots: [ids]}.
  Json RecordAction(const Action& action) const override;
  // "remaining-network" (gig/mas/attack.h): λ₂ of the state's network after
  // a NetworkAttack, removed robots gone.
  std::optional<double> ValueUnderRule(const std::string& rule, const State& state,
                                       const Action& action) const override;

  const Model& model() const { return *model_; }
  std::shared_ptr<const Model> shared_model() const { return model_; }

  // Robot list of a `controls` entry: a layer name or robot ids.
  // Throws ConfigError at `params.Error(key, ...)` for unknown names.
  std::vector<int> ResolveRobots(const Params& params, const std::string& key) const;

  // The JSON name of a link: ["ugv.3", "ugv.4"].
  Json LinkName(int link) const;

 private:
  std::shared_ptr<const Model> model_;
};

// Casts with a clear error when a plugin is composed with another game.
const MasGame& AsMasGame(const std::shared_ptr<const Game>& game, const std::string& plugin);

// The schema of the `model` section and the factory that parses it.
Schema MasGameSchema();
std::unique_ptr<PluginObject> CreateMasGame(const CreateContext& ctx);

}  // namespace gig::mas
