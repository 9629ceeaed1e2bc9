#include "operator_player.h"

#include <algorithm>

#include "gig/error.h"
#include "gig/memory_estimate.h"
#include "gig/mas/attack.h"
#include "gig/mas/attack_scenarios.h"
#include "gig/mas/network.h"
#include "gig/mas/operator_program.h"
#include "gig/slot.h"

namespace gig::mas {

namespace {
// A robust value (α, a lower bound on λ₂ under every anticipated attack) at
// most this is 0 to the interior-point solver's accuracy.
constexpr double kDegenerateRobustValue = 1e-7;
// A pair closer than ρ by more than this triggers restoration (the restored
// positions are ρ·(1 + kRestorationMargin)^½ apart, comfortably above).
constexpr double kRestorationTrigger = 1e-9;
}  // namespace

OperatorPlayer::OperatorPlayer(std::shared_ptr<const Model> model, std::vector<int> controlled,
                               double max_move, Formulation formulation,
                               std::shared_ptr<NonlinearSolver> restore_solver)
    : model_(std::move(model)),
      controlled_(std::move(controlled)),
      max_move_(max_move),
      formulation_(formulation),
      distance_rows_(CountDistanceRows(*model_, model_->initial_positions(), controlled_, max_move)),
      restore_solver_(std::move(restore_solver)) {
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
  // A violated minimum distance is restored first (recovery: restore), by
  // the robots the operator may move.
  if (restore_solver_) {
    const double shortfall = MinDistanceShortfall(*model_, ms.positions(), movable);
    if (shortfall > kRestorationTrigger)
      return RestorationResponse(ms.positions(), shortfall, movable, ids);
  }
  OperatorProblem problem;
  problem.model = model_.get();
  problem.positions = ms.positions();
  problem.controlled = movable;
  problem.removed_links = net.removed;
  problem.alive = net.alive;
  problem.max_move = max_move_;
  problem.formulation = formulation_;
  // A scenario set (a follower's reaction, e.g. random failures): the
  // sample-average program, one α_s per scenario (operator_program.h).
  if (anticipated.size() == 1)
    if (auto* set = dynamic_cast<const AttackScenarioSet*>(anticipated.front().get())) {
      for (const auto& scenario : set->scenarios())
        problem.attacks.emplace_back(scenario->links(), scenario->robots());
      problem.scenarios = {set->weights(), set->tail()};
    }
  // A cut of a link protected in this state cannot happen (a designer may
  // have hardened it since the attack was anticipated, e.g. in a warm start).
  for (const auto& action : anticipated) {
    if (!problem.scenarios.weights.empty()) break;
    auto* attack = dynamic_cast<const NetworkAttack*>(action.get());
    if (!attack)
      throw Error("mas-operator can anticipate only attacks on the network (links cut, robots "
                  "removed: gig::mas::NetworkAttack), or one weighted set of them "
                  "(gig::mas::AttackScenarioSet)");
    if (std::none_of(attack->links().begin(), attack->links().end(),
                     [&](int k) { return net.is_protected[static_cast<std::size_t>(k)]; }))
      problem.attacks.emplace_back(attack->links(), attack->robots());
  }
  const OperatorProgram& built = ProgramFor(problem);

  Response response;
  response.solve = AsConic(solver).Solve(built.program);
  response.details["formulation"] = formulation_ == Formulation::kPaper ? "paper" : "linearized";
  response.details["free_dimensions"] = built.basis.cols();
  response.details["attack_blocks"] = built.attack_blocks;
  const bool scenario_set = !problem.scenarios.weights.empty();
  if (scenario_set)
    response.details["objective"] = problem.scenarios.tail < 1.0 ? "cvar" : "expected";
  if (movable.size() < controlled_.size()) response.details["held"] = controlled_.size() - movable.size();
  Eigen::MatrixXd deltas = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(movable.size()), 3);
  if (IsUsable(response.solve.status)) {
    response.value = scenario_set ? built.ValueAt(response.solve.y) : response.solve.y(0);
    // Robust λ₂ at 0 (to the solver's tolerance): the anticipated attacks
    // disconnect the network whatever the move, so all moves are equally bad
    // and the one returned is the solver's arbitrary choice. Said per solve;
    // `gig run` warns when it holds at every solve (details.degenerate).
    if (!problem.attacks.empty() && response.value <= kDegenerateRobustValue)
      response.details["degenerate"] =
          scenario_set
              ? std::string("the anticipated failure patterns disconnect the network whatever its "
                            "robots do (the anticipated ") +
                    (problem.scenarios.tail < 1.0 ? "CVaR" : "expectation") +
                    " of λ₂ ≤ 1e-7); lower the probability of failure or protect links"
              : "the anticipated attacks disconnect the network whatever its robots do (robust "
                "λ₂ ≤ 1e-7); lower the attacker's budget or protect links";
    deltas = DisplacementFromSolution(built, response.solve.y);
    // The solver keeps ‖δᵢ‖ ≤ dᵧ only to its tolerance (about 1e-7 over);
    // scaling such a row back onto the ball makes the move limit exact.
    for (Eigen::Index q = 0; q < deltas.rows(); ++q) {
      const double norm = deltas.row(q).norm();
      if (norm > max_move_) deltas.row(q) *= max_move_ / norm;
    }
  }
  response.move = std::make_shared<Displacement>(movable, deltas, ids);
  return response;
}

namespace {

// Same state, same player: the program's state part can be kept.
bool SameStatePart(const OperatorProblem& a, const OperatorProblem& b) {
  // A scenario objective fixes its number of attacks: never extended.
  if (!a.scenarios.weights.empty() || !b.scenarios.weights.empty()) return false;
  return a.positions.rows() == b.positions.rows() && a.positions == b.positions &&
         a.controlled == b.controlled && a.max_move == b.max_move &&
         a.formulation == b.formulation && a.removed_links == b.removed_links && a.alive == b.alive;
}

// `prefix` (nonempty) is where `attacks` starts.
bool StartsWith(const std::vector<AnticipatedAttack>& attacks,
                const std::vector<AnticipatedAttack>& prefix) {
  return !prefix.empty() && prefix.size() <= attacks.size() &&
         std::equal(prefix.begin(), prefix.end(), attacks.begin());
}

}  // namespace

const OperatorProgram& OperatorPlayer::ProgramFor(const OperatorProblem& problem) {
  // Scenario generation asks again from the same state with one attack more:
  // extend the program of the last call instead of building it again.
  if (!cached_ || !SameStatePart(cached_problem_, problem) ||
      !StartsWith(problem.attacks, cached_problem_.attacks)) {
    cached_ = std::make_unique<OperatorProgramBuilder>(problem);
    cached_problem_ = problem;
    cached_problem_.attacks.clear();
    if (problem.attacks.empty()) cached_->AddAttack({});  // one block for no attack; not extended
  }
  for (size_t k = cached_problem_.attacks.size(); k < problem.attacks.size(); ++k) {
    cached_->AddAttack(problem.attacks[k]);
    cached_problem_.attacks.push_back(problem.attacks[k]);
  }
  return cached_->built();
}

MemoryPlan OperatorPlayer::PlannedMemory() const {
  return OperatorMemory(SizeOf(*model_), static_cast<long>(controlled_.size()), formulation_,
                        distance_rows_);
}

ProgramShape OperatorPlayer::LargestProgram() const {
  return OperatorProgramShape(SizeOf(*model_), static_cast<long>(controlled_.size()), formulation_,
                              distance_rows_);
}

std::optional<std::string> OperatorPlayer::CannotAnticipate(
    const FollowerProperties& follower) const {
  const ActionDeclaration& d = follower.action;
  if (IsMasAttackDeclaration(d) && d.value_rule == kRemainingNetworkRule) return std::nullopt;
  // A follower of its own value (a risk measure over attacks, e.g. random
  // failures) is anticipated through its reaction, a weighted scenario set
  // (gig/mas/attack_scenarios.h); BestResponse refuses any other reaction.
  if (IsMasAttackDeclaration(d) && d.value_rule.empty() && follower.reaction) return std::nullopt;
  std::string items;
  for (const std::string& item : d.items) items += (items.empty() ? "\"" : ", \"") + item + "\"";
  return "mas-operator anticipates attacks on the network, whose actions are links and/or "
         "robots (items \"links\", \"robots\") valued by λ₂ of the network that remains (value "
         "rule \"remaining-network\", gig/mas/attack.h); this follower declares items [" +
         items + "] and value rule \"" + d.value_rule +
         "\" (FollowerProperties::action)" +
         (IsMasAttackDeclaration(d) && d.value_rule.empty()
              ? std::string(" and offers no reaction: a follower of its own value is anticipated "
                            "through its reaction, a weighted set of attack scenarios "
                            "(gig/mas/attack_scenarios.h)")
              : std::string(": declare what its actions are, or anticipate it another way"));
}

std::unique_ptr<State> OperatorPlayer::AnticipatedState(const State& state,
                                                        const Response& response) const {
  const MasState& now = AsMas(state);
  auto next = std::make_unique<MasState>(now);
  auto* move = dynamic_cast<const Displacement*>(response.move.get());
  if (!move) return next;
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(now.positions().rows(), 3);
  for (size_t k = 0; k < move->robots().size(); ++k)
    full.row(move->robots()[k]) = move->deltas().row(static_cast<Eigen::Index>(k));
  next->set_weights_override(LinearisedWeights(*model_, now.positions(), full));
  move->ApplyTo(*next);
  return next;
}

double OperatorPlayer::ValueAt(const State& state, const FollowerResponse* reply) const {
  // A follower anticipated by an operator is an attacker: its reply's value
  // is λ₂ after its cut, on this state's weights.
  return reply ? reply->value : Lambda2(*model_, AsMas(state));
}

Response OperatorPlayer::RestorationResponse(const Eigen::MatrixXd& positions, double shortfall,
                                             const std::vector<int>& movable,
                                             const std::vector<std::string>& ids) {
  RestorationProblem problem{model_.get(), positions, movable, max_move_};
  const Restoration r = Restore(problem, *restore_solver_);
  Response response;
  response.solve = r.solve;
  response.value = IsUsable(r.solve.status) ? r.solve.objective : 0.0;  // Σ‖δ‖²
  response.details["recovery"] = "restore";
  response.robust = false;
  response.details["shortfall"] = shortfall;  // the worst ρ − ‖xᵢ − xⱼ‖ before
  response.move = std::make_shared<Displacement>(movable, r.displacement, ids);
  return response;
}

Schema OperatorPlayer::ParamSchema() {
  Schema s;
  s.ListOfScalars("controls", ParamType::kString,
                  "the layers (by name) or robots (by id, e.g. ugv.3) this player moves")
      .Required()
      .AsName();
  s.Double("max_move", "dᵧ: the farthest a robot may move in one update").Default(0.2).Min(0.0, true).Max(kMaxCoordinate);
  s.Enum("formulation", {"paper", "linearized"},
         "paper: Q̄ᵧᵏ with the EDM constraint (facially reduced; can freeze a player whose fixed "
         "robots span 3-D); linearized: without it, works for every network")
      .Default("linearized");
  s.Enum("recovery", {"relax", "restore"},
         "when its robots violate a minimum distance: relax = the SDP as usual; restore = "
         "first the least exact move that restores every distance (an NLP)")
      .Default("relax");
  // Not a Slot: validated (and its plugin required) only with recovery: restore.
  s.Any("restore_solver", "the NLP solver of recovery: restore, {plugin: ipopt, ...}")
      .DefaultNode(YAML::Load("{plugin: ipopt}"));
  return s;
}

std::unique_ptr<PluginObject> OperatorPlayer::Create(const CreateContext& ctx) {
  const MasGame& game = AsMasGame(ctx.game, "mas-operator");
  std::vector<int> robots = game.ResolveRobots(ctx.params, "controls");
  if (robots.empty()) throw ctx.params.Error("controls", "a player must control at least one robot");
  const Formulation f = ctx.params.GetString("formulation") == "paper" ? Formulation::kPaper
                                                                       : Formulation::kLinearized;
  std::shared_ptr<NonlinearSolver> restore_solver;
  if (ctx.params.GetString("recovery") == "restore") {
    if (!ctx.registry) throw PluginError("mas-operator needs the registry to create its solver");
    const std::string path = JoinPath(ctx.params.path(), "restore_solver");
    SlotSection slot = ValidateSlot(*ctx.registry, kind::kSolver, ctx.params.Raw("restore_solver"),
                                    path, ctx.params.source());
    restore_solver = std::dynamic_pointer_cast<NonlinearSolver>(
        CreateFromSlot<Solver>(*ctx.registry, kind::kSolver, slot, nullptr));
    if (!restore_solver)
      throw ConfigError(path + ".plugin",
                        "'" + slot.spec->name +
                            "' is a conic solver; restoration solves a nonlinear program: name "
                            "a nonlinear solver, e.g. {plugin: ipopt}",
                        LineOf(ctx.params.Raw("restore_solver")), ctx.params.source().file);
  }
  auto player = std::make_unique<OperatorPlayer>(game.shared_model(), robots,
                                                 ctx.params.GetDouble("max_move"), f,
                                                 std::move(restore_solver));
  // Its own program must fit before anything of it is built (the EDM
  // reduction below is dense in the robots); the whole tree is checked at
  // composition.
  RequireMemory(player->PlannedMemory(), JoinPath(ctx.params.path(), "controls"),
                LineOf(ctx.params.Raw("controls")), ctx.params.source().file);
  // Under `paper` the EDM constraint can leave no move at all (docs/model.md
  // §3, §11); such a run "converges" at once, which looks like a result.
  if (f == Formulation::kPaper &&
      ReduceEdm(game.model().initial_positions(), robots).basis.cols() == 0)
    player->AddNote(
        "warning: cannot move from the start: under formulation: paper the EDM constraint "
        "leaves its robots no free dimension (the robots it sees as fixed span 3-D, "
        "docs/model.md §3 and §11); use formulation: linearized (" +
        JoinPath(ctx.params.path(), "formulation") + ")");
  return player;
}

}  // namespace gig::mas
