#include "gnuplot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gig::plot {

namespace fs = std::filesystem;

namespace {

bool IsExecutable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string FindGnuplot() {
  if (const char* chosen = std::getenv("GIG_GNUPLOT"); chosen && *chosen) {
    if (IsExecutable(chosen)) return chosen;
    throw PlotError(std::string("GIG_GNUPLOT names ") + chosen +
                    ", which is not an executable file; unset it to use gnuplot from PATH "
                    "(Debian package gnuplot-nox)");
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "gnuplot";
    if (IsExecutable(candidate)) return candidate.string();
  }
  throw PlotError(
      "gnuplot not found on PATH: the figures are drawn by gnuplot; install the Debian package "
      "gnuplot-nox (apt-get install gnuplot-nox)");
}

void RunGnuplot(const std::string& gnuplot, const std::string& script, const std::string& workdir) {
  const std::string log = (fs::path(workdir) / "gnuplot.log").string();
  const std::string cmd = "cd " + Quote(workdir) + " && " + Quote(gnuplot) + " " + Quote(script) + " >" +
                          Quote(log) + " 2>&1";
  const int raw = std::system(cmd.c_str());
  if (raw == 0) return;
  std::ifstream in(log);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const std::string status = WIFEXITED(raw) ? "exit status " + std::to_string(WEXITSTATUS(raw)) : "killed";
  throw PlotError("gnuplot failed (" + status + ") on " + script + (text.empty() ? "" : ":\n" + text));
}

}  // namespace gig::plot
