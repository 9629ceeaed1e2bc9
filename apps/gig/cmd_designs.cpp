// `gig designs [FILE] [-o DIR] [--set key=value]...`: the secure, naive and
// team designs of one config, assessed by one exact follower (gig/designs.h).
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "command_failure.h"
#include "commands.h"
#include "memory_option.h"
#include "config_argument.h"
#include "gig/config.h"
#include "gig/designs.h"
#include "gig/error.h"
#include "gig/output_folder.h"
#include "gig/registry.h"
#include "stop_signals.h"

namespace po = boost::program_options;

namespace gig::app {

namespace {

std::string DesignsCell(const Json& j) {
  if (!j.is_number()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", j.get<double>());
  return buf;
}

void PrintDesigns(const Json& result) {
  const std::string value = result.value("value_name", std::string("value"));
  std::printf("%-8s %-14s %-14s %6s %7s %9s  %s\n", "design", value.c_str(),
              (value + " attacked").c_str(), "steps", "solves", "failures", "status");
  for (const auto& [name, v] : result["variants"].items())
    std::printf("%-8s %-14s %-14s %6d %7d %9d  %s\n", name.c_str(), DesignsCell(v["value"]).c_str(),
                DesignsCell(v["value_under_attack"]).c_str(), v["steps"].get<int>(),
                v["solves"].get<int>(), v["solver_failures"].get<int>(),
                v["status"].get<std::string>().c_str());
  const Json& m = result["measures"];
  for (const char* key : {"price_of_anarchy", "price_of_security", "value_of_security"}) {
    std::cout << key << ": " << DesignsCell(m[key]);
    if (m.contains(std::string(key) + "_undefined"))
      std::cout << " (" << m[std::string(key) + "_undefined"].get<std::string>() << ")";
    std::cout << "\n";
  }
  std::cout << "assessed by: " << result["assess"].dump() << "\n";
}

}  // namespace

int DesignsCommand(const std::vector<std::string>& args) {
  po::options_description opts(
      "gig designs [FILE] [options]\n\nRuns three designs of the game in FILE (without FILE, the "
      "paper's case 1):\n  secure  as configured\n  naive   no player anticipates a follower\n"
      "  team    one player controlling every robot, same anticipation, solver and schedule\n"
      "and assesses each by the same exact follower (`assess`, else the first anticipated one).\n"
      "Prints the price of anarchy (team / secure value under attack), the price of security\n"
      "(naive − secure value without attack) and the value of security (secure − naive value\n"
      "under attack). Writes DIR/<design>/run.json and DIR/designs.json.\n\nOptions");
  std::string output;
  std::vector<std::string> overrides;
  opts.add_options()("help,h", "show this help")(
      "output,o", po::value<std::string>(&output)->default_value("designs"),
      "folder for the designs' runs and designs.json")(
      "set", po::value<std::vector<std::string>>(&overrides)->composing(),
      "override a config value before the designs are made (repeatable)")(
      "config", po::value<std::string>(), "the config file (also the first positional argument)");
  AddMaxMemoryOption(opts);
  po::positional_options_description pos;
  pos.add("config", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "gig designs: " << e.what() << "\n\n" << opts << "\n";
    return kExitBadInput;
  }
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return kExitOk;
  }
  if (!ApplyMaxMemoryOption(vm, "gig designs")) return kExitBadInput;
  if (output.empty()) {
    std::cerr << "gig designs: error: -o: expected a folder name, got an empty one\n";
    return kExitBadInput;
  }
  try {
    CheckOutputFolderPath(output);  // before any run
    Registry registry;
    registry.Discover();
    for (const auto& problem : registry.problems())
      std::cerr << "gig designs: warning: " << problem << "\n";
    Document doc = LoadConfigArgument(vm, {}, overrides);
    DesignsOptions options;
    options.output_dir = output;
    options.run.stop = &StopRequest();
    options.on_variant = [](const std::string& name) { std::cerr << "gig designs: running the " << name << " design\n"; };
    CatchStopSignals();
    const DesignsReport report = RunDesigns(registry, doc, options);
    PrintDesigns(report.result);
    std::cout << "results: " << output << "/designs.json\n";
    if (report.stopped_by != 0) {
      std::cerr << "gig designs: stopped by " << SignalName(report.stopped_by) << "\n";
      return 128 + report.stopped_by;
    }
    if (!report.complete) {
      std::cerr << "gig designs: warning: a design had solver failures; see its run.json\n";
      return kExitSolverFailures;
    }
    return kExitOk;
  } catch (...) {
    return ExitForCurrentException("gig designs");
  }
}

}  // namespace gig::app
