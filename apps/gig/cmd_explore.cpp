// `gig explore [FILE] --starts K --seed S [-o DIR]`: the equilibria a game's
// dynamics reaches from perturbed starts, and the size of each one's basin
// (gig/explore.h).
#include <boost/program_options.hpp>
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <unistd.h>

#include "command_failure.h"
#include "commands.h"
#include "memory_option.h"
#include "config_argument.h"
#include "gig/config.h"
#include "gig/error.h"
#include "gig/explore.h"
#include "gig/output_folder.h"
#include "gig/registry.h"
#include "stop_signals.h"

namespace po = boost::program_options;

namespace gig::app {

namespace {

std::string ExploreCell(const Json& j) {
  if (!j.is_number()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", j.get<double>());
  return buf;
}

void PrintEquilibria(const Json& result) {
  const std::string value = result.value("value_name", std::string("value"));
  std::vector<Json> equilibria(result["equilibria"].begin(), result["equilibria"].end());
  std::stable_sort(equilibria.begin(), equilibria.end(), [](const Json& a, const Json& b) {
    return a["basin"].get<int>() > b["basin"].get<int>();
  });
  const size_t runs = result["starts"].size();
  std::cout << equilibria.size() << (equilibria.size() == 1 ? " equilibrium" : " equilibria")
            << " from " << runs << " starts (" << result["symmetries"].get<std::string>() << ")\n";
  std::printf("%4s %6s %7s %10s %-14s %-16s %s\n", "id", "basin", "share", "converged",
              value.c_str(), (value + " attacked").c_str(), "representative");
  for (const Json& e : equilibria)
    std::printf("%4d %6d %6.1f%% %10d %-14s %-16s start %d\n", e["id"].get<int>(),
                e["basin"].get<int>(), 100 * e["share"].get<double>(), e["converged"].get<int>(),
                ExploreCell(e["value"]).c_str(), ExploreCell(e["value_under_attack"]).c_str(),
                e["representative"].get<int>());
}

}  // namespace

int ExploreCommand(const std::vector<std::string>& args) {
  po::options_description opts(
      "gig explore [FILE] [options]\n\nRuns the game in FILE (without FILE, the paper's case 1) "
      "from its start and from K seeded,\nfeasible perturbations of it, and groups the final states "
      "that agree up to the game's\nsymmetries (for the MAS game: rigid motions of the plane). "
      "Writes DIR/starts/<k>/run.json,\nDIR/explore.json and each equilibrium's configuration figure "
      "in DIR/equilibria/<id>/.\n\nOptions");
  ExploreOptions options;
  std::string output, seed;
  std::vector<std::string> overrides;
  opts.add_options()("help,h", "show this help")(
      "starts", po::value<int>(&options.starts)->default_value(8), "perturbed starts, besides the given one")(
      "seed", po::value<std::string>(&seed)->default_value("1"),
      "start k uses seed + k (a whole number from 0 to 2^63 - 1)")(
      "scale", po::value<double>(&options.scale)->default_value(0.5),
      "how far each robot's start may move (MAS: within a disc of this radius)")(
      "distance-tolerance", po::value<double>(&options.distance_tolerance)->default_value(1e-3),
      "final states this close after the best symmetry are one equilibrium")(
      "value-tolerance", po::value<double>(&options.value_tolerance)->default_value(1e-4),
      "... if their final values are this close too")(
      "output,o", po::value<std::string>(&output)->default_value("explore"), "output folder")(
      "no-figures", "do not draw the equilibria's configurations")(
      "set", po::value<std::vector<std::string>>(&overrides)->composing(),
      "override a config value (repeatable)")(
      "config", po::value<std::string>(), "the config file (also the first positional argument)");
  AddMaxMemoryOption(opts);
  po::positional_options_description pos;
  pos.add("config", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "gig explore: " << e.what() << "\n\n" << opts << "\n";
    return kExitBadInput;
  }
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return kExitOk;
  }
  if (!ApplyMaxMemoryOption(vm, "gig explore")) return kExitBadInput;
  if (output.empty()) {
    std::cerr << "gig explore: error: -o: expected a folder name, got an empty one\n";
    return kExitBadInput;
  }
  // Read as text: a number type would take -1 as 2^64 - 1.
  {
    std::int64_t parsed = -1;
    const auto [end, ec] = std::from_chars(seed.data(), seed.data() + seed.size(), parsed);
    if (ec != std::errc() || end != seed.data() + seed.size() || parsed < 0 || seed[0] == '+') {
      std::cerr << "gig explore: error: --seed: expected a whole number from 0 to 2^63 - 1, got '" << seed
                << "'\n";
      return kExitBadInput;
    }
    options.seed = static_cast<std::uint64_t>(parsed);
  }
  try {
    CheckOutputFolderPath(output);  // before any run
    Registry registry;
    registry.Discover();
    for (const auto& problem : registry.problems())
      std::cerr << "gig explore: warning: " << problem << "\n";
    Document doc = LoadConfigArgument(vm, {}, overrides);
    options.output_dir = output;
    options.run.stop = &StopRequest();
    options.run.on_note = [](const std::string&) {};  // said once by the first run is enough
    const bool tty = isatty(STDERR_FILENO);
    options.on_start = [tty](int start, int of) {
      std::cerr << (tty ? "\r" : "") << "gig explore: start " << start + 1 << " of " << of
                << (tty ? "" : "\n") << std::flush;
    };
    CatchStopSignals();
    const ExploreReport report = RunExplore(registry, doc, options);
    if (tty) std::cerr << "\n";
    PrintEquilibria(report.result);
    if (!vm.count("no-figures") && report.stopped_by == 0) {
      for (const Json& e : report.result["equilibria"]) {
        if (StopRequest().load() != 0) break;  // asked to stop while drawing
        const std::string dir = output + "/equilibria/" + std::to_string(e["id"].get<int>());
        const int status = PlotCommand({output + "/" + e["run"].get<std::string>(), "-o", dir,
                                        "--figures", "configuration"});
        if (status != kExitOk) std::cerr << "gig explore: warning: no figure for equilibrium " << e["id"] << "\n";
      }
    }
    std::cout << "results: " << output << "/explore.json\n";
    const int stopped_by = report.stopped_by != 0 ? report.stopped_by : StopRequest().load();
    if (stopped_by != 0) {
      std::cerr << "gig explore: stopped by " << SignalName(stopped_by) << "\n";
      return 128 + stopped_by;
    }
    if (!report.complete) {
      std::cerr << "gig explore: warning: some runs had solver failures; see their run.json\n";
      return kExitSolverFailures;
    }
    return kExitOk;
  } catch (...) {
    std::cerr << "\n";
    return ExitForCurrentException("gig explore");
  }
}

}  // namespace gig::app
