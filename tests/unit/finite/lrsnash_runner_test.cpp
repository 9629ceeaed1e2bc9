// The lrsnash reader used as independent truth: its number parser, and a
// run on the game of lrsnash's manual page (whose three equilibria the
// manual lists) read back correctly.
#include <gtest/gtest.h>

#include <stdexcept>

#include "equilibrium_test_support.h"
#include "lrsnash_runner.h"

namespace gig::finite::testing {
namespace GIG_TEST_LOCAL {

TEST(FiniteLrsnashRunnerTest, ParsesRationals) {
  EXPECT_EQ(ParseRational("3/5"), 0.6);
  EXPECT_EQ(ParseRational("-2/8"), -0.25);
  EXPECT_EQ(ParseRational("4"), 4.0);
  EXPECT_EQ(ParseRational("0"), 0.0);
  for (const char* bad : {"", "1/0", "1/-2", "x", "1.5", "2-3", "1/", "/3"})
    EXPECT_THROW(ParseRational(bad), std::runtime_error) << bad;
}

// lrsnash(1), EXAMPLE: A = [[0, 6], [2, 5], [3, 3]], B = [[1, 0], [0, 2],
// [4, 3]]; equilibria x = (2/3, 1/3, 0), y = (1/3, 2/3); x = (0, 1/3, 2/3),
// y = (2/3, 1/3); x = (0, 0, 1), y = (1, 0). (Check one: against
// y = (1/3, 2/3) rows 0 and 1 are worth 4, row 2 is worth 3; against
// x = (2/3, 1/3, 0) both columns are worth 2/3.)
TEST(FiniteLrsnashRunnerTest, ReadsTheManualPageExample) {
  ASSERT_FALSE(LrsnashPath().empty()) << "lrsnash not found: apt-get install lrslib";
  Eigen::MatrixXd a(3, 2), b(3, 2);
  a << 0, 6, 2, 5, 3, 3;
  b << 1, 0, 0, 2, 4, 3;
  const std::vector<LrsEquilibrium> got = RunLrsnash(a, b);
  ASSERT_EQ(got.size(), 3u);
  struct Pair {
    Eigen::VectorXd row, column;
  };
  const std::vector<Pair> expected{
      {Eigen::Vector3d(2.0 / 3, 1.0 / 3, 0), Eigen::Vector2d(1.0 / 3, 2.0 / 3)},
      {Eigen::Vector3d(0, 1.0 / 3, 2.0 / 3), Eigen::Vector2d(2.0 / 3, 1.0 / 3)},
      {Eigen::Vector3d(0, 0, 1), Eigen::Vector2d(1, 0)}};
  for (const Pair& e : expected) EXPECT_LE(Nearest(got, e.row, e.column).second, 1e-15);
}

TEST(FiniteLrsnashRunnerTest, RefusesNonIntegerPayoffs) {
  ASSERT_FALSE(LrsnashPath().empty()) << "lrsnash not found: apt-get install lrslib";
  Eigen::MatrixXd a = Eigen::MatrixXd::Ones(2, 2), b = a;
  a(0, 0) = 0.5;
  EXPECT_THROW(RunLrsnash(a, b), std::runtime_error);
}

}  // namespace
}  // namespace gig::finite::testing
