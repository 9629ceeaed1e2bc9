// Helpers of the registry tests: what the process has loaded, a scoped
// environment variable, a temporary folder.
#pragma once

#include <dlfcn.h>
#include <link.h>

#include <boost/filesystem.hpp>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

namespace gig {

namespace fs = boost::filesystem;

inline bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Whether a library whose path ends in `file_name` is in the loader's list.
inline bool InLinkMap(const std::string& file_name) {
  struct Search {
    std::string file_name;
    bool found = false;
  } search{file_name};
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        std::string name = info->dlpi_name ? info->dlpi_name : "";
        if (name.size() >= s->file_name.size() &&
            name.compare(name.size() - s->file_name.size(), s->file_name.size(),
                         s->file_name) == 0) {
          s->found = true;
        }
        return 0;
      },
      &search);
  return search.found;
}

// Whether any page of `file_name` is mapped into the process.
inline bool InProcMaps(const std::string& file_name) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    if (Contains(line, "/" + file_name)) return true;
  }
  return false;
}

// Sets an environment variable for one test, restoring it afterwards.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// A temporary folder removed at the end of the test.
class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / fs::unique_path("gig-reg-%%%%%%%%")) {
    fs::create_directories(path_);
    path_ = fs::canonical(path_);
  }
  ~TempDir() {
    boost::system::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

}  // namespace gig
