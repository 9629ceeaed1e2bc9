// Helpers for integration tests: run example files through the real
// registry and plugins, and run the gig program as a user would.
#pragma once

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "temp_dir_cleanup.h"
#include "gig/config.h"
#include "gig/registry.h"
#include "gig/runner.h"

namespace gig::testing {

inline std::string ExamplePath(const std::string& relative) {
  return std::string(GIG_SOURCE_DIR) + "/examples/" + relative;
}

inline const Registry& BuiltRegistry() {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  return *registry;
}

inline RunReport RunExample(const std::string& relative, const std::string& output_dir = "") {
  Document doc = LoadDocumentFile(ExamplePath(relative));
  RunOptions options;
  options.output_dir = output_dir;
  return RunDocument(BuiltRegistry(), doc, options);
}

struct CommandResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// Runs `gig <args>` from the build tree; returns its exit status and output.
// `env` (e.g. "PATH=/nonexistent") is set for the program alone.
// The gig program under test: this build's, or GIG_TEST_GIG (e.g. another
// build's, to run the same checks against it).
inline std::string GigProgram() {
  const char* other = std::getenv("GIG_TEST_GIG");
  return other && *other ? other : std::string(GIG_BINARY_DIR) + "/bin/gig";
}

inline CommandResult RunGig(const std::string& args, const std::string& env = "") {
  const std::string cmd = (env.empty() ? "" : "env " + env + " ") + GigProgram() + " " + args + " 2>&1";
  CommandResult r;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return r;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), pipe.get())) r.output += buf.data();
  const int raw = pclose(pipe.release());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

// A fresh empty folder under the system temp dir, removed at exit.
inline std::string TempDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("gig-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RemoveAtExit(dir);
  return dir.string();
}

}  // namespace gig::testing
