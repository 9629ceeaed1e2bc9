// Only regular files are read or replaced: a FIFO would block an open for
// ever, a device never ends, and a rename onto a device node replaces it.
// The devices are reached through links in a temporary folder; no test
// writes to one.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gig/config.h"
#include "gig/file_kind.h"
#include "gig/output_folder.h"
#include "temp_files.h"

namespace gig {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;

std::string FreshDir(const std::string& name) { return testing::FreshDir("filekind", name); }
std::string Read(const std::string& path) { return testing::ReadFile(path); }

bool IsFifo(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

TEST(NonRegularKind, NamesWhatIsThereAfterLinks) {
  const std::string dir = FreshDir("kinds");
  std::ofstream(dir + "/file") << "x";
  ASSERT_EQ(::mkfifo((dir + "/fifo").c_str(), 0644), 0);
  fs::create_symlink("/dev/null", dir + "/null");
  fs::create_symlink(dir + "/fifo", dir + "/to-fifo");
  fs::create_symlink(dir + "/file", dir + "/to-file");
  fs::create_symlink(dir + "/nothing", dir + "/dangling");
  EXPECT_EQ(NonRegularKind(dir + "/file"), "");
  EXPECT_EQ(NonRegularKind(dir + "/missing"), "");
  EXPECT_EQ(NonRegularKind(dir + "/to-file"), "");
  EXPECT_EQ(NonRegularKind(dir + "/dangling"), "");
  EXPECT_EQ(NonRegularKind(dir), "a folder");
  EXPECT_EQ(NonRegularKind(dir + "/fifo"), "a FIFO");
  EXPECT_EQ(NonRegularKind(dir + "/to-fifo"), "a FIFO");
  EXPECT_EQ(NonRegularKind(dir + "/null"), "a character device");
}

TEST(WriteFileAtomically, RefusesAFifoALinkToItAndALinkToADeviceAndLeavesThem) {
  const std::string dir = FreshDir("write");
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  fs::create_symlink(fifo, dir + "/to-fifo");
  fs::create_symlink("/dev/null", dir + "/null");
  for (const std::string target : {fifo, dir + "/to-fifo", dir + "/null", dir}) {
    try {
      WriteFileAtomically(target, "x");
      ADD_FAILURE() << target << ": written";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find(target + ": it is a"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(IsFifo(fifo));
  EXPECT_TRUE(fs::is_symlink(dir + "/to-fifo"));
  EXPECT_TRUE(fs::is_symlink(dir + "/null"));
  // Nothing else was made (no temporary file left).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3);
}

TEST(WriteFileAtomically, ReplacesARegularFileAndALinkToOneIsReplacedByTheFile) {
  const std::string dir = FreshDir("replace");
  std::ofstream(dir + "/old") << "old";
  std::ofstream(dir + "/target") << "target";
  fs::create_symlink(dir + "/target", dir + "/link");
  WriteFileAtomically(dir + "/old", "new");
  WriteFileAtomically(dir + "/link", "new");
  EXPECT_EQ(Read(dir + "/old"), "new");
  EXPECT_FALSE(fs::is_symlink(dir + "/link"));
  EXPECT_EQ(Read(dir + "/link"), "new");
  EXPECT_EQ(Read(dir + "/target"), "target");  // the rename replaced the link, not what it named
}

TEST(CheckOutputFile, NamesThePathAndWhatWasExpected) {
  const std::string dir = FreshDir("check");
  std::ofstream(dir + "/file") << "x";
  auto message = [](const std::string& path, bool folder_must_exist = true) {
    try {
      CheckOutputFile(path, folder_must_exist);
    } catch (const OutputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(dir + "/file"), "");
  EXPECT_EQ(message(dir + "/new"), "");
  EXPECT_EQ(message(dir), "output file " + dir +
                              ": it is a folder; expected a regular file (replaced) or a name that does not exist yet");
  EXPECT_EQ(message(dir + "/no/new"), "output file " + dir + "/no/new: its folder " + dir + "/no does not exist");
  EXPECT_EQ(message(dir + "/no/new", false), "");
  EXPECT_EQ(message(dir + "/file/new"), "output file " + dir + "/file/new: " + dir + "/file is not a folder");
  EXPECT_NE(message(""), "");
}

TEST(MakeOutputFolder, RefusesAFileOrAFifoWithOutputError) {
  const std::string dir = FreshDir("folder");
  std::ofstream(dir + "/file") << "x";
  ASSERT_EQ(::mkfifo((dir + "/fifo").c_str(), 0644), 0);
  EXPECT_THROW(MakeOutputFolder(dir + "/file"), OutputError);
  EXPECT_THROW(MakeOutputFolder(dir + "/fifo"), OutputError);
  EXPECT_THROW(MakeOutputFolder(dir + "/file/under"), OutputError);
  MakeOutputFolder(dir + "/a/b");
  EXPECT_TRUE(fs::is_directory(dir + "/a/b"));
}

// In a child, so that an open that blocks ends the test (SIGALRM) instead of hanging it.
TEST(LoadDocumentFile, AFifoIsRefusedAtOnce) {
  const std::string dir = FreshDir("read");
  const std::string fifo = dir + "/config.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::alarm(10);
    try {
      LoadDocumentFile(fifo);
    } catch (const ConfigError& e) {
      ::_exit(std::string(e.what()).find("cannot read config file: it is a FIFO, not a regular file") !=
                      std::string::npos
                  ? 0
                  : 3);
    } catch (...) {
      ::_exit(4);
    }
    ::_exit(5);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << (WIFSIGNALED(status) ? "blocked until killed" : "exit " + std::to_string(WEXITSTATUS(status)));
}

TEST(ReadRegularFile, ReadsAtMostOneBytePastTheLimitAndRefusesAFolder) {
  const std::string dir = FreshDir("limit");
  std::ofstream(dir + "/big") << std::string(1000, 'x');
  EXPECT_EQ(ReadRegularFile(dir + "/big", 10).size(), 11u);
  EXPECT_EQ(ReadRegularFile(dir + "/big", 5000).size(), 1000u);
  try {
    ReadRegularFile(dir, 10);
    ADD_FAILURE() << "read a folder";
  } catch (const InputFileError& e) {
    EXPECT_EQ(e.reason(), "it is a folder, not a regular file");
  }
  try {
    ReadRegularFile(dir + "/missing", 10);
    ADD_FAILURE() << "read nothing";
  } catch (const InputFileError& e) {
    EXPECT_EQ(e.reason(), "No such file or directory");
  }
}

}  // namespace
}  // namespace gig
