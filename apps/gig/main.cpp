// gig: compose and solve games-in-games from YAML.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "plot/render.h"
#include "stop_signals.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

// glibc gives blocks above its mmap threshold their own pages and returns
// them to the kernel when freed (and trims a heap top past 2× the threshold),
// so every dense n × n matrix of a large network (8 MB at 1,000 robots) is
// faulted in page by page again: 180,000 page faults and 0.9 s of system
// time in a 1,000-robot step (docs/performance.md). Keeping blocks up to
// 32 MiB (glibc's own largest threshold: matrices of up to 2,048 robots) in
// the heap, and up to 128 MiB of its free top, reuses them; larger blocks
// are mapped as before, so the largest networks keep no more memory. The
// user's own choice (GLIBC_TUNABLES glibc.malloc.*, MALLOC_*_ variables)
// is left alone.
void KeepLargeBlocksInTheHeap() {
#if defined(__GLIBC__)
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::strstr(tunables, "glibc.malloc.")) return;
  if (std::getenv("MALLOC_MMAP_THRESHOLD_") || std::getenv("MALLOC_TRIM_THRESHOLD_") ||
      std::getenv("MALLOC_TOP_PAD_") || std::getenv("MALLOC_MMAP_MAX_"))
    return;
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
#endif
}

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
  KeepLargeBlocksInTheHeap();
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
