// The firm's best-response programs: their hand-written derivatives against
// central finite differences, and their optima (solved by Ipopt) against the
// closed-form best responses of docs/markets.md.
#include <gtest/gtest.h>

#include "gig/markets/firm_program.h"
#include "ipopt_solver.h"

namespace gig::markets {
namespace GIG_TEST_LOCAL {

MarketModel Model() {
  MarketModel m;
  m.a = 30;
  m.b = 1.5;
  m.firms = {{"A", 3, 0}, {"B", 5, 0}, {"C", 4, 0}};
  return m;
}

// ∇f and ∇²f of `f` at x against central differences of f and ∇f.
void ExpectDerivativesMatch(const SmoothFunction& f, const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size());
  const double h = 1e-5;
  Eigen::VectorXd g(n), gp(n), gm(n);
  g.setZero();
  f.gradient(x, g);
  Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(n, n);
  ASSERT_TRUE(f.hessian);
  f.hessian(x, hess);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    EXPECT_NEAR(g[i], (f.value(xp) - f.value(xm)) / (2 * h), 1e-6) << f.label << " ∂" << i;
    gp.setZero();
    gm.setZero();
    f.gradient(xp, gp);
    f.gradient(xm, gm);
    for (int j = 0; j < n; ++j)
      EXPECT_NEAR(hess(j, i), (gp[j] - gm[j]) / (2 * h), 1e-6) << f.label << " ∂²" << i << j;
  }
}

TEST(FirmProgram, DerivativesMatchFiniteDifferences) {
  const MarketModel m = Model();
  const MarketState s({1.0, 2.0, 3.0});
  const Eigen::Vector2d x(2.5, 1.7);
  ExpectDerivativesMatch(FirmProgram(m, s, 0).objective(), x.head(1));
  for (auto branch : {FollowerBranch::kFollowerProduces, FollowerBranch::kFollowerOut}) {
    const NonlinearProgram p = FirmProgram(m, s, 0, 1, branch);
    ExpectDerivativesMatch(p.objective(), x);
    ASSERT_EQ(p.num_constraints(), 1);
    ExpectDerivativesMatch(p.constraints()[0].function, x);
  }
}

TEST(FirmProgram, AloneOptimumIsTheClosedFormBestResponse) {
  const MarketModel m = Model();
  const MarketState s({1.0, 2.0, 3.0});
  IpoptSolver ipopt;
  const NonlinearResult r = ipopt.Solve(FirmProgram(m, s, 0));
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  EXPECT_NEAR(r.y[0], (30 - 3 - 1.5 * 5) / 3.0, 1e-8);  // (a − c − bR)/(2b)
}

TEST(FirmProgram, LeaderOptimumIsTheClosedFormStackelbergQuantity) {
  const MarketModel m = Model();
  const MarketState s({0.0, 0.0, 3.0});  // C fixed at 3: R₋ = 3 for leader A, follower B
  IpoptSolver ipopt;
  const NonlinearResult r = ipopt.Solve(FirmProgram(m, s, 0, 1));
  ASSERT_EQ(r.status, SolveStatus::kOptimal) << r.solver_message;
  const double ql = (30 + 5 - 2 * 3 - 1.5 * 3) / (2 * 1.5);  // (a + c_F − 2c_L − bR₋)/(2b)
  EXPECT_NEAR(r.y[0], ql, 1e-8);
  EXPECT_NEAR(r.y[1], (30 - 5 - 1.5 * (3 + ql)) / 3.0, 1e-8);  // F's best response
}

}  // namespace
}  // namespace gig::markets
