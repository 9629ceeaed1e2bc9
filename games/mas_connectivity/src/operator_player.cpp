#include "operator_player.h"

#include "gig/error.h"
#include "gig/mas/network.h"

namespace gig::mas {

OperatorPlayer::OperatorPlayer(std::shared_ptr<const Model> model, std::vector<int> controlled,
                               double max_move, Formulation formulation)
    : model_(std::move(model)),
      controlled_(std::move(controlled)),
      max_move_(max_move),
      formulation_(formulation) {
  for (int r : controlled_) ids_.push_back(model_->robot_ids()[r]);
}

Response OperatorPlayer::BestResponse(const State& state,
                                      const std::vector<std::shared_ptr<const Action>>& anticipated,
                                      Solver& solver) {
  // Robots pinned by an attack or lost are not the operator's to move.
  const MasState& ms = AsMas(state);
  std::vector<int> movable;
  std::vector<std::string> ids;
  for (size_t q = 0; q < controlled_.size(); ++q)
    if (ms.Movable(controlled_[q])) {
      movable.push_back(controlled_[q]);
      ids.push_back(ids_[q]);
    }
  const NetworkOf net = StateNetwork(*model_, ms);
  OperatorProblem problem;
  problem.model = model_.get();
  problem.positions = ms.positions();
  problem.controlled = movable;
  problem.removed_links = net.removed;
  problem.alive = net.alive;
  problem.max_move = max_move_;
  problem.formulation = formulation_;
  for (const auto& action : anticipated) {
    auto* cut = dynamic_cast<const LinkCut*>(action.get());
    if (!cut) throw Error("mas-operator can anticipate only link cuts (jamming attackers)");
    problem.attacks.push_back(cut->links());
  }
  OperatorProgram built = BuildOperatorProgram(problem);

  Response response;
  response.solve = solver.Solve(built.program);
  response.details["formulation"] = formulation_ == Formulation::kPaper ? "paper" : "linearized";
  response.details["free_dimensions"] = built.basis.cols();
  response.details["attack_blocks"] = built.attack_blocks;
  if (movable.size() < controlled_.size()) response.details["held"] = controlled_.size() - movable.size();
  Eigen::MatrixXd deltas = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(movable.size()), 3);
  if (IsUsable(response.solve.status)) {
    response.value = response.solve.y(0);
    deltas = DisplacementFromSolution(built, response.solve.y);
  }
  response.move = std::make_shared<Displacement>(movable, deltas, ids);
  return response;
}

Schema OperatorPlayer::ParamSchema() {
  Schema s;
  s.ListOfScalars("controls", ParamType::kString,
                  "the layers (by name) or robots (by id, e.g. ugv.3) this player moves")
      .Required();
  s.Double("max_move", "dᵧ: the farthest a robot may move in one update").Default(0.2).Min(0.0, true);
  s.Enum("formulation", {"paper", "linearized"},
         "paper: Q̄ᵧᵏ with the EDM constraint (facially reduced); linearized: without it")
      .Default("paper");
  return s;
}

std::unique_ptr<PluginObject> OperatorPlayer::Create(const CreateContext& ctx) {
  const MasGame& game = AsMasGame(ctx.game, "mas-operator");
  std::vector<int> robots = game.ResolveRobots(ctx.params, "controls");
  if (robots.empty()) throw ctx.params.Error("controls", "a player must control at least one robot");
  const Formulation f = ctx.params.GetString("formulation") == "paper" ? Formulation::kPaper
                                                                       : Formulation::kLinearized;
  return std::make_unique<OperatorPlayer>(game.shared_model(), robots,
                                          ctx.params.GetDouble("max_move"), f);
}

}  // namespace gig::mas
