// `gig report RUN.json|SWEEP.json [-o report.html]`: one self-contained HTML
// page of a run (summary, events, figures, config as run) or of a sweep
// (points, axes, statistics, the paired comparisons, figures).
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "commands.h"
#include "gig/output_folder.h"
#include "plot/gnuplot.h"
#include "plot/render.h"
#include "plot/report_html.h"
#include "plot/run_data.h"
#include "plot/sweep_figures.h"
#include "plot_command_failure.h"
#include "plot_options.h"

namespace gig::app {

int ReportCommand(const std::vector<std::string>& args) {
  PlotArgs a;
  if (const auto done = ParsePlotCommandLine(args, "report",
      "gig report RUN.json|SWEEP.json [options]\n\nWrites one self-contained HTML page of a run result: the summary, "
      "the events and\ntheir resilience, the figures of `gig plot` embedded, the config as run; of a sweep\n"
      "(DIR/sweep.json): the points, axes, statistics, the paired comparisons and the\nfigures. Needs gnuplot "
      "(Debian package gnuplot-nox).\n\nOptions",
                                             "the HTML file (default: report.html next to RUN.json)", "report.html", a))
    return *done;
  const auto start = std::chrono::steady_clock::now();
  try {
    CheckOutputFile(a.output, /*folder_must_exist=*/false);  // before anything is drawn; the folder is made
    a.figure.png = false;  // the page embeds the SVGs
    a.figure.pdf = false;
    std::vector<std::string> notes;
    std::optional<plot::RunData> run;
    std::optional<plot::SweepData> sweep;
    // A sweep's sweep.json: the campaign on one page.
    if (plot::IsSweepFile(a.run)) {
      sweep = plot::LoadSweep(a.run);
      plot::SelectInSweep(*sweep, a.sweep_axis, a.sweep_metrics);
    } else {
      if (!a.sweep_axis.empty() || !a.sweep_metrics.empty())
        throw plot::SweepSelectionError("--axis and --metric are for a sweep's sweep.json; " + a.run +
                                        " is a run");
      run = plot::LoadRun(a.run);
    }
    const auto scripts = sweep ? plot::SweepFigures(*sweep, a.figure) : plot::BuildFigures(*run, a.figures, a.figure, &notes);
    for (const auto& note : notes) std::cerr << "gig report: note: " << note << "\n";
    plot::Staging staging(a.output);
    const auto drawn = plot::DrawFigures(scripts, staging.path(), a.figure);
    const std::string html =
        sweep ? plot::SweepReportHtml(*sweep, drawn, staging.path()) : plot::ReportHtml(*run, drawn, staging.path());
    {
      errno = 0;
      std::ofstream out(std::filesystem::path(staging.path()) / "report.html", std::ios::binary);
      out << html;
      out.flush();
      if (!out)
        throw plot::PlotError("cannot write the report into " + staging.path() + ": " +
                              (errno != 0 ? std::strerror(errno) : "write failed"));
    }
    staging.CommitAs("report.html", a.output);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "report: " << a.output << " (" << html.size() / 1024 << " KiB, " << drawn.size() << " figures, "
              << seconds << " s)\n";
    return kExitOk;
  } catch (...) {
    return ExitForCurrentPlotException("gig report");
  }
}

}  // namespace gig::app
