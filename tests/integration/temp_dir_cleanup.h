// Test folders under the system temp dir, removed when the test program
// exits, so that a run of the suite leaves nothing behind. A test that
// crashes keeps its folder for a look; GIG_TEST_KEEP_DIRS=1 keeps them all.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string_view>
#include <system_error>
#include <vector>

namespace gig::testing {

inline void RemoveAtExit(const std::filesystem::path& dir) {
  struct Made {
    std::mutex mutex;
    std::vector<std::filesystem::path> dirs;
    const pid_t owner = ::getpid();  // a forked child that exits leaves them be
    ~Made() {
      const char* keep = std::getenv("GIG_TEST_KEEP_DIRS");
      if (::getpid() != owner || (keep && *keep && std::string_view(keep) != "0")) return;
      for (const auto& d : dirs) {
        std::error_code ec;  // a folder a test removed itself is fine
        std::filesystem::remove_all(d, ec);
      }
    }
  };
  static Made made;
  std::lock_guard lock(made.mutex);
  made.dirs.push_back(dir);
}

}  // namespace gig::testing
