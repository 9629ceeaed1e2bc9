#include "style.h"

#include <algorithm>
#include <cstdio>

namespace gig::plot {

namespace {

constexpr int kSvgWidth = kCanvasWidth, kSvgHeight = kCanvasHeight;

}  // namespace

std::string LayerColour(int index) {
  static const char* kColours[] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7",
                                   "#56b4e9", "#8c564b", "#f0e442", "#000000"};
  return kColours[index % 8];
}

std::string SeriesColour(int index) {
  static const char* kColours[] = {"#7f3c8d", "#009e73", "#e69f00", "#56b4e9",
                                   "#cc79a7", "#8c564b", "#0072b2", "#000000"};
  return kColours[index % 8];
}

int LayerPointType(int index) {
  static const int kTypes[] = {7, 5, 9, 13, 11, 15};
  return kTypes[index % 6];
}

std::string CommonSettings() {
  return "set grid lc rgb '#dddddd' lw 1\n"
         "set border lw 1\n"
         "set key box samplen 2 spacing 1.1 font ',10'\n"
         "set tics out nomirror\n";
}

std::string SvgTerminal(const std::string& file) {
  return "set terminal svg size " + std::to_string(kSvgWidth) + "," + std::to_string(kSvgHeight) +
         " dynamic noenhanced font 'DejaVu Sans,11' linewidth 1 background '#ffffff'\n"
         // gnuplot's SVG points are larger for the same size than cairo's.
         "psc = 0.55\n"
         "set output " + GpString(file) + "\n";
}

std::string PngTerminal(const std::string& file, const FigureOptions& opt) {
  // Same layout as the SVG, scaled: fonts and lines grow with the width.
  const double scale = std::max(0.5, static_cast<double>(opt.png_width) / kSvgWidth);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "set terminal pngcairo size %d,%d noenhanced font 'DejaVu Sans,11' fontscale %.3f "
                "linewidth %.3f background '#ffffff'\n",
                opt.png_width, opt.png_height, scale * 0.8, scale * 0.8);
  // Markers grow with the picture, as the lines and text do.
  return buf + std::string("psc = ") + std::to_string(0.6 * scale) + "\nset output " + GpString(file) + "\n";
}

std::string PdfTerminal(const std::string& file) {
  // 400 canvas units on 3.5 in: a unit is 0.63 pt, so 11-unit text is 6.9 pt.
  constexpr double kScale = 3.5 * 72 / kSvgWidth;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "set terminal pdfcairo size 3.5in,%.4fin noenhanced font 'DejaVu Sans,11' fontscale %.4f "
                "linewidth %.4f background '#ffffff'\n",
                3.5 * kSvgHeight / kSvgWidth, kScale, kScale);
  return buf + std::string("psc = ") + std::to_string(0.6 * kScale) + "\nset output " + GpString(file) + "\n";
}

std::string GifTerminal(const std::string& file, const FigureOptions& opt) {
  const int delay_cs = std::max(1, opt.frame_delay_ms / 10);
  return "set terminal gif animate delay " + std::to_string(delay_cs) + " loop 0 size " +
         std::to_string(opt.gif_width) + "," + std::to_string(opt.gif_height) +
         " noenhanced font 'DejaVu Sans,11' background '#ffffff'\n"
         "psc = 1\n"
         "set output " + GpString(file) + "\n";
}

}  // namespace gig::plot
