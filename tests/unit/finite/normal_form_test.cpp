// The normal-form game type, its validation, and the seeded generators.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "gig/error.h"
#include "gig/finite/game_generators.h"
#include "gig/finite/normal_form.h"
#include "gig/finite/seeded_random.h"

namespace gig::finite {
namespace GIG_TEST_LOCAL {

TEST(FiniteNormalFormTest, FlatIndexIsRowMajorAndInvertible) {
  const NormalFormGame game = RandomIntegerGame({2, 3, 4}, 0, 9, 1);
  EXPECT_EQ(game.num_profiles(), 24u);
  EXPECT_EQ(game.FlatIndex({1, 2, 3}), 1u * 12 + 2 * 4 + 3);
  for (std::size_t k = 0; k < game.num_profiles(); ++k)
    EXPECT_EQ(game.FlatIndex(game.Profile(k)), k);
  EXPECT_THROW(game.FlatIndex({0, 3, 0}), Error);
  EXPECT_THROW(game.FlatIndex({0, 0}), Error);
}

TEST(FiniteNormalFormTest, BimatrixRoundTrip) {
  Eigen::MatrixXd a(2, 3), b(2, 3);
  a << 1, 2, 3, 4, 5, 6;
  b << -1, -2, -3, -4, -5, -6;
  const NormalFormGame game = NormalFormGame::Bimatrix(a, b);
  EXPECT_EQ(game.RowPayoffs(), a);
  EXPECT_EQ(game.ColumnPayoffs(), b);
  EXPECT_EQ(game.payoff(0, {1, 2}), 6);
  EXPECT_EQ(game.payoff(1, {0, 1}), -2);
}

TEST(FiniteNormalFormTest, RejectsBadShapesAndNonFiniteNumbers) {
  EXPECT_THROW(NormalFormGame({}, {}), Error);
  EXPECT_THROW(NormalFormGame({2, 0}, {{}, {}}), Error);
  EXPECT_THROW(NormalFormGame({2, 2}, {{1, 2, 3, 4}}), Error);
  EXPECT_THROW(NormalFormGame({2, 2}, {{1, 2, 3, 4}, {1, 2, 3}}), Error);
  EXPECT_THROW(NormalFormGame({2}, {{1, std::numeric_limits<double>::infinity()}}), Error);
  EXPECT_THROW(NormalFormGame({2}, {{1, std::nan("")}}), Error);
  // 2²⁵ profiles: refused before anything is allocated.
  EXPECT_THROW(CountProfiles(std::vector<int>(25, 2)), Error);
  EXPECT_THROW(CountProfiles({1 << 30, 1 << 30, 1 << 30}), Error);  // no overflow either
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2, 2), b = Eigen::MatrixXd::Zero(2, 3);
  EXPECT_THROW(NormalFormGame::Bimatrix(a, b), Error);
  b = Eigen::MatrixXd::Zero(2, 2);
  b(1, 1) = std::nan("");
  EXPECT_THROW(NormalFormGame::Bimatrix(a, b), Error);
  const NormalFormGame three = RandomIntegerGame({2, 2, 2}, 0, 1, 3);
  EXPECT_THROW(three.RowPayoffs(), Error);
}

// Payoffs beyond ±1e150, or a player's payoffs that differ by less than
// 1e-150, are refused by the game and by every bimatrix algorithm's check;
// the bounds themselves and equal payoffs of any size are accepted.
TEST(FiniteNormalFormTest, RejectsPayoffsBeyondTheArithmeticsRange) {
  const auto message = [](const auto& make) {
    try {
      make();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { NormalFormGame({2}, {{1, -1e308}}); }).find("beyond ±1e150"),
            std::string::npos);
  EXPECT_NE(message([] { NormalFormGame({2}, {{1e-200, 2e-200}}); }).find("less than 1e-150"),
            std::string::npos);
  EXPECT_NO_THROW(NormalFormGame({2}, {{1e150, -1e150}}));
  EXPECT_NO_THROW(NormalFormGame({2}, {{1e-150, 0}}));
  EXPECT_NO_THROW(NormalFormGame({2}, {{1e-300, 1e-300}}));
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2, 2), b = Eigen::MatrixXd::Zero(2, 2);
  b(1, 0) = 2e150;
  EXPECT_NE(message([&] { ValidateBimatrix(a, b, "test"); })
                .find("test: the column player's payoff at (1, 0) is 2e+150, beyond ±1e150"),
            std::string::npos);
  b(1, 0) = 1e-151;
  EXPECT_NE(message([&] { ValidateBimatrix(a, b, "test"); }).find("less than 1e-150"),
            std::string::npos);
}

// The C++ standard fixes std::mt19937_64's 10000th output (N4861
// [rand.predef]): the sequence the generators start from is the same everywhere.
TEST(FiniteSeededRandomTest, EngineSequenceIsTheStandardOne) {
  SeededEngine engine;  // default seed 5489
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

// A stand-in engine that returns chosen words, to check the mappings exactly.
struct ScriptedEngine {
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<std::uint64_t>::max(); }
  std::vector<std::uint64_t> words;
  std::size_t next = 0;
  result_type operator()() { return words.at(next++); }
};

TEST(FiniteSeededRandomTest, UniformIntRejectsTheTopPartialBlock) {
  // Range of 3 values: 2⁶⁴ mod 3 = 1, so the word 2⁶⁴ − 1 is redrawn.
  ScriptedEngine e{{std::numeric_limits<std::uint64_t>::max(), 7}};
  EXPECT_EQ(UniformInt(e, 10, 12), 10 + 7 % 3);
  EXPECT_EQ(e.next, 2u);
  // 2⁶⁴ − 2 is accepted: (2⁶⁴ − 2) mod 3 = 2.
  ScriptedEngine f{{std::numeric_limits<std::uint64_t>::max() - 1}};
  EXPECT_EQ(UniformInt(f, 10, 12), 12);
  // A power-of-two range divides 2⁶⁴: nothing is redrawn.
  ScriptedEngine g{{std::numeric_limits<std::uint64_t>::max()}};
  EXPECT_EQ(UniformInt(g, -2, 1), 1);
  ScriptedEngine h{{0}};
  EXPECT_EQ(UniformInt(h, -5, -5), -5);
}

TEST(FiniteSeededRandomTest, UniformUnitIsTheTop53Bits) {
  ScriptedEngine e{{0, std::numeric_limits<std::uint64_t>::max(), std::uint64_t{1} << 63}};
  EXPECT_EQ(UniformUnit(e), 0.0);
  EXPECT_EQ(UniformUnit(e), 1.0 - 0x1.0p-53);  // below 1
  EXPECT_EQ(UniformUnit(e), 0.5);
}

TEST(FiniteGeneratorsTest, SameSeedSameGameOtherSeedOtherGame) {
  const NormalFormGame g1 = RandomIntegerGame({3, 4}, -5, 5, 42);
  const NormalFormGame g2 = RandomIntegerGame({3, 4}, -5, 5, 42);
  const NormalFormGame g3 = RandomIntegerGame({3, 4}, -5, 5, 43);
  EXPECT_EQ(g1.payoff_table(0), g2.payoff_table(0));
  EXPECT_EQ(g1.payoff_table(1), g2.payoff_table(1));
  EXPECT_NE(g1.payoff_table(0), g3.payoff_table(0));
  for (int p = 0; p < 2; ++p)
    for (double u : g1.payoff_table(p)) {
      EXPECT_EQ(u, std::round(u));
      EXPECT_GE(u, -5);
      EXPECT_LE(u, 5);
    }
  const NormalFormGame r = RandomRealGame({4, 4}, -1.0, 2.0, 9);
  for (double u : r.payoff_table(1)) {
    EXPECT_GE(u, -1.0);
    EXPECT_LT(u, 2.0);
  }
}

TEST(FiniteGeneratorsTest, ZeroSumAndCoordinationHaveTheirStructure) {
  const NormalFormGame z = RandomZeroSumGame({3, 2, 2}, -4, 4, 5);
  for (std::size_t k = 0; k < z.num_profiles(); ++k)
    EXPECT_EQ(z.payoff_table(0)[k] + z.payoff_table(1)[k] + z.payoff_table(2)[k], 0.0);
  const NormalFormGame c = RandomCoordinationGame(3, 4, 1, 9, 5);
  for (std::size_t k = 0; k < c.num_profiles(); ++k) {
    const std::vector<int> a = c.Profile(k);
    const bool agree = a[0] == a[1] && a[1] == a[2];
    for (int p = 0; p < 3; ++p) {
      EXPECT_EQ(c.payoff_table(p)[k] > 0, agree);
      EXPECT_EQ(c.payoff_table(p)[k], c.payoff_table(0)[k]);
    }
  }
  EXPECT_THROW(RandomCoordinationGame(2, 2, 0, 3, 1), Error);
  EXPECT_THROW(RandomIntegerGame({2, 2}, 3, 2, 1), Error);
  EXPECT_THROW(RandomRealGame({2, 2}, 0, std::numeric_limits<double>::infinity(), 1), Error);
}

}  // namespace
}  // namespace gig::finite
