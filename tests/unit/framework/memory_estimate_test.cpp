// The memory limit and its check (gig/memory_estimate.h): sizes as a user
// writes them, the limit's precedence, and the refusal's message.
#include "gig/memory_estimate.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>
#include <stdexcept>

#include "gig/error.h"

namespace gig {
namespace GIG_TEST_LOCAL {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

// Every test leaves the process's limit as it found it.
class MemoryLimitTest : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("GIG_MAX_MEMORY"); SetMemoryLimit(std::nullopt); }
  void TearDown() override { unsetenv("GIG_MAX_MEMORY"); SetMemoryLimit(std::nullopt); }
};

TEST(ParseByteSize, ReadsSizesInPowersOf1024) {
  EXPECT_EQ(ParseByteSize("8G"), 8 * kGiB);
  EXPECT_EQ(ParseByteSize("8GiB"), 8 * kGiB);
  EXPECT_EQ(ParseByteSize("8gb"), 8 * kGiB);
  EXPECT_EQ(ParseByteSize("512M"), 512.0 * 1024 * 1024);
  EXPECT_EQ(ParseByteSize("1.5T"), 1.5 * 1024 * kGiB);
  EXPECT_EQ(ParseByteSize("3K"), 3072.0);
  EXPECT_EQ(ParseByteSize("1000"), 1000.0);
  EXPECT_EQ(ParseByteSize("1000B"), 1000.0);
  EXPECT_TRUE(std::isinf(ParseByteSize("none")));
}

TEST(ParseByteSize, RefusesWhatIsNoSize) {
  for (const char* bad : {"", "G", "0", "-1G", "8X", "8 G", "inf", "nan", "1e999", "0x10",
                          "none8", "8GG", "1e-300", "99999999999999999999999999999999999T"})
    EXPECT_THROW(ParseByteSize(bad), std::invalid_argument) << "'" << bad << "'";
  try {
    ParseByteSize("lots");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected a size such as 8G"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'lots'"), std::string::npos);
  }
}

TEST(FormatBytes, PicksTheLargestUnitBelowTheValue) {
  EXPECT_EQ(FormatBytes(512), "512 B");
  EXPECT_EQ(FormatBytes(1536), "1.5 KiB");
  EXPECT_EQ(FormatBytes(8 * kGiB), "8.0 GiB");
  EXPECT_EQ(FormatBytes(INFINITY), "unlimited");
}

TEST_F(MemoryLimitTest, DefaultsToTheMachinesMemoryThenTheEnvironmentThenTheOption) {
  const MemoryLimit machine = CurrentMemoryLimit();
  EXPECT_GT(machine.bytes, 64.0 * 1024 * 1024);  // any machine that builds gig
  EXPECT_TRUE(std::isfinite(machine.bytes));

  setenv("GIG_MAX_MEMORY", "3G", 1);
  EXPECT_EQ(CurrentMemoryLimit().bytes, 3 * kGiB);
  EXPECT_EQ(CurrentMemoryLimit().source, "GIG_MAX_MEMORY");

  SetMemoryLimit(MemoryLimit{2 * kGiB, "--max-memory 2G"});
  EXPECT_EQ(CurrentMemoryLimit().bytes, 2 * kGiB);  // the option wins
  SetMemoryLimit(std::nullopt);
  EXPECT_EQ(CurrentMemoryLimit().bytes, 3 * kGiB);
}

TEST_F(MemoryLimitTest, ABadEnvironmentValueIsAConfigErrorNamingIt) {
  setenv("GIG_MAX_MEMORY", "plenty", 1);
  try {
    CurrentMemoryLimit();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "GIG_MAX_MEMORY");
  }
}

TEST_F(MemoryLimitTest, RequireMemoryRefusesAboveTheLimitNamingTheLargestParts) {
  SetMemoryLimit(MemoryLimit{10 * kGiB, "--max-memory 10G"});
  const MemoryPlan fits{{6 * kGiB, "for A"}, {4 * kGiB, "for B"}};
  EXPECT_NO_THROW(RequireMemory(fits, "model", 3, "net.yaml"));  // equal to the limit: fits
  const MemoryPlan too_much{{1.0, "for D"}, {6 * kGiB, "for A"}, {2 * kGiB, "for C"},
                            {3 * kGiB, "for B"}};
  try {
    RequireMemory(too_much, "model", 3, "net.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "model");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.file(), "net.yaml");
    const std::string m = e.message();
    EXPECT_NE(m.find("about 11.0 GiB"), std::string::npos) << m;
    EXPECT_NE(m.find("6.0 GiB for A; 3.0 GiB for B; 2.0 GiB for C"), std::string::npos) << m;
    EXPECT_EQ(m.find("for D"), std::string::npos) << m;  // only the three largest
    EXPECT_NE(m.find("limit of 10.0 GiB (--max-memory 10G)"), std::string::npos) << m;
    EXPECT_NE(m.find("--max-memory SIZE"), std::string::npos) << m;
  }
  SetMemoryLimit(MemoryLimit{INFINITY, "--max-memory none"});
  EXPECT_NO_THROW(RequireMemory(too_much, "model", 3, "net.yaml"));
}

TEST_F(MemoryLimitTest, OnlyTheLargestTransientPartCounts) {
  // Two solver workspaces, used one after the other, beside what is kept.
  const MemoryPlan plan{{1 * kGiB, "kept"},
                        {6 * kGiB, "for one solve", true},
                        {5 * kGiB, "for another solve", true}};
  EXPECT_EQ(TotalBytes(plan), 7 * kGiB);
  SetMemoryLimit(MemoryLimit{7 * kGiB, "--max-memory 7G"});
  EXPECT_NO_THROW(RequireMemory(plan, "model", -1, ""));
  SetMemoryLimit(MemoryLimit{6.5 * kGiB, "--max-memory 6.5G"});
  try {
    RequireMemory(plan, "model", -1, "");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(e.message().find("6.0 GiB for one solve; 1.0 GiB kept"), std::string::npos)
        << e.message();
    EXPECT_EQ(e.message().find("another solve"), std::string::npos) << e.message();
  }
}

TEST(ResidentBytes, IsWhatTheKernelSaysThisProcessHolds) {
  const double before = ResidentBytes();
  EXPECT_GT(before, 1024.0 * 1024.0);  // a test program with gtest and libgig loaded
  std::vector<char> block(64 << 20, 1);  // 64 MiB, touched
  EXPECT_GE(ResidentBytes(), before + 60.0 * 1024 * 1024);
  EXPECT_EQ(block[12345], 1);
  // The same count as /proc/self/status's VmRSS (kB), read its own way.
  std::ifstream status("/proc/self/status");
  double vm_rss_kb = -1.0;
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) vm_rss_kb = std::stod(line.substr(6));
  ASSERT_GT(vm_rss_kb, 0.0);
  EXPECT_NEAR(ResidentBytes(), vm_rss_kb * 1024.0, 1024.0 * 1024.0);
}

}  // namespace
}  // namespace gig
