// gig plot and gig report of a sweep (DIR/sweep.json): each metric against
// an axis, the mean with its 95 % Student-t band, and each metric's
// distribution per group; the report puts the campaign on one page.
// sweep.json is untrusted like a run.json: read once by a checking reader,
// its names reach gnuplot only as data fields and quoted strings of PlainText.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "gig/game.h"
#include "render.h"
#include "run_data.h"

namespace gig::plot {

struct SweepData {
  std::string path;
  Json doc;                            // checked: points (rows), axes, group_by, metrics
  std::vector<std::string> axes;       // axis names
  std::vector<std::string> group_by;
  std::vector<std::string> metrics;
  std::string plot_axis;  // the x axis of <metric>-vs-axis ("": first group_by axis, else first axis)
};

// A selection the sweep does not have (an --axis or --metric of gig plot or
// gig report): exit status 2, with the names it has.
struct SweepSelectionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Keeps only `metrics` (empty: all) and draws against `axis` (empty: the
// default). Throws SweepSelectionError naming what the sweep offers.
void SelectInSweep(SweepData& sweep, const std::string& axis, const std::vector<std::string>& metrics);

// True when the file's JSON says `format: gig-sweep` (a run.json is not).
bool IsSweepFile(const std::string& path);
// Throws RunFileError (exit status 2) naming the file and key path (a point's
// status must be one gig sweep writes).
SweepData LoadSweep(const std::string& path);

// A sweep with nothing to draw: no point finished with a value of a metric
// asked for (exit status 2; the message counts the points by status).
struct NothingToPlotError : PlotError {
  using PlotError::PlotError;
};

// Per metric: `<metric>-vs-axis` (the mean per value of the first group_by
// axis, or the first axis, with its interval band; points as dots) and
// `<metric>-per-group` (every finished point's value per group). Throws
// NothingToPlotError when no finished point recorded any of the metrics.
std::vector<FigureScript> SweepFigures(const SweepData& sweep, const FigureOptions& opt);

std::string SweepReportHtml(const SweepData& sweep, const std::vector<DrawnFigure>& figures, const std::string& folder);

}  // namespace gig::plot
