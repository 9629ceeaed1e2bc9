// The limits every document is held to at load time: UTF-8 text, a size
// limit, and the tree its aliases expand to (nodes, nesting, cycles), each a
// ConfigError with the file, line and key path, never a hang or a crash.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <fstream>
#include <string>

#include "catch_config_error.h"
#include "gig/config.h"
#include "gig/text.h"

namespace gig {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;
using gig::testing::Catch;

TEST(ConfigUtf8, InvalidByteIsRejectedWithItsLine) {
  const std::string text = "model: {game: g}\ngame:\n  players:\n    - name: \"a\xff\"\n";
  const ConfigError e = Catch([&] { LoadDocumentString(text, "<t>"); });
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.file(), "<t>");
  EXPECT_THAT(e.message(), HasSubstr("not valid UTF-8"));
}

TEST(ConfigUtf8, ValidMultibyteTextIsAccepted) {
  const Document doc = LoadDocumentString("name: \"λ₂ ρ₁₂ 😀\"\n", "<t>");
  EXPECT_EQ(doc.root["name"].as<std::string>(), "λ₂ ρ₁₂ 😀");
}

TEST(ConfigUtf8, OverrideValueIsChecked) {
  Document doc = LoadDocumentString("a: 1\n", "<t>");
  const ConfigError e = Catch([&] { ApplyOverride(doc, "a=\"\xc3\x28\""); });
  EXPECT_THAT(e.message(), HasSubstr("not valid UTF-8"));
}

TEST(ConfigSize, LargerThanTheLimitIsRejectedBeforeParsing) {
  const auto dir = boost::filesystem::temp_directory_path() /
                   boost::filesystem::unique_path("gig-limits-%%%%-%%%%");
  boost::filesystem::create_directories(dir);
  const std::string path = (dir / "big.yaml").string();
  {
    std::ofstream out(path);
    out << "a: \"";
    out << std::string(kMaxConfigBytes, 'x') << "\"\n";
  }
  const ConfigError e = Catch([&] { LoadDocumentFile(path); });
  boost::filesystem::remove_all(dir);
  EXPECT_EQ(e.file(), path);
  EXPECT_THAT(e.message(), HasSubstr("larger than " + std::to_string(kMaxConfigBytes)));
}

TEST(ConfigAliases, SelfReferenceIsACycleNamingItsKey) {
  const ConfigError e =
      Catch([&] { LoadDocumentString("model: {}\nsolver: &s [*s]\n", "<t>"); });
  EXPECT_EQ(e.path(), "solver[0]");
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.message(), HasSubstr("cycle"));
}

TEST(ConfigAliases, CycleThroughAMapIsFound) {
  const ConfigError e =
      Catch([&] { LoadDocumentString("game: &g\n  players:\n    - sub: *g\n", "<t>"); });
  EXPECT_EQ(e.path(), "game.players[0].sub");
  EXPECT_THAT(e.message(), HasSubstr("cycle"));
}

// A few hundred bytes whose aliases, nested 10 deep inside robots, expand to
// 10^10 nodes.
std::string AliasBomb() {
  std::string text = "model:\n  layers:\n    - robots:\n        - &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 10; ++k) {
    const std::string prev = "*a" + std::to_string(k - 1);
    text += "        - &a" + std::to_string(k) + " [";
    for (int i = 0; i < 10; ++i) text += (i ? ", " : "") + prev;
    text += "]\n";
  }
  return text;
}

TEST(ConfigAliases, BombIsStoppedAtTheNodeLimit) {
  const std::string text = AliasBomb();
  ASSERT_LT(text.size(), 4096u);
  const ConfigError e = Catch([&] { LoadDocumentString(text, "<t>"); });
  EXPECT_THAT(e.path(), ::testing::StartsWith("model.layers[0].robots"));
  EXPECT_THAT(e.message(), HasSubstr("more than " + std::to_string(kMaxConfigNodes) + " nodes"));
}

TEST(ConfigAliases, SharedValuesWithinTheLimitsAreFine) {
  const Document doc =
      LoadDocumentString("base: &b {x: 1, y: [1, 2]}\none: *b\ntwo: *b\n", "<t>");
  EXPECT_EQ(doc.root["two"]["y"][1].as<int>(), 2);
}

TEST(ConfigDepth, DeepNestingIsRejected) {
  std::string text = "a: ";
  for (int i = 0; i < kMaxConfigDepth + 5; ++i) text += "[";
  for (int i = 0; i < kMaxConfigDepth + 5; ++i) text += "]";
  const ConfigError e = Catch([&] { LoadDocumentString(text + "\n", "<t>"); });
  EXPECT_THAT(e.message(), HasSubstr("deeper than " + std::to_string(kMaxConfigDepth)));
  EXPECT_THAT(e.path(), ::testing::StartsWith("a[0][0]"));
}

TEST(ConfigAliases, OverrideValueIsChecked) {
  Document doc = LoadDocumentString("a: 1\n", "<t>");
  const ConfigError e = Catch([&] { ApplyOverride(doc, "a=&x [*x]"); });
  EXPECT_THAT(e.message(), HasSubstr("cycle"));
}

TEST(Names, RuleAndLimit) {
  EXPECT_TRUE(IsName("uav"));
  EXPECT_TRUE(IsName("ugv.3"));
  EXPECT_TRUE(IsName("_x-1"));
  EXPECT_TRUE(IsName(std::string(kMaxNameLength, 'a')));
  EXPECT_FALSE(IsName(std::string(kMaxNameLength + 1, 'a')));
  EXPECT_FALSE(IsName(""));
  EXPECT_FALSE(IsName("-a"));
  EXPECT_FALSE(IsName(".a"));
  EXPECT_FALSE(IsName("a b"));
  EXPECT_FALSE(IsName("λ"));
  EXPECT_FALSE(IsName("a\n"));
}

TEST(Printable, ShortensAndEscapes) {
  EXPECT_EQ(Printable("a\"b\\c\n"), "a\\\"b\\\\c\\n");
  EXPECT_EQ(Printable("a\xff"), "a\\xFF");
  EXPECT_EQ(Printable("λ₂"), "λ₂");
  const std::string shown = Printable(std::string(1000, 'x'));
  EXPECT_EQ(shown, std::string(60, 'x') + "…(1000 bytes)");
}

TEST(Utf8, FirstInvalidByte) {
  EXPECT_EQ(FirstInvalidUtf8("abc"), 3u);
  EXPECT_EQ(FirstInvalidUtf8("ab\xc0\xaf"), 2u);          // overlong '/'
  EXPECT_EQ(FirstInvalidUtf8("\xed\xa0\x80"), 0u);        // a surrogate
  EXPECT_EQ(FirstInvalidUtf8("\xf4\x90\x80\x80"), 0u);    // above U+10FFFF
  EXPECT_EQ(FirstInvalidUtf8("x\xe2\x82"), 1u);           // cut short
  EXPECT_EQ(FirstInvalidUtf8("\xf0\x9f\x98\x80"), 4u);    // 😀
}

}  // namespace
}  // namespace gig
