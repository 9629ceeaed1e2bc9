#include "gig/finite/security_game.h"

#include <cmath>
#include <string>

#include "gig/error.h"
#include "gig/finite/best_response_polytope.h"
#include "gig/finite/polytope_vertices.h"

namespace gig::finite {

void ValidateSecurityGame(const SecurityGame& game) {
  const int t = static_cast<int>(game.targets.size());
  if (t < 1) throw Error("security game: at least one target is needed");
  if (game.resources < 0 || game.resources > t)
    throw Error("security game: " + std::to_string(game.resources) + " resources for " +
                std::to_string(t) + " targets");
  for (int i = 0; i < t; ++i) {
    const SecurityTarget& s = game.targets[i];
    if (!std::isfinite(s.defender_covered) || !std::isfinite(s.defender_uncovered) ||
        !std::isfinite(s.attacker_covered) || !std::isfinite(s.attacker_uncovered))
      throw Error("security game: target " + std::to_string(i) + " has a non-finite payoff");
  }
}

std::vector<std::vector<int>> DefenderAllocations(const SecurityGame& game) {
  ValidateSecurityGame(game);
  const int t = static_cast<int>(game.targets.size()), r = game.resources;
  constexpr std::size_t kMaxAllocations = 20000;
  if (BinomialSaturating(t, r) > kMaxAllocations)
    throw Error("security game: C(" + std::to_string(t) + ", " + std::to_string(r) +
                ") allocations, more than " + std::to_string(kMaxAllocations) +
                " for the normal form (use the compact LPs)");
  std::vector<std::vector<int>> sets;
  std::vector<int> s(r);
  for (int i = 0; i < r; ++i) s[i] = i;
  for (;;) {
    sets.push_back(s);
    int i = r - 1;
    while (i >= 0 && s[i] == t - r + i) --i;
    if (i < 0) break;
    ++s[i];
    for (int j = i + 1; j < r; ++j) s[j] = s[j - 1] + 1;
  }
  return sets;
}

NormalFormGame SecurityNormalForm(const SecurityGame& game) {
  const std::vector<std::vector<int>> sets = DefenderAllocations(game);
  const int t = static_cast<int>(game.targets.size());
  Eigen::MatrixXd a(sets.size(), t), b(sets.size(), t);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    std::vector<bool> covered(t, false);
    for (int i : sets[k]) covered[i] = true;
    for (int i = 0; i < t; ++i) {
      const SecurityTarget& s = game.targets[i];
      a(k, i) = covered[i] ? s.defender_covered : s.defender_uncovered;
      b(k, i) = covered[i] ? s.attacker_covered : s.attacker_uncovered;
    }
  }
  return NormalFormGame::Bimatrix(a, b);
}

namespace {

// Ua(t) = Ua_u(t) + c_t (Ua_c(t) − Ua_u(t)), as (coefficient row, constant).
Eigen::RowVectorXd AttackerRow(const SecurityGame& game, int target) {
  const SecurityTarget& s = game.targets[target];
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(game.targets.size());
  row[target] = s.attacker_covered - s.attacker_uncovered;
  return row;
}

// The compact LP for attacked target t, in the raw payoffs divided by each
// player's payoff scale so that the solver sees numbers of one size.
ConvexProgram CoverageProgram(const SecurityGame& game, int attacked, double defender_scale,
                              double scale) {
  const int t = static_cast<int>(game.targets.size());
  ConvexProgram program(t);
  const SecurityTarget& s = game.targets[attacked];
  program.objective()[attacked] = (s.defender_covered - s.defender_uncovered) / defender_scale;
  const Eigen::RowVectorXd mine = AttackerRow(game, attacked);
  for (int k = 0; k < t; ++k) {
    if (k == attacked) continue;
    // Ua(k) ≤ Ua(t):  (row_k − row_t) c ≤ Ua_u(t) − Ua_u(k).
    program.AddInequality((AttackerRow(game, k) - mine) / scale,
                          (s.attacker_uncovered - game.targets[k].attacker_uncovered) / scale);
  }
  for (int k = 0; k < t; ++k) {
    program.AddInequality(-Eigen::RowVectorXd::Unit(t, k), 0.0);
    program.AddInequality(Eigen::RowVectorXd::Unit(t, k), 1.0);
  }
  program.AddEquality(Eigen::RowVectorXd::Ones(t), game.resources);
  return program;
}

// The range of the defender's (attacker's) payoffs, else their magnitude,
// else 1: relative, so that the LP does not depend on the payoffs' scale.
double PayoffScale(const SecurityGame& game, bool defender) {
  Eigen::MatrixXd payoffs(2, game.targets.size());
  for (std::size_t k = 0; k < game.targets.size(); ++k) {
    const SecurityTarget& s = game.targets[k];
    payoffs(0, k) = defender ? s.defender_covered : s.attacker_covered;
    payoffs(1, k) = defender ? s.defender_uncovered : s.attacker_uncovered;
  }
  return finite::PayoffScale(payoffs);
}

}  // namespace

SecurityCommitment SolveSecurityGameCompact(const SecurityGame& game, ConicSolver& solver) {
  ValidateSecurityGame(game);
  const int t = static_cast<int>(game.targets.size());
  const double defender_scale = PayoffScale(game, true), attacker_scale = PayoffScale(game, false);
  SecurityCommitment best;
  for (int attacked = 0; attacked < t; ++attacked) {
    const ConvexProgram program = CoverageProgram(game, attacked, defender_scale, attacker_scale);
    FollowerReplyLp lp;
    lp.reply = attacked;
    const SolveResult r = SolveReplyLp(
        program, solver, "security game: the coverage LP for target " + std::to_string(attacked),
        lp);
    if (IsUsable(r.status)) {
      lp.leader_strategy = r.y.cwiseMax(0.0).cwiseMin(1.0);
      const SecurityTarget& s = game.targets[attacked];
      const double c = lp.leader_strategy[attacked];
      lp.leader_value = c * s.defender_covered + (1 - c) * s.defender_uncovered;
      if (best.attacked_target < 0 || lp.leader_value > best.defender_value) {
        best.attacked_target = attacked;
        best.coverage = lp.leader_strategy;
        best.defender_value = lp.leader_value;
        best.attacker_value = c * s.attacker_covered + (1 - c) * s.attacker_uncovered;
      }
    }
    best.lps.push_back(std::move(lp));
  }
  if (best.attacked_target < 0)
    throw Error("security game: the solver found every target's LP infeasible, but some "
                "target is a best reply to any coverage");
  return best;
}

}  // namespace gig::finite
