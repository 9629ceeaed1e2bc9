// The look shared by every figure: colours, fonts, terminals.
#pragma once

#include <string>

#include "figure.h"

namespace gig::plot {

// The logical canvas of every SVG (PNG and PDF scale it): shown at a paper
// column's width (3.5 in), its 11 pt text reads at about 7 pt.
inline constexpr int kCanvasWidth = 400, kCanvasHeight = 300;
inline constexpr double kCanvasFont = 11;

// Colour of layer `index` (colour-blind safe; red is kept for attacks).
std::string LayerColour(int index);
inline constexpr const char* kAttackColour = "#d62728";
inline constexpr const char* kCrossLinkColour = "#8c8c8c";
inline constexpr const char* kCutColourSolid = "#9b30c8";  // the anticipated cut where lines cannot be dashed
inline constexpr const char* kProtectedColour = "#000000";
inline constexpr const char* kEventFill = "#f2b134";

// Colour of compared follower or player `index` (red is kept for the follower).
std::string SeriesColour(int index);

// Point type of layer `index` (circle, square, triangle, diamond, ...).
int LayerPointType(int index);

// Settings every 2-D figure starts with (grid, key box, border).
std::string CommonSettings();

// Terminal lines for each output.
std::string SvgTerminal(const std::string& file);
std::string PngTerminal(const std::string& file, const FigureOptions& opt);
// The same layout as the SVG on a paper column (3.5 in × 2.625 in), fonts scaled with it.
std::string PdfTerminal(const std::string& file);
std::string GifTerminal(const std::string& file, const FigureOptions& opt);

}  // namespace gig::plot
