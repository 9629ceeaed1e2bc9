// `gig plot RUN.json [-o DIR] [--figures a,b] [--size WxH]`: the figures of a
// run as SVG and PNG (the animation as GIF), drawn by gnuplot.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "plot/gnuplot.h"
#include "plot/render.h"
#include "plot/run_data.h"
#include "plot_options.h"

namespace po = boost::program_options;

namespace gig::app {

int PlotCommand(const std::vector<std::string>& args) {
  po::options_description opts(
      "gig plot RUN.json [options]\n\nDraws the figures of a run result (run.json) with gnuplot: configuration, "
      "network,\nconnectivity (SVG and PNG), animation (GIF), resilience-<event> (SVG and PNG, one per\nevent). "
      "Needs gnuplot (Debian package gnuplot-nox).\n\nOptions");
  PlotArgs a;
  std::string figures, size, gif_size;
  opts.add_options()("help,h", "show this help")(
      "output,o", po::value<std::string>(&a.output), "folder for the figures (default: figures/ next to RUN.json)")(
      "run", po::value<std::string>(&a.run), "the run result (also the first positional argument)");
  AddFigureOptions(opts, figures, size, gif_size, a);
  po::positional_options_description pos;
  pos.add("run", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
    if (vm.count("help")) {
      std::cout << opts << "\n";
      return kExitOk;
    }
    if (a.run.empty()) throw po::error("no RUN.json given");
    ReadFigureOptions(figures, size, gif_size, a);
  } catch (const po::error& e) {
    std::cerr << "gig plot: " << e.what() << "\n\n" << opts << "\n";
    return kExitBadInput;
  }
  if (a.output.empty()) a.output = (std::filesystem::path(a.run).parent_path() / "figures").string();
  const auto start = std::chrono::steady_clock::now();
  try {
    const plot::RunData run = plot::LoadRun(a.run);
    const auto scripts = plot::BuildFigures(run, a.figures, a.figure);
    plot::Staging staging(a.output);
    const auto drawn = plot::DrawFigures(scripts, staging.path(), a.figure);
    std::vector<std::string> files;
    for (const auto& d : drawn) files.insert(files.end(), d.files.begin(), d.files.end());
    staging.CommitInto(files, a.output);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "figures: " << files.size() << " files in " << a.output << " (" << seconds << " s)\n";
    for (const auto& f : files) std::cout << "  " << a.output << "/" << f << "\n";
    return kExitOk;
  } catch (const plot::RunFileError& e) {
    std::cerr << "gig plot: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const plot::FigureNameError& e) {
    std::cerr << "gig plot: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const plot::PlotError& e) {
    std::cerr << "gig plot: error: " << e.what() << "\n";
    return kExitError;
  } catch (const std::exception& e) {
    std::cerr << "gig plot: error: " << e.what() << "\n";
    return kExitError;
  }
}

}  // namespace gig::app
