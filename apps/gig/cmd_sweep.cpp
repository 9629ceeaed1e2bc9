// `gig sweep SWEEP.yaml -o DIR [--retry-failed] [--quiet]`: runs every point
// of a sweep file in-process as `gig run` would; under `mpirun -np K`, over
// K ranks (sweep/sweep_mpi.cpp, opened then: sweep_mpi_loader.h).
#include <boost/program_options.hpp>
#include <iostream>

#include "commands.h"
#include "memory_option.h"
#include "gig/error.h"
#include "gig/output_folder.h"
#include "stop_signals.h"
#include "sweep/sweep_mpi.h"
#include "sweep/sweep_session.h"
#include "sweep_mpi_loader.h"

namespace po = boost::program_options;

namespace gig::app {

int SweepCommand(const std::vector<std::string>& args) {
  po::options_description opts(
      "gig sweep SWEEP.yaml -o DIR [options]\n\nRuns every point of a sweep file (a base config or a generator, and "
      "axes) as\n`gig run` would, into DIR/points/<id>/; writes DIR/sweep.csv (one row per point),\nDIR/summary.csv "
      "(statistics by group; with pair_by and compare, paired\ndifferences too) and DIR/sweep.json. A finished point is never run again:\nrun the same "
      "command to continue an interrupted sweep.\nUnder `mpirun -np K`, the points are spread over K ranks.\n\nOptions");
  sweep::SweepOptions options;
  opts.add_options()("help,h", "show this help")(
      "output,o", po::value<std::string>(&options.dir), "the sweep's folder (required; locked while the sweep runs)")(
      "retry-failed", "run the points that failed again (finished points are kept)")(
      "quiet,q", "no line per point; only the statistics and errors")(
      "sweep", po::value<std::string>(&options.sweep_file), "the sweep file (also the first positional argument)");
  AddMaxMemoryOption(opts);
  po::positional_options_description pos;
  pos.add("sweep", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "gig sweep: " << e.what() << "\n\n" << opts << "\n";
    return kExitBadInput;
  }
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return kExitOk;
  }
  if (!ApplyMaxMemoryOption(vm, "gig sweep")) return kExitBadInput;
  if (!vm.count("sweep") || !vm.count("output")) {
    std::cerr << "gig sweep: expected a sweep file and -o DIR\n\n" << opts << "\n";
    return kExitBadInput;
  }
  options.retry_failed = vm.count("retry-failed") > 0;
  options.quiet = vm.count("quiet") > 0;
  options.stop = &StopRequest();
  CatchStopSignals();

  const int ranks = sweep::LaunchedRanks();
  if (ranks > 1) {
#ifdef GIG_HAVE_MPI
    return RunSweepOverMpi(options, std::cout);
#else
    // Every rank would run the whole sweep into one folder: rank 0 runs it alone.
    if (sweep::LaunchedRank() != 0) return kExitOk;
    std::cerr << "gig sweep: note: started by mpirun with " << ranks
              << " ranks, but this gig was built without MPI (Boost.MPI); rank 0 runs the sweep alone\n";
#endif
  }
  try {
    sweep::SweepSession session(options, std::cout);
    return sweep::RunSerial(session, options.stop);
  } catch (const ConfigError& e) {
    std::cerr << "gig sweep: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::cerr << "gig sweep: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PluginError& e) {
    std::cerr << "gig sweep: plugin error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "gig sweep: error: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace gig::app
