#include "gig/move_rules.h"

#include <utility>

namespace gig {

MoveRules::~MoveRules() = default;

namespace {

class RuleCheckedPlayer : public Player {
 public:
  RuleCheckedPlayer(std::shared_ptr<Player> inner, const MoveRules& rules, Json config,
                    std::vector<std::string> controls)
      : inner_(std::move(inner)),
        rules_(rules),
        config_(std::move(config)),
        controls_(std::move(controls)) {}

  PlayerProperties Properties() const override { return inner_->Properties(); }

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
