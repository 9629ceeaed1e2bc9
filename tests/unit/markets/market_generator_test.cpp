// The `markets` generator: seeded, within its ranges, and a leader for each
// follower it names.
#include <gtest/gtest.h>

#include "gig/error.h"
#include "gig/params.h"
#include "market_generator.h"

namespace gig::markets::gen {
namespace GIG_TEST_LOCAL {

Json Generate(const std::string& yaml, std::uint64_t seed) {
  const YAML::Node node = Validate(YAML::Load(yaml), MarketGenerator::ParamSchema(), "", SourceInfo{});
  auto g = MarketGenerator::Create(CreateContext{Params(node, "", SourceInfo{}), nullptr, nullptr});
  return dynamic_cast<Generator&>(*g).Generate(seed);
}

TEST(MarketGenerator, SeededDrawsWithinTheirRanges) {
  const std::string params = "{firms: 6, a: [80, 120], b: [1, 3], cost: [0.1, 0.4], leaders: 2}";
  EXPECT_EQ(Generate(params, 4).dump(), Generate(params, 4).dump());
  EXPECT_NE(Generate(params, 4).dump(), Generate(params, 5).dump());
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Json doc = Generate(params, seed);
    const double a = doc["model"]["a"].get<double>(), b = doc["model"]["b"].get<double>();
    EXPECT_GE(a, 80);
    EXPECT_LE(a, 120);
    EXPECT_GE(b, 1);
    EXPECT_LE(b, 3);
    ASSERT_EQ(doc["model"]["firms"].size(), 6u);
    for (const Json& f : doc["model"]["firms"]) {
      EXPECT_GE(f["cost"].get<double>(), 0.1 * a - 1e-4);
      EXPECT_LE(f["cost"].get<double>(), 0.4 * a + 1e-4);
    }
  }
  const Json doc = Generate(params, 1);
  const Json& players = doc["game"]["players"];
  EXPECT_EQ(players[0]["anticipates"]["follower"]["firm"], "F2");
  EXPECT_EQ(players[2]["anticipates"]["follower"]["firm"], "F4");
  EXPECT_FALSE(players[4].contains("anticipates"));
}

TEST(MarketGenerator, BadRangesAndTooManyLeadersAreErrorsNamingTheKey) {
  auto path = [](const std::string& yaml) {
    try {
      Generate(yaml, 1);
    } catch (const ConfigError& e) {
      return e.path();
    }
    return std::string("no error");
  };
  EXPECT_EQ(path("{firms: 3, leaders: 2}"), "leaders");
  EXPECT_EQ(path("{a: [100, 50]}"), "a");
  EXPECT_EQ(path("{cost: [0.2]}"), "cost");
  EXPECT_EQ(path("{cost: [0.2, 1.5]}"), "cost[1]");
  EXPECT_EQ(path("{b: [0, 1]}"), "b[0]");
  EXPECT_EQ(path("{firms: 5000}"), "firms");
}

}  // namespace
}  // namespace gig::markets::gen
