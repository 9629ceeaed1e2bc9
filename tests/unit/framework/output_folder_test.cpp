// The output folder of a run: checked and locked before anything is solved,
// results published as one pair, no temporary file left behind.
#include <fcntl.h>
#include <sys/mount.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

#include "gig/fnv1a.h"
#include "gig/output_folder.h"
#include "temp_files.h"
#include "gig/result_pair.h"

namespace gig {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;

std::string FreshDir(const std::string& name) { return testing::FreshDir("outfolder", name); }
std::string Read(const std::string& path) { return testing::ReadFile(path); }

std::set<std::string> Names(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

std::string OpenError(const std::string& dir) {
  try {
    OutputFolder folder(dir);
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

Json Result(int marker) { return Json{{"format", "gig-run"}, {"format_version", kRunFormatVersion}, {"marker", marker}}; }

TEST(Fnv1a64, MatchesThePublishedTestVectors) {
  // From the FNV reference test suite (Landon Curt Noll).
  EXPECT_EQ(Fnv1a64Hex(""), "cbf29ce484222325");
  EXPECT_EQ(Fnv1a64Hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(Fnv1a64Hex("foobar"), "85944171f73967e8");
}

TEST(OutputFolder, RefusesWhatIsNoWritableFolder) {
  const std::string dir = FreshDir("refuse");
  std::ofstream(dir + "/file") << "x";
  EXPECT_NE(OpenError(""), "");
  EXPECT_NE(OpenError(dir + "/file").find("not a folder"), std::string::npos) << OpenError(dir + "/file");
  EXPECT_NE(OpenError(dir + "/file/sub").find("Not a directory"), std::string::npos)
      << OpenError(dir + "/file/sub");
  EXPECT_NE(OpenError("/dev/null").find("not a folder"), std::string::npos);
  EXPECT_NE(OpenError("/proc/self"), "");
  EXPECT_EQ(Names(dir), std::set<std::string>{"file"});
}

TEST(OutputFolder, RefusesAReadOnlyFileSystem) {
  const std::string dir = FreshDir("readonly") + "/ro";
  fs::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", MS_RDONLY, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a read-only tmpfs here (needs root)";
  const std::string error = OpenError(dir);
  ::umount(dir.c_str());
  EXPECT_NE(error.find("Read-only file system"), std::string::npos) << error;
}

TEST(OutputFolder, ASecondHolderFailsAtOnceNamingThePid) {
  const std::string dir = FreshDir("lock");
  OutputFolder first(dir);
  const std::string error = OpenError(dir);
  EXPECT_NE(error.find("in use by another gig run (PID " + std::to_string(::getpid()) + ")"),
            std::string::npos)
      << error;
}

TEST(OutputFolder, TheLockIsFreeAgainOnceTheHolderIsGone) {
  const std::string dir = FreshDir("relock");
  { OutputFolder first(dir); }
  EXPECT_EQ(OpenError(dir), "");
}

TEST(OutputFolder, PublishesAPairThatMatchesAndNoTemporaryFile) {
  const std::string dir = FreshDir("publish");
  OutputFolder folder(dir);
  folder.Publish(Result(1), "step\n0\n");
  EXPECT_EQ(Names(dir), (std::set<std::string>{kLockFileName, "run.json", "steps.csv"}));
  EXPECT_EQ(Read(dir + "/steps.csv"), "step\n0\n");
  const Json run = Json::parse(Read(dir + "/run.json"));
  EXPECT_EQ(run["marker"], 1);
  EXPECT_EQ(run["steps_csv"]["bytes"], 7);
  EXPECT_EQ(run["steps_csv"]["fnv1a64"], Fnv1a64Hex("step\n0\n"));
  EXPECT_EQ(ResultPairProblem(dir + "/run.json", Read(dir + "/run.json")), std::nullopt);
}

TEST(OutputFolder, RunJsonIsTheResultWithItsTableRecordLastAsDumpWritesIt) {
  // Written without a copy of the result: the text must be what dump(1)
  // makes of the result with steps_csv added, nested values and all.
  const std::string csv = "step,x\n0,1\n";
  Json nested = Json::parse(R"({"a": [1, {"b": "two\nlines"}, [], {}], "c": {"d": null}, "e": 1.5})");
  for (Json result : {Result(1), nested, Json::object(),
                      Json{{"steps_csv", "replaced"}, {"f", 1}}}) {
    const std::string dir = FreshDir("text");
    OutputFolder folder(dir);
    folder.Publish(result, csv);
    Json expected = result;
    expected["steps_csv"] = StepsTableRecord(csv);
    EXPECT_EQ(Read(dir + "/run.json"), expected.dump(1) + "\n") << result.dump();
  }
}

TEST(ResultPair, ATableOfAnotherRunIsRefusedNamingBothFiles) {
  const std::string dir = FreshDir("mismatch");
  OutputFolder folder(dir);
  folder.Publish(Result(1), "step\n0\n");
  std::ofstream(dir + "/steps.csv", std::ios::binary) << "step\n0\n1\n";  // another run's table
  const auto problem = ResultPairProblem(dir + "/run.json", Read(dir + "/run.json"));
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find(dir + "/run.json and " + dir + "/steps.csv are not one result"),
            std::string::npos)
      << *problem;
}

TEST(ResultPair, ARunJsonAloneIsFine) {
  const std::string dir = FreshDir("alone");
  const std::string text = Result(1).dump();
  std::ofstream(dir + "/run.json") << text;
  EXPECT_EQ(ResultPairProblem(dir + "/run.json", text), std::nullopt);
}

TEST(OutputFolder, OpeningRemovesTemporaryFilesOfAKilledRun) {
  const std::string dir = FreshDir("stale");
  for (const char* name : {"run.json.tmp", "steps.csv.tmp", "run.json.tmp-123-0", "keep.txt"})
    std::ofstream(dir + "/" + name) << "x";
  OutputFolder folder(dir);
  EXPECT_EQ(Names(dir), (std::set<std::string>{kLockFileName, "keep.txt"}));
}

TEST(WriteAll, AFullDeviceFailsWithTheSystemsReason) {
  const int fd = ::open("/dev/full", O_WRONLY);
  ASSERT_GE(fd, 0);
  try {
    WriteAll(fd, std::string(100000, 'x'), "OUT/steps.csv");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cannot write OUT/steps.csv: No space left on device");
  }
  ::close(fd);
}

TEST(OutputFolder, AFullDiskKeepsThePreviousPairAndLeavesNoTemporaryFile) {
  const std::string dir = FreshDir("full") + "/disk";
  fs::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root)";
  std::string error;
  std::set<std::string> names;
  std::string run;
  std::optional<std::string> problem;
  {
    OutputFolder folder(dir);
    folder.Publish(Result(1), "step\n0\n");
    // Room for the new run.json, none for the new steps.csv with it.
    try {
      folder.Publish(Result(2), std::string(40 * 1024, 's'));
      folder.Publish(Result(3), std::string(40 * 1024, 't'));
    } catch (const Error& e) {
      error = e.what();
    }
    names = Names(dir);
    run = Read(dir + "/run.json");
    problem = ResultPairProblem(dir + "/run.json", run);
  }
  ::umount(dir.c_str());
  EXPECT_NE(error.find("cannot write " + dir + "/steps.csv: No space left on device"), std::string::npos)
      << error;
  EXPECT_EQ(names, (std::set<std::string>{kLockFileName, "run.json", "steps.csv"}));
  EXPECT_EQ(Json::parse(run)["marker"], 2);  // the last pair that fitted, whole
  EXPECT_EQ(problem, std::nullopt);
}

}  // namespace
}  // namespace gig
