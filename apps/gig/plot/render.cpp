#include "render.h"

#include <signal.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include "gig/file_kind.h"
#include "gig/output_folder.h"
#include "gnuplot.h"
#include "style.h"
#include "svg_text.h"

namespace gig::plot {

namespace fs = std::filesystem;

namespace {

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const fs::path& p, const std::string& text) {
  errno = 0;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw PlotError("cannot write " + p.string() + ": " + (errno ? std::strerror(errno) : "write failed"));
}

// A rename replaces what is at `path`: a regular file, never a device, a
// FIFO or a folder (a rename onto /dev/full would replace the device node).
void RefuseToReplace(const std::string& path) {
  if (const std::string kind = NonRegularKind(path); !kind.empty())
    throw OutputError("cannot write " + path + ": it is " + kind +
                      "; expected a regular file (replaced) or a name that does not exist yet");
}

// gnuplot says nothing when a disk is full: "" or ": No space left on device".
std::string FullDisk(const std::string& folder) {
  struct statvfs fs {};
  if (::statvfs(folder.c_str(), &fs) != 0 || fs.f_bavail > 0) return "";
  return std::string(": ") + std::strerror(ENOSPC);
}

// The staging folders of this process that exist now.
std::mutex g_staging_mutex;
std::set<std::string> g_staging;

// A staging folder name "<base>" or "<base>-<n>" whose base ends in
// ".tmp-<pid>": the pid, or 0 when `name` is not one for `prefix`.
long StagingPid(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return 0;
  const std::string rest = name.substr(prefix.size());
  const std::size_t digits = std::min(rest.find_first_not_of("0123456789"), rest.size());
  if (digits == 0 || digits > 9) return 0;
  if (digits < rest.size() && (rest[digits] != '-' || rest.size() == digits + 1 ||
                               rest.find_first_not_of("0123456789", digits + 1) != std::string::npos))
    return 0;
  return std::stol(rest.substr(0, digits));
}

// Staging folders for the same destination left by processes that are gone.
void RemoveStaleStaging(const fs::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const long pid = StagingPid(entry.path().filename().string(), prefix);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to ask
    std::error_code ignored;
    if (entry.is_directory(ignored) && !entry.is_symlink(ignored)) fs::remove_all(entry.path(), ignored);
  }
}

std::string JoinedNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Two events may still give one stem (the same name twice, a hash collision,
// names differing in case on a case-insensitive file system): later ones get
// -2, -3, ...
void MakeNamesUnique(std::vector<FigureScript>& figures) {
  std::set<std::string> taken;
  for (auto& f : figures) {
    std::string name = f.name;
    for (int n = 2; !taken.insert(Lower(name)).second; ++n) name = f.name + "-" + std::to_string(n);
    f.name = name;
  }
}

}  // namespace

const std::vector<std::string>& FigureNames() {
  static const std::vector<std::string> kNames{"configuration", "network", "value", "players", "animation",
                                               "resilience"};
  return kNames;
}

std::vector<FigureScript> BuildFigures(const RunData& run, const std::vector<std::string>& names,
                                       const FigureOptions& opt, std::vector<std::string>* notes) {
  for (const auto& n : names) {
    bool known = n == "connectivity";
    for (const auto& k : FigureNames()) known |= n == k;
    if (!known) throw FigureNameError("unknown figure '" + n + "'; the figures are " + JoinedNames(FigureNames()));
  }
  auto wanted = [&](const std::string& n) {
    if (names.empty()) return true;
    for (const auto& w : names)
      if (w == n || (n == "value" && w == "connectivity")) return true;
    return false;
  };
  std::vector<FigureScript> out;
  using Builder = FigureScript (*)(const RunData&, const FigureOptions&);
  // In drawing order; the figures of robots need a model with robots.
  const std::vector<std::pair<std::string, Builder>> builders{
      {"configuration", ConfigurationFigure}, {"network", NetworkFigure}, {"value", ValueFigure},
      {"players", PlayersFigure},             {"animation", AnimationFigure}};
  bool skipped = false;
  for (const auto& [name, build] : builders) {
    if (!wanted(name)) continue;
    const bool of_robots = name != "value" && name != "players";
    if (of_robots && !run.has_robots) {
      skipped = true;
      if (notes)
        notes->push_back("skipping figure " + name + ": the run's model has no robots (a figure of the MAS game)");
      continue;
    }
    out.push_back(build(run, opt));
    const std::size_t series = name == "value" ? run.compared.size() : name == "players" ? run.move_players.size() : 0;
    if (series > kMaxDrawnSeries && notes)
      notes->push_back("figure " + name + ": drawing the first " + std::to_string(kMaxDrawnSeries) + " of " +
                       std::to_string(series) + (name == "value" ? " compared followers" : " players"));
  }
  if (wanted("resilience"))
    for (const auto& ev : run.events) out.push_back(ResilienceFigure(run, ev, opt));
  if (out.empty())
    throw FigureNameError(std::string("nothing to draw: ") +
                          (skipped ? "the figures asked for are of robots, and the run's model has none"
                                   : "the run has no events, so no resilience figure") +
                          " (" + run.path + ")");
  MakeNamesUnique(out);
  return out;
}

std::vector<DrawnFigure> DrawFigures(const std::vector<FigureScript>& figures, const std::string& folder,
                                     const FigureOptions& opt) {
  const std::string gnuplot = FindGnuplot();
  std::string script = "set encoding utf8\n";
  std::vector<DrawnFigure> drawn;
  for (const auto& f : figures) {
    script += "# ---- " + f.name + "\n" + f.data;
    DrawnFigure d{f.name, f.title, {}};
    if (f.animation) {
      d.files = {f.name + ".gif"};
      script += GifTerminal(f.name + ".gif", opt) + "reset\n" + f.body + "unset output\n";
    } else {
      d.files = {f.name + ".svg"};
      script += SvgTerminal(f.name + ".svg") + "reset\n" + f.body + "unset output\n";
      if (opt.png) {
        d.files.push_back(f.name + ".png");
        script += PngTerminal(f.name + ".png", opt) + "reset\n" + f.body + "unset output\n";
      }
      if (f.pdf && opt.pdf) {
        d.files.push_back(f.name + ".pdf");
        script += PdfTerminal(f.name + ".pdf") + "reset\n" + f.body + "unset output\n";
      }
    }
    drawn.push_back(std::move(d));
  }
  const fs::path script_path = fs::path(folder) / "figures.gp";
  WriteText(script_path, script);
  RunGnuplot(gnuplot, "figures.gp", folder);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    for (const auto& file : drawn[i].files) {
      const fs::path p = fs::path(folder) / file;
      std::error_code ec;
      if (!fs::exists(p, ec) || fs::file_size(p, ec) == 0) throw PlotError("gnuplot wrote no " + file + FullDisk(folder));
    }
    if (!figures[i].animation) {
      const fs::path svg = fs::path(folder) / (figures[i].name + ".svg");
      WriteText(svg, LabelPlotElements(ReadText(svg), figures[i].labels, figures[i].name));
    }
  }
  return drawn;
}

Staging::Staging(const std::string& destination) {
  fs::path dest = fs::absolute(destination).lexically_normal();
  if (!dest.has_filename()) dest = dest.parent_path();
  const fs::path parent = dest.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw PlotError("cannot create " + parent.string() + ": " + ec.message());
  const std::string prefix = "." + dest.filename().string() + ".tmp-";
  RemoveStaleStaging(parent, prefix);
  const std::string base = prefix + std::to_string(::getpid());
  fs::path p = parent / base;
  for (int n = 1; fs::exists(p); ++n) p = parent / (base + "-" + std::to_string(n));
  std::lock_guard<std::mutex> lock(g_staging_mutex);
  fs::create_directory(p, ec);
  if (ec) throw PlotError("cannot create " + p.string() + ": " + ec.message());
  path_ = p.string();
  g_staging.insert(path_);
}

Staging::~Staging() {
  std::lock_guard<std::mutex> lock(g_staging_mutex);
  g_staging.erase(path_);
  // GIG_PLOT_KEEP_STAGING=1 keeps the scripts and data for a look at gnuplot's input.
  if (const char* keep = std::getenv("GIG_PLOT_KEEP_STAGING"); keep && *keep == '1') return;
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void RemoveStagingFolders() {
  std::lock_guard<std::mutex> lock(g_staging_mutex);
  for (const auto& path : g_staging) {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  g_staging.clear();
}

void Staging::CommitInto(const std::vector<std::string>& files, const std::string& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw PlotError("cannot create " + folder + ": " + ec.message());
  for (const auto& f : files) {
    RefuseToReplace((fs::path(folder) / f).string());
    fs::rename(fs::path(path_) / f, fs::path(folder) / f, ec);
    if (ec) throw PlotError("cannot move " + f + " into " + folder + ": " + ec.message());
  }
}

void Staging::CommitAs(const std::string& file, const std::string& destination) {
  RefuseToReplace(destination);
  std::error_code ec;
  fs::rename(fs::path(path_) / file, destination, ec);
  if (ec) throw PlotError("cannot write " + destination + ": " + ec.message());
}

}  // namespace gig::plot
