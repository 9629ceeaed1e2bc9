// How wide a line of text is drawn in the figures' font (DejaVu Sans), so
// that tick labels, axis labels and notes are laid out before gnuplot draws
// them: wrapped, shortened or rotated to fit, never overlapping. An estimate
// from the font's advance widths (ASCII), erring wide for other characters.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gig::plot {

// Width of `text` at font size `font` (the same unit as the result: SVG
// user units of the figures' canvas).
double TextWidth(std::string_view text, double font);

// Distance between the baselines of two lines (gnuplot's SVG: 1.5 × font).
inline double LineStep(double font) { return 1.5 * font; }
// Height a line's glyphs take, ascent to descent (DejaVu Sans: 1.164 em).
inline double LineHeight(double font) { return 1.17 * font; }

// `text` cut to at most `width` with "…" at its end (whole when it fits).
std::string FitText(std::string_view text, double width, double font);

// `text` broken at spaces into at most `max_lines` lines of at most `width`
// each. `whole` says whether nothing had to be cut (the last line, or a
// word wider than a line, ends with "…" otherwise).
struct WrappedText {
  std::vector<std::string> lines;
  bool whole = true;
};
WrappedText WrapText(std::string_view text, double width, double font, int max_lines);

}  // namespace gig::plot
