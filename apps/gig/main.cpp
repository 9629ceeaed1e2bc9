// gig: compose and solve games-in-games from YAML.
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "gig/heap_policy.h"
#include "plot/render.h"
#include "stop_signals.h"

namespace {

const char* kMainUsage = R"(gig — games-in-games: Nash and Stackelberg subgames composed from plugins

Usage: gig <command> [options]

Commands:
  run [FILE]         run a composed game (default: the paper's case 1, embedded)
  sweep SWEEP.yaml   run every point of a sweep (grids, seeds) into one folder; under mpirun, over its ranks
  plugins [NAME]     list the plugins found, or show one plugin's parameters
  generate [NAME]    write the config a generator makes from its parameters and a seed
  config [FILE]      check a config and print it with every default filled in
  plot RUN.json      draw a run's figures (SVG, PNG, GIF) with gnuplot
  report RUN.json    write a run's self-contained HTML report
  designs [FILE]     compare the secure, naive and team designs of a game
  explore [FILE]     find the equilibria reached from perturbed starts, with their basins
  verify RUN.json    certify a run's final state: each player's gain from deviating, NashConv
  new KIND NAME      write a new plugin project (attacker, player, solver, concept, game) to build and test

Run `gig <command> --help` for a command's options.
Plugins are searched in the build tree, the install prefix, and GIG_PLUGIN_PATH.
)";

}  // namespace

int main(int argc, char** argv) {
  gig::KeepLargeBlocksInTheHeap();  // gig/heap_policy.h: dense matrices reused, not faulted in again
  // The signal handlers before anything else (a signal in the first moments
  // must not be lost, nor end a run without its record): the commands that
  // keep what they did stop when asked; plot and report, which have nothing
  // to keep, end at once and remove their staging folders.
  if (argc > 1) {
    const std::string first = argv[1];
    if (first == "run" || first == "sweep" || first == "designs" || first == "explore" || first == "verify")
      gig::app::CatchStopSignals();
    else if (first == "plot" || first == "report")
      gig::app::EndOnStopSignals(gig::plot::RemoveStagingFolders);
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kMainUsage;
    return args.empty() ? gig::app::kExitBadInput : gig::app::kExitOk;
  }
  if (args[0] == "--version") {
    std::cout << "gig " << GIG_APP_VERSION << "\n";
    return 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  if (command == "run") return gig::app::RunCommand(args);
  if (command == "sweep") return gig::app::SweepCommand(args);
  if (command == "plugins") return gig::app::PluginsCommand(args);
  if (command == "generate") return gig::app::GenerateCommand(args);
  if (command == "config") return gig::app::ConfigCommand(args);
  if (command == "plot") return gig::app::PlotCommand(args);
  if (command == "report") return gig::app::ReportCommand(args);
  if (command == "designs") return gig::app::DesignsCommand(args);
  if (command == "explore") return gig::app::ExploreCommand(args);
  if (command == "verify") return gig::app::VerifyCommand(args);
  if (command == "new") return gig::app::NewCommand(args);
  std::cerr << "gig: unknown command '" << command << "'\n\n" << kMainUsage;
  return gig::app::kExitBadInput;
}
