// The MAS game's state and moves (displacements of the robots one player
// controls). Besides the positions, a state holds what realised attacks did
// to the network: links cut by jamming, robots lost, and robots pinned (their
// operator cannot move them: a spoofed GPS); network.h turns it into weights
// and λ₂ for everyone (game, operators, attackers). It also holds the links a
// designer protected (hardened) beyond the model's protected_links: which
// links no attacker may cut is a property of the state, not of the model.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <set>
#include <vector>

#include "gig/game.h"

namespace gig::mas {

class GIG_API MasState : public State {
 public:
  explicit MasState(Eigen::MatrixXd positions) : positions_(std::move(positions)) {}
  std::unique_ptr<State> Clone() const override { return std::make_unique<MasState>(*this); }
  double DistanceTo(const State& other) const override;

  const Eigen::MatrixXd& positions() const { return positions_; }  // n×3
  Eigen::MatrixXd& positions() { return positions_; }

  // Link weights that replace those of the positions: set only on the state
  // a player anticipates (its linearised model, see Player::AnticipatedState),
  // never on the true state of a run.
  const std::optional<Eigen::VectorXd>& weights_override() const { return weights_override_; }
  void set_weights_override(Eigen::VectorXd w) { weights_override_ = std::move(w); }

  // Link indices (into Model::links()) cut by a realised jamming attack.
  const std::set<int>& jammed() const { return jammed_; }
  std::set<int>& jammed() { return jammed_; }
  // Robots lost: their links are gone and the network is the others'.
  const std::set<int>& failed() const { return failed_; }
  std::set<int>& failed() { return failed_; }
  // Robots no operator may move (their position is forced by an attacker).
  const std::set<int>& pinned() const { return pinned_; }
  std::set<int>& pinned() { return pinned_; }
  bool Movable(int robot) const { return !pinned_.count(robot) && !failed_.count(robot); }
  // Links (indices into Model::links()) protected beyond the model's
  // protected_links, by a designer's move (LinkProtection). The state's
  // protected set is the model's ∪ these; empty at the start of every run.
  // Kept as the difference so that a state made from positions alone still
  // has the model's protection.
  const std::set<int>& hardened() const { return hardened_; }
  std::set<int>& hardened() { return hardened_; }

 private:
  Eigen::MatrixXd positions_;
  std::optional<Eigen::VectorXd> weights_override_;
  std::set<int> jammed_;
  std::set<int> failed_;
  std::set<int> pinned_;
  std::set<int> hardened_;
};

// Casts with a clear error when a state of another game is handed over.
const MasState& AsMas(const State& state);
MasState& AsMas(State& state);

class GIG_API Displacement : public Move, public ScalableMove {
 public:
  Displacement(std::vector<int> robots, Eigen::MatrixXd deltas, std::vector<std::string> ids)
      : robots_(std::move(robots)), deltas_(std::move(deltas)), ids_(std::move(ids)) {}
  void ApplyTo(State& state) const override;
  double Size() const override;
  Json ToJson() const override;
  std::shared_ptr<const Move> Scaled(double factor) const override;
  const std::vector<int>& robots() const { return robots_; }
  const Eigen::MatrixXd& deltas() const { return deltas_; }  // one row per robot, 3 columns

 private:
  std::vector<int> robots_;
  Eigen::MatrixXd deltas_;
  std::vector<std::string> ids_;
};

// An attack on the network: links cut (indices into Model::links()) and
// robots removed (indices into Model::robot_ids(): captured, destroyed, out
// of battery). What remains is the network of the other robots without the
// cut links (gig/mas/attack.h: the "remaining-network" value rule).
class GIG_API NetworkAttack : public Action {
 public:
  ~NetworkAttack() override;
  NetworkAttack(std::vector<int> links, std::vector<int> robots, Json description)
      : links_(std::move(links)), robots_(std::move(robots)), description_(std::move(description)) {}
  const std::vector<int>& links() const { return links_; }
  const std::vector<int>& robots() const { return robots_; }
  Json ToJson() const override { return description_; }

 private:
  std::vector<int> links_;
  std::vector<int> robots_;
  Json description_;
};

// A jamming action: links cut, no robot removed.
class GIG_API LinkCut : public NetworkAttack {
 public:
  ~LinkCut() override;
  LinkCut(std::vector<int> links, Json description)
      : NetworkAttack(std::move(links), {}, std::move(description)) {}
};

// The part of the state (StateControl) that is which links are protected,
// beside the robots: a designer controls it, no operator does.
inline constexpr const char* kProtectedLinksPart = "protected-links";

// A designer's decision: the state's protected set becomes the model's
// protected_links ∪ `links` (absolute: the same whatever state it is applied
// to, so that it can be merged with other players' moves). Moves no robot.
class GIG_API LinkProtection : public Move {
 public:
  LinkProtection(std::set<int> links, Json description)
      : links_(std::move(links)), description_(std::move(description)) {}
  void ApplyTo(State& state) const override;
  // 1 when it protects a link (a change of the network), else 0.
  double Size() const override { return links_.empty() ? 0.0 : 1.0; }
  Json ToJson() const override { return description_; }
  const std::set<int>& links() const { return links_; }

 private:
  std::set<int> links_;
  Json description_;
};

}  // namespace gig::mas
