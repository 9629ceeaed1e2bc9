// `gig plot RUN.json [-o DIR] [--figures a,b] [--size WxH]`: the figures of a
// run as SVG and PNG (the animation as GIF), drawn by gnuplot.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "gig/output_folder.h"
#include "plot/gnuplot.h"
#include "plot/render.h"
#include "plot/run_data.h"
#include "plot/sweep_figures.h"
#include "plot_command_failure.h"
#include "plot_options.h"

namespace gig::app {

int PlotCommand(const std::vector<std::string>& args) {
  PlotArgs a;
  if (const auto done = ParsePlotCommandLine(args, "plot",
      "gig plot RUN.json|SWEEP.json [options]\n\nDraws the figures of a run result (run.json) with gnuplot: value, players "
      "(SVG and PNG),\nresilience-<event> (SVG and PNG, one per event) and, for a run with robots,\n"
      "configuration, network (SVG and PNG), animation (GIF); of a sweep (DIR/sweep.json),\n<metric>-vs-axis and <metric>-per-group for each aggregated metric and, with\npair_by and compare, <metric>-slope-<a>-vs-<b> and <metric>-differences (each\nas SVG, PNG and PDF). Needs gnuplot (Debian package gnuplot-nox).\n\n"
      "Options",
                                             "folder for the figures (default: figures/ next to RUN.json)", "figures", a))
    return *done;
  const auto start = std::chrono::steady_clock::now();
  try {
    CheckOutputFolderPath(a.output);  // before anything is drawn
    std::vector<std::string> notes;
    // A sweep's sweep.json: each metric against an axis and per group.
    std::vector<plot::FigureScript> scripts;
    if (plot::IsSweepFile(a.run)) {
      plot::SweepData sweep = plot::LoadSweep(a.run);
      plot::SelectInSweep(sweep, a.sweep_axis, a.sweep_metrics);
      scripts = plot::SweepFigures(sweep, a.figure);
    } else {
      if (!a.sweep_axis.empty() || !a.sweep_metrics.empty())
        throw plot::SweepSelectionError("--axis and --metric are for a sweep's sweep.json; " + a.run +
                                        " is a run (use --figures)");
      scripts = plot::BuildFigures(plot::LoadRun(a.run), a.figures, a.figure, &notes);
    }
    for (const auto& note : notes) std::cerr << "gig plot: note: " << note << "\n";
    plot::Staging staging(a.output);
    const auto drawn = plot::DrawFigures(scripts, staging.path(), a.figure);
    std::vector<std::string> files;
    for (const auto& d : drawn) files.insert(files.end(), d.files.begin(), d.files.end());
    staging.CommitInto(files, a.output);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "figures: " << files.size() << " files in " << a.output << " (" << seconds << " s)\n";
    for (const auto& f : files) std::cout << "  " << a.output << "/" << f << "\n";
    return kExitOk;
  } catch (...) {
    return ExitForCurrentPlotException("gig plot");
  }
}

}  // namespace gig::app
