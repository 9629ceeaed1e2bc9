#include "gig/move_rules.h"

#include <utility>

#include "gig/error.h"
#include "gig/leader_decisions.h"

namespace gig {

MoveRules::~MoveRules() = default;

namespace {

// Also the decisions of a leader of a game (gig/leader_decisions.h), when
// the player offers them: a decision its game's rules forbid is a defect of
// the player, reported loudly, never tried.
class RuleCheckedPlayer : public Player, public FiniteDecisions, public ContinuousDecisions {
 public:
  RuleCheckedPlayer(std::shared_ptr<Player> inner, const MoveRules& rules, Json config,
                    std::vector<std::string> controls)
      : inner_(std::move(inner)),
        rules_(rules),
        config_(std::move(config)),
        controls_(std::move(controls)) {}

  PlayerProperties Properties() const override { return inner_->Properties(); }

  std::vector<std::shared_ptr<const Move>> Decisions(const State& state) const override {
    const auto* finite = dynamic_cast<const FiniteDecisions*>(inner_.get());
    if (!finite) return {};
    std::vector<std::shared_ptr<const Move>> decisions = finite->Decisions(state);
    for (const auto& d : decisions) Check(state, d);
    return decisions;
  }
  Box Bounds(const State& state) const override { return Continuous().Bounds(state); }
  std::vector<double> Current(const State& state) const override {
    return Continuous().Current(state);
  }
  std::shared_ptr<const Move> MoveTo(const State& state, const std::vector<double>& x) const override {
    std::shared_ptr<const Move> move = Continuous().MoveTo(state, x);
    Check(state, move);
    return move;
  }

  Response BestResponse(const State& state,
                        const std::vector<std::shared_ptr<const Action>>& anticipated,
                        Solver& solver) override {
    Response r = inner_->BestResponse(state, anticipated, solver);
    if (!r.move) return r;
    const std::string broken = rules_.MoveViolation(state, *r.move, config_, controls_);
    if (broken.empty()) return r;
    r.details["refused_move"] = r.move->ToJson();
    r.move = nullptr;  // stay
    r.solve.status = SolveStatus::kFailed;
    r.solve.solver_message = "move refused by the game's rules: " + broken +
                             (r.solve.solver_message.empty() ? "" : " (" + r.solve.solver_message + ")");
    return r;
  }

 private:
  const ContinuousDecisions& Continuous() const {
    const auto* c = dynamic_cast<const ContinuousDecisions*>(inner_.get());
    if (!c) throw Error("the player offers no continuous decision (gig::ContinuousDecisions)");
    return *c;
  }
  void Check(const State& state, const std::shared_ptr<const Move>& decision) const {
    if (!decision) return;
    const std::string broken = rules_.MoveViolation(state, *decision, config_, controls_);
    if (!broken.empty())
      throw Error("a decision the player offers breaks the game's rules: " + broken + " (" +
                  decision->ToJson().dump() + ")");
  }

  std::shared_ptr<Player> inner_;
  const MoveRules& rules_;
  const Json config_;
  const std::vector<std::string> controls_;
};

}  // namespace

std::shared_ptr<Player> WithMoveRules(std::shared_ptr<Player> player, const MoveRules& rules,
                                      Json player_config, std::vector<std::string> controls) {
  return std::make_shared<RuleCheckedPlayer>(std::move(player), rules, std::move(player_config),
                                             std::move(controls));
}

}  // namespace gig
