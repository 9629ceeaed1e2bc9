#include "gig/game_node.h"

#include <limits>
#include <map>
#include <set>
#include <utility>

namespace gig {

namespace {

// Collects every move the subgame's dynamics applies and each player's last
// solved response.
class PlayCollector : public RunObserver {
 public:
  explicit PlayCollector(SubgamePlay& play) : play_(play) {}
  void OnStep(int /*step*/, const State& /*state*/, const std::vector<MoveRecord>& moves) override {
    for (const MoveRecord& m : moves) {
      if (m.skipped) continue;
      if (m.response.move) play_.moves.push_back(m.response.move);
      last_[m.player] = Json{{"name", m.player},
                             {"value", m.response.value},
                             {"status", ToString(m.response.solve.status)}};
      if (m.response.details.contains("subgame"))
        last_[m.player]["subgame"] = m.response.details["subgame"];
    }
  }
  const std::map<std::string, Json>& last() const { return last_; }

 private:
  SubgamePlay& play_;
  std::map<std::string, Json> last_;
};

}  // namespace

SubgamePlay PlaySubgame(GameNode& node, const State& from) {
  SubgamePlay play;
  play.state = from.Clone();
  PlayCollector collector(play);
  const EventSchedule none;
  play.outcome = node.dynamics->Run(node.players, *play.state, *node.solver, none, collector);
  Json players = Json::array();
  for (const PlayerNode& p : node.players) {
    const auto it = collector.last().find(p.name);
    players.push_back(it != collector.last().end() ? it->second
                                                   : Json{{"name", p.name}, {"status", "not solved"}});
  }
  play.record = Json{{"steps", play.outcome.steps},
                     {"converged", play.outcome.converged},
                     {"solver_failures", play.outcome.solver_failures},
                     {"players", std::move(players)}};
  return play;
}

void SequenceMove::ApplyTo(State& state) const {
  for (const auto& m : moves_) m->ApplyTo(state);
}

double SequenceMove::Size() const {
  double sum = 0.0;
  for (const auto& m : moves_) sum += m->Size();
  return sum;
}

Json SequenceMove::ToJson() const {
  Json j = Json::array();
  for (const auto& m : moves_) j.push_back(m->ToJson());
  return j;
}

std::vector<std::string> ControlledBy(const GameNode& node) {
  std::vector<std::string> parts;
  std::set<std::string> seen;
  for (const PlayerNode& p : node.players)
    if (p.control)
      for (const std::string& part : p.control->Controls())
        if (seen.insert(part).second) parts.push_back(part);
  return parts;
}

namespace {

class GamePlayer : public Player, public StateControl {
 public:
  explicit GamePlayer(std::shared_ptr<GameNode> node)
      : node_(std::move(node)), controls_(ControlledBy(*node_)) {}

  PlayerProperties Properties() const override {
    PlayerProperties p;
    p.anticipates_action_sets = false;  // its players anticipate their own followers
    return p;
  }

  Response BestResponse(const State& state,
                        const std::vector<std::shared_ptr<const Action>>& /*anticipated*/,
                        Solver& /*solver: its players have their own*/) override {
    SubgamePlay play = PlaySubgame(*node_, state);
    Response r;
    r.move = std::make_shared<SequenceMove>(std::move(play.moves));
    r.solve.status = play.outcome.solver_failures > 0 ? SolveStatus::kFailed : SolveStatus::kOptimal;
    if (!IsUsable(r.solve.status)) {
      r.move = nullptr;
      r.solve.solver_message = std::to_string(play.outcome.solver_failures) +
                               " of its players' updates failed (subgame at " + node_->path + ")";
    }
    // No value of its own (recorded as null): its players' values are in details.
    r.value = std::numeric_limits<double>::quiet_NaN();
    r.robust = false;
    r.details["subgame"] = std::move(play.record);
    return r;
  }

  std::vector<std::string> Controls() const override { return controls_; }

 private:
  std::shared_ptr<GameNode> node_;
  std::vector<std::string> controls_;
};

}  // namespace

std::shared_ptr<Player> GameAsPlayer(std::shared_ptr<GameNode> node) {
  return std::make_shared<GamePlayer>(std::move(node));
}

}  // namespace gig

namespace gig {

void ForEachNestedSolver(std::vector<PlayerNode>& players,
                         const std::function<void(std::shared_ptr<Solver>&)>& visit) {
  for (PlayerNode& p : players) {
    if (p.solver) visit(p.solver);
    for (GameNode* g : {p.follower_game.get(), p.as_game.get()}) {
      if (!g) continue;
      visit(g->solver);
      ForEachNestedSolver(g->players, visit);
    }
  }
}

}  // namespace gig
