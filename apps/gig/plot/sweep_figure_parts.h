// The pieces of a sweep's figures (sweep_figures.cpp draws each metric
// against an axis and per group, sweep_paired_figures.cpp the paired
// comparisons): the frame, the data points, the words.
#pragma once

#include <string>
#include <vector>

#include "figure.h"
#include "sweep_figures.h"
#include "sweep_frame.h"
#include "sweep_words.h"

namespace gig::plot {

// A finished row's value of `metric`, when it recorded one.
bool HasValue(const Json& row, const std::string& metric);

// A small deterministic spread of the k-th point at one position (±0.15).
double Jitter(int k);

// "n = 10 per value", "n = 3 to 10 per group": the counts of the positions drawn.
std::string CountText(const std::vector<std::size_t>& counts, const std::string& per);

// `script` as a figure: the frame's settings, then the plot command.
FigureScript FramedFigure(const std::string& name, const std::string& title, const FrameSpec& frame,
                          const std::string& data, const ScriptBuilder& builder);

// The paired comparisons of a sweep that pairs (sweep.json `pairing`): per
// metric a slope chart for each comparison and stratum, and one plot of the
// differences with their intervals. None without pairing.
std::vector<FigureScript> PairedFigures(const SweepData& sweep, const std::vector<Json>& rows,
                                        const SweepLanguage& language);

}  // namespace gig::plot
