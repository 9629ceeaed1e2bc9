// The layer operator (plugin "mas-operator"): moves the robots it controls to
// maximise λ₂ robustly against the anticipated attacks, by solving the
// paper's problem Q̄ᵧᵏ (eq. ap2) as the SDP of operator_program.h.
//
// It anticipates any attack on the network (NetworkAttack, state.h): links
// cut and robots removed, each attack one LMI over the robots that remain.
// A follower's reaction that is a weighted set of such attacks (random
// failures: AttackScenarioSet) it anticipates by its expectation or CVaR,
// one LMI and one α_s per scenario (docs/model.md §21).
//
// Parameters: controls (layers or robot ids), max_move (dᵧ), formulation
// (paper: with the EDM constraint, facially reduced; linearized: without),
// recovery (what to do when the current positions violate a minimum distance
// involving its robots: relax, or restore = the exact restoration move of
// restoration.h, solved by restore_solver).
#pragma once

#include "gig/mas/mas_game.h"
#include "gig/mas/memory_plan.h"
#include "gig/mas/operator_program.h"
#include "gig/mas/restoration.h"
#include "gig/follower_check.h"
#include "gig/player.h"
#include "gig/program_memory.h"

namespace gig::mas {

class OperatorPlayer : public Player,
                       public StateControl,
                       public AnticipationModel,
                       public CertifiableValue,
                       public PlayerNotes,
                       public MemoryEstimate,
                       public ProgramShapeEstimate,
                       public FollowerCheck {
 public:
  OperatorPlayer(std::shared_ptr<const Model> model, std::vector<int> controlled, double max_move,
                 Formulation formulation,
                 std::shared_ptr<NonlinearSolver> restore_solver = nullptr);
  // Action sets (attacks, by the robust program) and reactions (one weighted
  // set of attack scenarios, gig/mas/attack_scenarios.h, by the sample-average
  // program).
  PlayerProperties Properties() const override {
    PlayerProperties p;
    p.anticipates_reactions = true;
    return p;
  }
  Response BestResponse(const State& state,
                        const std::vector<std::shared_ptr<const Action>>& anticipated,
                        Solver& solver) override;
  // The positions after the move with the linearised weights its SDP uses.
  std::unique_ptr<State> AnticipatedState(const State& state,
                                          const Response& response) const override;
  std::vector<std::string> Controls() const override { return ids_; }
  // λ₂ of the state's network (its weights: exact, or the linearised ones of
  // an anticipated state) after the follower's cut: the reply's value.
  double ValueAt(const State& state, const FollowerResponse* reply) const override;
  // A warning when it cannot move from the start (formulation paper with
  // fixed robots spanning 3-D): set by Create.
  std::vector<std::string> Notes() const override { return notes_; }
  void AddNote(std::string note) { notes_.push_back(std::move(note)); }
  // Its program at the first scenario round, kept between its turns
  // (memory_plan.h); the solver plans its own copies of it for the shape
  // LargestProgram describes (gig/program_memory.h).
  MemoryPlan PlannedMemory() const override;
  ProgramShape LargestProgram() const override;
  // Its program anticipates attacks on the network (gig/mas/attack.h): a
  // follower must declare links and/or robots, valued by the network that
  // remains, or of its own value and offering a reaction (a scenario set);
  // anything else would be read as a cut it is not.
  std::optional<std::string> CannotAnticipate(const FollowerProperties& follower) const override;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const Model> model_;
  std::vector<int> controlled_;
  std::vector<std::string> ids_;
  std::vector<std::string> notes_;
  double max_move_;
  Formulation formulation_;
  double distance_rows_;  // its program's minimum-distance rows at the start
  std::shared_ptr<NonlinearSolver> restore_solver_;  // null: recovery relax

  // The program for `problem`: the last one extended by the attacks added
  // since, when only attacks were added (scenario generation), else new.
  const OperatorProgram& ProgramFor(const OperatorProblem& problem);
  std::unique_ptr<OperatorProgramBuilder> cached_;
  OperatorProblem cached_problem_;  // what cached_ was built for, its attacks as added

  Response RestorationResponse(const Eigen::MatrixXd& positions, double shortfall,
                               const std::vector<int>& movable,
                               const std::vector<std::string>& ids);
};

}  // namespace gig::mas
