// Fuzz target `run_json`: a run.json read and checked as `gig plot` and
// `gig report` read it, then every figure's gnuplot script built and the
// report page assembled from it (gnuplot is not run). A rejected file is a
// RunFileError (exit 2); a run that cannot be drawn a PlotError; anything
// else is a finding.
#include <string>

#include "fuzz_entry.h"
#include "plot/render.h"
#include "plot/report_html.h"
#include "plot/run_data.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const gig::plot::RunData run = gig::plot::ParseRun(text, "<fuzz>");
    gig::plot::FigureOptions options;
    options.png = false;
    (void)gig::plot::BuildFigures(run, {}, options);
    (void)gig::plot::ReportHtml(run, {}, "/nonexistent");
  } catch (const gig::plot::RunFileError&) {
  } catch (const gig::plot::PlotError&) {
  }
  return 0;
}
