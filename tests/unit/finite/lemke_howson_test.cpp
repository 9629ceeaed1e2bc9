// Lemke–Howson beyond the lrsnash comparison: the input checks, a game
// where every action is tied (as degenerate as a game gets), and the path
// lengths of a small game followed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "gig/error.h"
#include "gig/finite/lemke_howson.h"
#include "gig/finite/mixed_profile.h"
#include "gig/finite/normal_form.h"

namespace gig::finite {
namespace GIG_TEST_LOCAL {

TEST(FiniteLemkeHowsonTest, RejectsBadLabelsAndPayoffs) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Ones(2, 3), b = Eigen::MatrixXd::Ones(2, 3);
  EXPECT_THROW(LemkeHowson(a, b, -1), Error);
  EXPECT_THROW(LemkeHowson(a, b, 5), Error);
  b(0, 0) = std::nan("");
  EXPECT_THROW(LemkeHowson(a, b, 0), Error);
}

// All payoffs equal: every profile is an equilibrium and every ratio test
// is a tie on the right-hand side, so the lexicographic rule decides alone.
// By hand, m = 6, n = 5: every row of the column has entry 1 and rhs 1, the
// basis-inverse rows are unit vectors e_r, and the lexicographically
// smallest e_r is the last, so the last slack always leaves. Dropping row
// label k: x_k enters P, r₄ (label m+4) leaves; y₄ enters Q, s₅ (label 5)
// leaves; for k = 5 that is the end (2 pivots), otherwise x₅ enters P,
// whose column is now nonzero only in x_k's row: x_k leaves (3 pivots).
// Column labels mirror this (2 pivots for label m+4). Every run ends at
// (row 5, column 4).
TEST(FiniteLemkeHowsonTest, ConstantGameTerminatesFromEveryLabel) {
  const int m = 6, n = 5;
  const Eigen::MatrixXd a = Eigen::MatrixXd::Constant(m, n, 3.0), b = a;
  for (const LemkeHowsonResult& r : LemkeHowsonAllLabels(a, b)) {
    const bool last = r.dropped_label == m - 1 || r.dropped_label == m + n - 1;
    EXPECT_EQ(r.pivots, last ? 2 : 3) << "label " << r.dropped_label;
    EXPECT_EQ(r.equilibrium.row[m - 1], 1.0) << "label " << r.dropped_label;
    EXPECT_EQ(r.equilibrium.column[n - 1], 1.0) << "label " << r.dropped_label;
  }
}

// Battle of the sexes, A = [[2, 0], [0, 1]], B = [[1, 0], [0, 2]]. Dropping
// label 0 (row action 0): x₀ enters P, the column player's best reply to
// row 0 is column 0, so r₀ leaves (label 2); y₀ enters Q and s₀ (label 0)
// leaves: (row 0, column 0) after 2 pivots. Label 2 (column 0) symmetric.
// Dropping label 1 (row 1): x₁ enters, r₁ leaves (column 1 answers row 1),
// y₁ enters Q, s₁ leaves: (row 1, column 1), 2 pivots. Label 3 likewise.
// The mixed equilibrium is never reached by Lemke–Howson from (0, 0) here
// (it has the opposite index; Shapley 1974).
TEST(FiniteLemkeHowsonTest, BattleOfTheSexesPathsAsByHand) {
  Eigen::MatrixXd a(2, 2), b(2, 2);
  a << 2, 0, 0, 1;
  b << 1, 0, 0, 2;
  const std::vector<LemkeHowsonResult> r = LemkeHowsonAllLabels(a, b);
  const std::vector<int> pure{0, 1, 0, 1};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(r[k].pivots, 2) << "label " << k;
    EXPECT_EQ(r[k].equilibrium.row[pure[k]], 1.0) << "label " << k;
    EXPECT_EQ(r[k].equilibrium.column[pure[k]], 1.0) << "label " << k;
  }
}

}  // namespace
}  // namespace gig::finite
