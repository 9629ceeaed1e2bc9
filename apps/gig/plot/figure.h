// A figure as gnuplot input: data blocks, the commands that draw it, and a
// label for each plot element (written into the SVG as the element's title,
// so a reader or a test can tell the trajectories, markers and links apart).
#pragma once

#include <string>
#include <vector>

#include "run_data.h"
#include "safe_text.h"

namespace gig::plot {

struct FigureOptions {
  int png_width = 1050, png_height = 788;   // 3.5 in × 2.6 in at 300 dpi: a paper column
  int gif_width = 800, gif_height = 600;
  int frame_delay_ms = 150;                 // per animation frame
  std::string length_unit = "m";            // axis labels
  bool png = true;                          // also PNG next to each SVG (the report needs none)
  bool pdf = true;                          // also PDF, for the figures that ask for it (FigureScript::pdf)
};

struct FigureScript {
  std::string name;    // file stem: configuration, network, ...
  std::string title;   // one line, for the report
  std::string data;    // data block definitions ($name << EOD ... EOD)
  std::string body;    // settings and plot commands, drawn after `reset`
  std::vector<std::string> labels;  // one per plot element, in drawing order
  bool animation = false;           // a GIF of many frames, no SVG/PNG
  bool pdf = false;                 // also NAME.pdf (with FigureOptions::pdf): the sweep's figures for a paper
};

// Builds a data block and the plot elements that draw from it.
class ScriptBuilder {
 public:
  // "$name << EOD", the rows, "EOD". A row holding a line break or starting
  // with EOD is a bug (std::logic_error): strings go in through DataText.
  std::string Block(const std::string& name, const std::vector<std::string>& rows) const;
  // One plot element; `spec` is gnuplot's text after the data ("using ... with ...").
  void Element(const std::string& spec, const std::string& label);
  // "plot a, b, c" (or splot), one element per line.
  std::string Command(const std::string& verb) const;
  const std::vector<std::string>& labels() const { return labels_; }
  bool empty() const { return specs_.empty(); }

 private:
  std::vector<std::string> specs_, labels_;
};

// The most curves of compared followers, and of players, one figure draws
// (a run.json may name any number): the first ones, in order of appearance.
inline constexpr std::size_t kMaxDrawnSeries = 24;

// The data rows ("step value") of series 0 .. count-1 of `member` (the
// steps' compared or player_values), one list per series; an empty row where
// a series misses steps, so that its line breaks there. Widens [ymin, ymax]
// to the values.
std::vector<std::vector<std::string>> SeriesRows(const RunData& run, std::vector<SeriesValue> StepData::*member,
                                                 std::size_t count, double& ymin, double& ymax);

// "set xrange [first:last]" over steps, one step wide at least (gnuplot
// refuses an empty range; a run may have recorded its start only).
std::string StepRange(int first, int last);

// A tick step of 1, 2 or 5 × 10^k giving at most `max_ticks` ticks over `range`.
double NiceStep(double range, int max_ticks);
// A number with enough digits for a plot.
std::string Num(double v);
// `text` with its first letter upper case (ASCII letters only): a title from a word.
std::string UpperFirst(std::string text);

// The figures, one builder each (fig_*.cpp). Of robots (run.has_robots only):
FigureScript ConfigurationFigure(const RunData& run, const FigureOptions& opt);
FigureScript NetworkFigure(const RunData& run, const FigureOptions& opt);
FigureScript AnimationFigure(const RunData& run, const FigureOptions& opt);
// Of every game: the value per step, each player's value per step.
FigureScript ValueFigure(const RunData& run, const FigureOptions& opt);
FigureScript PlayersFigure(const RunData& run, const FigureOptions& opt);
// The resilience of one event: the value around its window, with the level
// before it, the lowest point and the recovery.
FigureScript ResilienceFigure(const RunData& run, const EventInfo& event, const FigureOptions& opt);

}  // namespace gig::plot
