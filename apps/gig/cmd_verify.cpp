// `gig verify RUN.json [-o FILE] [--epsilon E] [--tolerance T] [--enumerate-up-to N]`:
// the certificate of a run's final state (gig/certificate.h), printed as a
// table and written atomically to FILE (default: certificate.json beside
// RUN.json), with its verdict as the exit status.
#include <boost/program_options.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "certificate_table.h"
#include "commands.h"
#include "gig/bounded_json.h"
#include "gig/certificate.h"
#include "gig/error.h"
#include "gig/output_folder.h"
#include "gig/registry.h"
#include "gig/stopping.h"
#include "plot/run_data.h"
#include "stop_signals.h"

namespace po = boost::program_options;

namespace gig::app {

namespace {

// The run.json as a JSON document, once the plot reader has checked all of
// it (format, version, types and ranges of every key, the steps.csv beside it).
Json ReadCheckedRun(const std::string& path) {
  (void)plot::LoadRun(path);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return ParseBoundedJson(text.str());
}

}  // namespace

int VerifyCommand(const std::vector<std::string>& args) {
  po::options_description opts(
      "gig verify RUN.json [options]\n\nCertifies the final state of a run: for each player the gain "
      "of its best deviation\n(solved from scratch, the follower's replies checked), NashConv and a "
      "verdict.\nExit status: 0 certified (every gain computed exactly, none above --epsilon), 5 a "
      "player gains\nmore than --epsilon, 3 computed but not certified, 2 bad input, 1 other errors, "
      "130/143 stopped\nby SIGINT/SIGTERM (nothing written).\n\nOptions");
  std::string run_path, output, epsilon;
  CertificateOptions options;
  opts.add_options()("help,h", "show this help")(
      "epsilon", po::value<std::string>(&epsilon)->default_value("0.001"),
      "the largest gain accepted, as a fraction of the player's value (0.001: 0.1 %)")(
      "output,o", po::value<std::string>(&output),
      "where to write the certificate (default: certificate.json beside RUN.json)")(
      "tolerance", po::value<double>(&options.tolerance)->default_value(options.tolerance),
      "relative tolerance of a closed working set and of the follower's reply against enumeration")(
      "enumerate-up-to", po::value<long>(&options.enumerate_up_to)->default_value(options.enumerate_up_to),
      "enumerate a follower's action set when it has at most this many actions (0: never)")(
      "run", po::value<std::string>(&run_path), "the run result (also the first positional argument)");
  po::positional_options_description pos;
  pos.add("run", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "gig verify: " << e.what() << "\n\n" << opts << "\n";
    return kExitBadInput;
  }
  if (vm.count("help")) {
    std::cout << opts << "\n";
    return kExitOk;
  }
  if (run_path.empty()) {
    std::cerr << "gig verify: expected RUN.json\n\n" << opts << "\n";
    return kExitBadInput;
  }
  {
    // Read as text: the option's own parser would take "1e-3x" or "nan".
    std::size_t used = 0;
    double e = -1;
    try {
      e = std::stod(epsilon, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != epsilon.size() || !std::isfinite(e) || e < 0) {
      std::cerr << "gig verify: --epsilon: expected a finite number >= 0 (a fraction of the value, e.g. "
                   "0.001), got '"
                << epsilon << "'\n";
      return kExitBadInput;
    }
    options.epsilon = e;
  }
  if (!std::isfinite(options.tolerance) || options.tolerance < 0) {
    std::cerr << "gig verify: --tolerance: expected a finite number >= 0\n";
    return kExitBadInput;
  }
  if (options.enumerate_up_to < 0) {
    std::cerr << "gig verify: --enumerate-up-to: expected an integer >= 0\n";
    return kExitBadInput;
  }
  if (output.empty())
    output = (std::filesystem::path(run_path).parent_path() / "certificate.json").string();
  try {
    CheckOutputFile(output);  // before anything is computed
    const Json run = ReadCheckedRun(run_path);
    Registry registry;
    registry.Discover();
    const Json certificate = CertifyRun(registry, run, run_path, options);
    PrintCertificate(certificate, std::cout);
    WriteFileAtomically(output, certificate.dump(2) + "\n");
    std::cout << "certificate: " << output << "\n";
    if (certificate.value("certified", false)) return kExitOk;
    return certificate.value("exact", false) ? kExitNotAnEquilibrium : kExitSolverFailures;
  } catch (const Interrupted& e) {
    std::cerr << "gig verify: stopped by " << SignalName(e.signal()) << "; nothing written\n";
    return 128 + e.signal();
  } catch (const OutputError& e) {
    std::cerr << "gig verify: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const plot::RunFileError& e) {
    std::cerr << "gig verify: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ConfigError& e) {
    std::cerr << "gig verify: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PluginError& e) {
    std::cerr << "gig verify: plugin error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "gig verify: error: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace gig::app
