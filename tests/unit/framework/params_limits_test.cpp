// What the typed reader refuses on its own: non-finite numbers (unless the
// schema allows them), integers beyond the target type, strings that are not
// names where a name is asked for; and how long values read in messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "catch_config_error.h"
#include "gig/params.h"
#include "gig/text.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
using gig::testing::Catch;

const SourceInfo kSource{"case.yaml"};

ConfigError ErrorOf(const std::string& text, const Schema& schema) {
  return Catch([&] { Validate(YAML::Load(text), schema, "p", kSource); });
}

TEST(FiniteNumbers, InfNanAndOverflowAreRejected) {
  Schema s;
  s.Double("max_move", "").Default(0.2).Min(0.0, true);
  s.Double("z", "").Default(0.0);
  for (const std::string v : {".inf", "-.inf", ".nan", ".NaN", "1e999", "-1e999"}) {
    const ConfigError e = ErrorOf("z: " + v, s);
    EXPECT_EQ(e.path(), "p.z") << v;
    EXPECT_EQ(e.line(), 1) << v;
    EXPECT_THAT(e.message(), HasSubstr("expected a number")) << v;
  }
  // `> 0` alone let .inf through.
  EXPECT_THAT(ErrorOf("max_move: .inf", s).message(), HasSubstr("numbers must be finite"));
}

TEST(FiniteNumbers, NumberListItemsAreFinite) {
  Schema s;
  s.NumberList("at", "").Default(std::vector<double>{0, 0});
  const ConfigError e = ErrorOf("at: [1, .inf]", s);
  EXPECT_EQ(e.path(), "p.at[1]");
}

TEST(FiniteNumbers, ListsOfNumberListsAreFiniteAndBounded) {
  Schema s;
  s.ListOfScalars("robots", ParamType::kNumberList, "").Required().Min(-1e6).Max(1e6);
  EXPECT_EQ(ErrorOf("robots: [[0, 0], [1, .nan]]", s).path(), "p.robots[1][1]");
  EXPECT_THAT(ErrorOf("robots: [[0, 1e308]]", s).message(),
              HasSubstr("expected a number in [-1000000, 1000000], got 1e308"));
  EXPECT_NO_THROW(Validate(YAML::Load("robots: [[0, 1e6], [-1e6, 3]]"), s, "p", kSource));
}

TEST(FiniteNumbers, ASchemaMayAllowThem) {
  Schema s;
  s.Double("limit", "").Default(1.0).AllowNonFinite();
  const YAML::Node out = Validate(YAML::Load("limit: .inf"), s, "p", kSource);
  EXPECT_TRUE(std::isinf(Params(out, "p", kSource).GetDouble("limit")));
}

TEST(Integers, ReadAs64BitThenHeldToBoundsAndInt) {
  Schema s;
  s.Int("start", "").Required().Min(1);
  s.Int("cap", "").Default(1).Max(10);
  // 10^12 is read as itself, not wrapped to an int.
  EXPECT_THAT(ErrorOf("start: 1000000000000", s).message(),
              HasSubstr("got 1000000000000 (beyond 2147483647"));
  EXPECT_EQ(ErrorOf("start: 1\ncap: 1000000000000", s).message(),
            "expected an integer ≤ 10, got 1000000000000");
  EXPECT_THAT(ErrorOf("start: 99999999999999999999999", s).message(),
              HasSubstr("beyond the range of a 64-bit integer"));
  const YAML::Node out = Validate(YAML::Load("start: 2147483647"), s, "p", kSource);
  EXPECT_EQ(Params(out, "p", kSource).GetInt("start"), 2147483647);
}

TEST(NameParams, AreCheckedWithTheirPath) {
  Schema s;
  s.String("name", "").Required().AsName();
  EXPECT_NO_THROW(Validate(YAML::Load("name: ugv.3"), s, "p", kSource));
  for (const std::string v : {"\"a b\"", "\"\"", "-x", "\"x/y\"", "\"a\\tb\""}) {
    const ConfigError e = ErrorOf("name: " + v, s);
    EXPECT_EQ(e.path(), "p.name") << v;
    EXPECT_THAT(e.message(), HasSubstr(NameRule())) << v;
  }
  const ConfigError e = ErrorOf("name: " + std::string(kMaxNameLength + 1, 'a'), s);
  EXPECT_THAT(e.message(), HasSubstr("…(129 bytes)"));
}

TEST(Messages, LongValuesAreShortened) {
  Schema s;
  s.Double("x", "").Default(0.0);
  const std::string big(1'000'000, 'y');
  const ConfigError e = ErrorOf("x: " + big, s);
  EXPECT_LT(e.message().size(), 200u);
  EXPECT_THAT(e.message(), HasSubstr("(1000000 bytes)"));
}

}  // namespace
}  // namespace gig
