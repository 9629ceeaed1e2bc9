#include "gig/finite/followers_commitment.h"

#include <set>
#include <string>

#include "gig/error.h"
#include "gig/finite/best_reply.h"
#include "gig/finite/best_response_polytope.h"
#include "gig/finite/pure_equilibria.h"

namespace gig::finite {
namespace {

void CheckRoles(const NormalFormGame& game, const FollowersRoles& roles) {
  std::set<int> seen{roles.leader};
  if (roles.leader < 0 || roles.leader >= game.num_players())
    throw Error("followers' commitment: no leader " + std::to_string(roles.leader));
  if (roles.followers.empty()) throw Error("followers' commitment: no followers");
  for (int f : roles.followers)
    if (f < 0 || f >= game.num_players() || !seen.insert(f).second)
      throw Error("followers' commitment: follower " + std::to_string(f) +
                  " is not a player of the game, is named twice or is the leader");
}

}  // namespace

ConvexProgram FollowersProfileProgram(const NormalFormGame& game, const MixedProfile& profile,
                                      const FollowersRoles& roles, const std::vector<int>& s) {
  CheckRoles(game, roles);
  if (s.size() != roles.followers.size())
    throw Error("followers' commitment: a profile of " + std::to_string(s.size()) +
                " actions for " + std::to_string(roles.followers.size()) + " followers");
  const int m = game.num_actions(roles.leader);
  ConvexProgram program(m);
  // The followers at s, every other player as in `profile`.
  const MixedProfile at = WithPureActions(profile, roles.followers, s);
  program.objective() = ActionValues(game, at, roles.leader) / PayoffRange(game, roles.leader);
  for (std::size_t f = 0; f < roles.followers.size(); ++f) {
    const int follower = roles.followers[f];
    // Row i: follower f's value of each of its actions when the leader plays i.
    Eigen::MatrixXd values(m, game.num_actions(follower));
    for (int i = 0; i < m; ++i) {
      MixedProfile with_i = at;
      with_i[roles.leader] = Eigen::VectorXd::Unit(m, i);
      values.row(i) = ActionValues(game, with_i, follower).transpose();
    }
    values /= PayoffRange(game, follower);
    for (int a = 0; a < values.cols(); ++a)
      if (a != s[f]) program.AddInequality((values.col(a) - values.col(s[f])).transpose(), 0.0);
  }
  for (int i = 0; i < m; ++i) program.AddInequality(-Eigen::RowVectorXd::Unit(m, i), 0.0);
  program.AddEquality(Eigen::RowVectorXd::Ones(m), 1.0);
  return program;
}

FollowersCommitment SolveFollowersCommitmentLps(const NormalFormGame& game,
                                                const MixedProfile& profile,
                                                const FollowersRoles& roles, ConicSolver& solver) {
  CheckRoles(game, roles);
  ValidateMixedProfile(game, profile);
  std::size_t count = 1;
  for (int f : roles.followers) {
    count *= static_cast<std::size_t>(game.num_actions(f));
    if (count > kMaxPureProfilesAmong)
      throw Error("followers' commitment: more than " + std::to_string(kMaxPureProfilesAmong) +
                  " pure profiles of the followers, one LP each");
  }
  FollowersCommitment c;
  std::vector<int> s(roles.followers.size(), 0);
  for (std::size_t k = 0; k < count; ++k) {
    FollowersProfileLp entry;
    entry.profile = s;
    entry.lp.reply = static_cast<int>(k);
    const ConvexProgram program = FollowersProfileProgram(game, profile, roles, s);
    const SolveResult r = RecordReplyLp(program, solver, entry.lp);
    if (IsUsable(r.status)) {
      MixedProfile at = WithPureActions(profile, roles.followers, s);
      at[roles.leader] = ToProbabilities(r.y.cwiseMax(0.0));
      entry.lp.leader_strategy = at[roles.leader];
      entry.lp.leader_value = ExpectedPayoffs(game, at)[roles.leader];
      entry.equilibrium = IsPureEquilibriumAmong(game, at, roles.followers, s);
    }
    c.lps.push_back(std::move(entry));
    for (int f = static_cast<int>(s.size()) - 1; f >= 0; --f) {  // odometer, last fastest
      if (++s[f] < game.num_actions(roles.followers[f])) break;
      s[f] = 0;
    }
  }
  // The best, then the lexicographically first within the tie tolerance.
  const FollowersProfileLp* best = nullptr;
  for (const FollowersProfileLp& e : c.lps)
    if (e.equilibrium && (!best || e.lp.leader_value > best->lp.leader_value)) best = &e;
  if (!best) return c;
  const double tie = kTieTolerance * PayoffRange(game, roles.leader);
  for (const FollowersProfileLp& e : c.lps)
    if (e.equilibrium && e.lp.leader_value >= best->lp.leader_value - tie) {
      c.leader_strategy = e.lp.leader_strategy;
      c.followers_profile = e.profile;
      c.leader_value = e.lp.leader_value;
      break;
    }
  return c;
}

}  // namespace gig::finite
