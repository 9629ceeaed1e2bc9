// The MAS game's rules for every move (gig/move_rules.h), whoever computed
// it: robots move only in their layer's plane, only the player's own robots
// move and none of them is lost or pinned, no robot moves farther than the
// player's max_move, and no moved robot ends closer to another than their
// minimum distance (unless it was already that close and got no closer);
// only a player controlling the protected links (mas-designer) changes them.
// The operator's own programs keep these rules to the solver's tolerance
// (its linearised distance constraints are conservative, docs/model.md §2),
// so the slack below is a few orders of magnitude above that tolerance and
// far below any meaningful violation.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "gig/mas/mas_game.h"

namespace gig::mas {

namespace {

constexpr double kRelativeSlack = 1e-6;

std::string Number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

}  // namespace

std::string MasGame::MoveViolation(const State& before, const Move& move, const Json& player_config,
                                   const std::vector<std::string>& controls) const {
  // The move is judged by what it does to the state, whatever its type.
  const MasState& s = AsMas(before);
  std::unique_ptr<State> next = s.Clone();
  move.ApplyTo(*next);
  const MasState& t = AsMas(*next);
  const Model& m = *model_;
  const auto& ids = m.robot_ids();
  if (t.positions().rows() != s.positions().rows() || t.positions().cols() != s.positions().cols())
    return "the move changes the number of robots";
  if (t.jammed() != s.jammed() || t.failed() != s.failed() || t.pinned() != s.pinned())
    return "the move changes which links are jammed or which robots are lost or pinned";
  // Which links are protected is a part of the state of its own (a
  // designer's, mas-designer); a player that does not control it leaves it.
  if (t.hardened() != s.hardened() && !controls.empty() &&
      std::find(controls.begin(), controls.end(), kProtectedLinksPart) == controls.end())
    return "the move changes which links are protected, which this player does not control ('" +
           std::string(kProtectedLinksPart) + "')";
  std::set<int> mine;
  for (const std::string& id : controls)
    if (const int r = m.FindRobot(id); r >= 0) mine.insert(r);
  const auto max_move = player_config.contains("max_move") && player_config["max_move"].is_number()
                            ? std::optional<double>(player_config["max_move"].get<double>())
                            : std::nullopt;
  const Eigen::MatrixXd& after = t.positions();
  std::vector<int> moved;
  for (int r = 0; r < m.num_robots(); ++r) {
    const Eigen::Vector3d delta = (after.row(r) - s.positions().row(r)).transpose();
    if (!after.row(r).allFinite()) return "robot " + ids[r] + " ends at a position that is not finite";
    if (delta.isZero(0.0)) continue;
    if (!controls.empty() && !mine.count(r))
      return "robot " + ids[r] + " is not controlled by this player";
    if (!s.Movable(r))
      return "robot " + ids[r] + (s.failed().count(r) ? " is lost" : " is pinned (its position is forced)") +
             " and cannot move";
    if (delta(2) != 0.0)
      return "robot " + ids[r] + " leaves its layer's altitude (dz = " + Number(delta(2)) + ")";
    const double step = delta.head<2>().norm();
    if (max_move && step > *max_move * (1.0 + kRelativeSlack) + 1e-12)
      return "robot " + ids[r] + " moves " + Number(step) + ", farther than max_move " + Number(*max_move);
    moved.push_back(r);
  }
  // Each moved robot against every robot that is not lost: O(moved · n).
  std::set<int> moved_set(moved.begin(), moved.end());
  for (int a : moved)
    for (int b = 0; b < m.num_robots(); ++b) {
      if (b == a || s.failed().count(b) || (moved_set.count(b) && b < a)) continue;
      const double rho = m.MinDistance(a, b);
      if (rho <= 0.0) continue;
      const double now = (after.row(a) - after.row(b)).norm();
      const double was = (s.positions().row(a) - s.positions().row(b)).norm();
      const double slack = kRelativeSlack * std::max(1.0, rho);
      if (now < std::min(rho, was) - slack)
        return "robots " + ids[std::min(a, b)] + " and " + ids[std::max(a, b)] + " end " + Number(now) +
               " apart, below their minimum distance " + Number(rho);
    }
  return "";
}

}  // namespace gig::mas
