// The frame of a sweep figure on the SVG canvas (style.h): margins, ranges,
// tick marks, and every text but the legend placed here rather than left to
// gnuplot, from the text's estimated width (text_extent.h). So a tick label
// is never wider than its slot, nothing runs off the canvas and no two
// labels overlap: category labels wrap onto up to three lines, turn
// upright, are shortened with "…" or only every k-th is written, in that
// order of preference; numeric ticks are spaced by value, as few as fit.
#pragma once

#include <string>
#include <vector>

namespace gig::plot {

struct FrameSpec {
  // A categorical x axis: positions 0 … n-1, labelled by these texts (plain
  // text: PlainText already applied). Empty: a numeric axis over `x_values`.
  std::vector<std::string> categories;
  std::vector<double> x_values;
  bool x_log = false;          // numeric only; ignored unless every value is > 0
  std::string xlabel, ylabel;  // plain text
  double ymin = 0, ymax = 1;   // the data's extent, intervals included
  bool zero_line = false;      // a dashed line at y = 0 (differences)
  std::vector<std::string> key;  // the legend's entries, across the top
};

struct TickText {
  double at = 0;                   // in axis units
  std::vector<std::string> lines;  // one, or up to three when wrapped
};

struct FrameLayout {
  double left = 0, right = 0, top = 0, bottom = 0;  // the plot's border, canvas units from its left and top
  double xlow = 0, xhigh = 1, ylow = 0, yhigh = 1;
  bool x_log = false;
  std::vector<double> x_marks;   // tick marks
  std::vector<TickText> x_ticks;  // their texts (a category's may be left out)
  bool x_upright = false;        // the x tick texts turned by 90°
  double slot = 0;               // the width a category label may take, canvas units
  std::vector<TickText> y_ticks;
  std::vector<std::string> ylabel;  // its lines
  std::string xlabel;
  int key_rows = 0;
};

FrameLayout LayOutFrame(const FrameSpec& spec);

// gnuplot's settings for the layout (after CommonSettings): margins at
// screen positions, ranges, tick marks, every text through GpString.
std::string FrameCommands(const FrameLayout& layout, const FrameSpec& spec);

// A coordinate with every digit (%.17g; "NaN" when not finite): ranges,
// positions and data that Num's 6 digits would collapse (1.0000001 and
// 1.0000002 are one number to Num).
std::string Coordinate(double v);

// Where a category's x position is on the canvas (for the layout's tests).
double CanvasX(const FrameLayout& layout, double x);

}  // namespace gig::plot
