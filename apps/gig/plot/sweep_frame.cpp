#include "sweep_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "figure.h"
#include "safe_text.h"
#include "style.h"
#include "text_extent.h"

namespace gig::plot {

namespace {

constexpr double kW = kCanvasWidth, kH = kCanvasHeight, kFont = kCanvasFont;
constexpr double kKeyFont = 10;   // CommonSettings' key font
constexpr double kTick = 8.25;    // gnuplot's tick length on this canvas
constexpr double kGap = 3;        // between a tick and its text
constexpr double kPad = 4;        // from the canvas's edges
constexpr double kSpace = 6;      // between two neighbouring texts
constexpr double kMaxUpright = 80;  // the longest upright tick text
// gnuplot centres a text on its anchor by moving the baseline down a third
// of the font size; the glyphs reach 0.928 em above the baseline.
constexpr double kCentreShift = kFont / 3, kAscent = 0.928 * kFont;

std::string Screen(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5f", v);
  return buf;
}

// Multiples of `step` within [lo, hi], with "-0" as 0.
std::vector<double> Multiples(double lo, double hi, double step) {
  std::vector<double> out;
  for (double k = std::ceil(lo / step - 1e-9); k <= std::floor(hi / step + 1e-9); k += 1) {
    const double v = k * step;
    out.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  }
  return out;
}

// A tick's number with the digits its step needs (%.6g alone would write
// 1.0000001 and 1.0000002 both as "1").
std::string TickNumber(double v, double step, double magnitude) {
  const int digits = std::clamp(static_cast<int>(std::ceil(std::log10(std::max(magnitude, step) / step))) + 1, 6, 15);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

double Widest(const std::vector<TickText>& ticks, double font) {
  double w = 0;
  for (const auto& t : ticks)
    for (const auto& l : t.lines) w = std::max(w, TextWidth(l, font));
  return w;
}

// The legend's rows: gnuplot's columns are as wide as its longest title
// (0.7 em a character at the key's font, plus the sample), as many as fit
// in the plot's width.
int KeyRows(const std::vector<std::string>& key, double plot_width) {
  if (key.empty()) return 0;
  std::size_t longest = 0;
  for (const auto& k : key) {
    std::size_t chars = 0;
    for (unsigned char c : k) chars += (c & 0xC0) != 0x80;
    longest = std::max(longest, chars);
  }
  const double column = 0.7 * kKeyFont * static_cast<double>(longest) + 36.25;
  const int per_row = std::max(1, static_cast<int>(plot_width / column));
  return (static_cast<int>(key.size()) + per_row - 1) / per_row;
}

// Ticks of the y axis: about five, at multiples of a round step, the range
// widened to the first and last.
void LayOutY(const FrameSpec& s, FrameLayout& l) {
  double lo = s.ymin, hi = s.ymax;
  if (s.zero_line) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  if (!(hi > lo)) {
    const double d = lo == 0 ? 1.0 : std::fabs(lo) * 0.1;
    lo -= d, hi += d;
  }
  const double step = NiceStep(hi - lo, 5);
  l.ylow = std::floor(lo / step + 1e-9) * step;
  l.yhigh = std::ceil(hi / step - 1e-9) * step;
  const double magnitude = std::max(std::fabs(l.ylow), std::fabs(l.yhigh));
  for (double v : Multiples(l.ylow, l.yhigh, step)) l.y_ticks.push_back({v, {TickNumber(v, step, magnitude)}});
}

// Category texts in slots of `slot` from `left`; with stride k, every k-th
// only. In order of preference: whole on up to three lines, whole and
// upright, shortened on up to three lines (while a line keeps some room),
// shortened and upright. A text near the canvas's edge has only the room
// to it. True when one of the ways fits.
bool TryCategories(const std::vector<std::string>& texts, double left, double slot, int stride, FrameLayout& l) {
  std::vector<double> room;
  for (std::size_t i = 0; i < texts.size(); i += stride) {
    const double centre = left + (static_cast<double>(i) + 0.5) * slot;
    room.push_back(std::min({stride * slot - kSpace, 2 * (centre - kPad), 2 * (kW - kPad - centre)}));
  }
  const double narrowest = *std::min_element(room.begin(), room.end());
  if (narrowest <= 0) return false;
  std::vector<TickText> flat, upright;
  bool flat_whole = true, upright_whole = true;
  for (std::size_t i = 0, k = 0; i < texts.size(); i += stride, ++k) {
    const WrappedText w = WrapText(texts[i], room[k], kFont, 3);
    flat_whole &= w.whole;
    flat.push_back({static_cast<double>(i), w.lines});
    const std::string up = FitText(texts[i], kMaxUpright, kFont);
    upright_whole &= up == texts[i];
    upright.push_back({static_cast<double>(i), {up}});
  }
  const bool upright_fits = narrowest >= LineHeight(kFont) + 1;
  constexpr double kShortenedRoom = 48;  // a shortened text keeps a word's worth
  if (flat_whole) {
    l.x_ticks = flat, l.x_upright = false;
  } else if (upright_fits && upright_whole) {
    l.x_ticks = upright, l.x_upright = true;
  } else if (narrowest >= kShortenedRoom) {
    l.x_ticks = flat, l.x_upright = false;
  } else if (upright_fits) {
    l.x_ticks = upright, l.x_upright = true;
  } else {
    return false;
  }
  l.slot = stride * slot;
  return true;
}

void LayOutCategories(const FrameSpec& s, double left, double width, FrameLayout& l) {
  const int n = static_cast<int>(s.categories.size());
  l.xlow = -0.5, l.xhigh = n - 0.5;
  for (int i = 0; i < n; ++i) l.x_marks.push_back(i);
  const double slot = width / std::max(1, n);
  for (int stride : {1, 2, 3, 4, 5, 10, 20, 50, 100, 200, 500, 1000})
    if (stride <= std::max(1, n) && TryCategories(s.categories, left, slot, stride, l)) return;
  l.x_ticks.clear();  // none fits even alone: no texts (the x label still names the axis)
}

// Canvas x of axis value v for a plot from `left` of `width`.
double AxisX(const FrameLayout& l, double v, double left, double width) {
  if (l.x_log) return left + (std::log10(v) - std::log10(l.xlow)) / (std::log10(l.xhigh) - std::log10(l.xlow)) * width;
  return left + (v - l.xlow) / (l.xhigh - l.xlow) * width;
}

// Numeric ticks spaced by value: as many as fit (8 at most), each text
// clear of its neighbours and of the canvas's edges.
void LayOutNumericX(const FrameSpec& s, FrameLayout& l, double left) {
  const auto [mn, mx] = std::minmax_element(s.x_values.begin(), s.x_values.end());
  double lo = *mn, hi = *mx;
  l.x_log = s.x_log && lo > 0 && hi / lo >= 100;
  if (l.x_log) {
    const double pad = 0.05 * (std::log10(hi) - std::log10(lo));
    l.xlow = lo / std::pow(10, pad), l.xhigh = hi * std::pow(10, pad);
  } else {
    const double pad = hi > lo ? 0.05 * (hi - lo) : 0.5;
    l.xlow = lo - pad, l.xhigh = hi + pad;
  }
  for (int max_ticks = 8; max_ticks >= 1; --max_ticks) {
    std::vector<double> ticks;
    double step = 0;
    if (l.x_log) {
      const int first = static_cast<int>(std::ceil(std::log10(l.xlow))), last = static_cast<int>(std::floor(std::log10(l.xhigh)));
      const int stride = std::max(1, (last - first + max_ticks) / max_ticks);
      for (int k = first; k <= last; k += stride) ticks.push_back(std::pow(10.0, k));
    } else {
      step = NiceStep(l.xhigh - l.xlow, max_ticks);
      ticks = Multiples(l.xlow, l.xhigh, step);
    }
    std::vector<TickText> texts;
    const double magnitude = std::max(std::fabs(l.xlow), std::fabs(l.xhigh));
    for (double v : ticks) texts.push_back({v, {step > 0 ? TickNumber(v, step, magnitude) : Num(v)}});
    const double right_room = texts.empty() ? 14 : TextWidth(texts.back().lines[0], kFont) / 2 + kPad;
    l.right = kW - std::max(14.0, right_room);
    const double width = l.right - left;
    bool fits = true;
    for (std::size_t i = 0; i < texts.size() && fits; ++i) {
      const double x = AxisX(l, texts[i].at, left, width), w = TextWidth(texts[i].lines[0], kFont);
      fits = x - w / 2 >= kPad && x + w / 2 <= kW - kPad;
      if (i > 0) {
        const double px = AxisX(l, texts[i - 1].at, left, width), pw = TextWidth(texts[i - 1].lines[0], kFont);
        fits = fits && x - px >= (w + pw) / 2 + kSpace;
      }
    }
    if (fits || max_ticks == 1) {
      l.x_marks.clear();
      for (const auto& t : texts) l.x_marks.push_back(t.at);
      l.x_ticks = std::move(texts);
      l.slot = ticks.size() > 1 ? AxisX(l, ticks[1], left, width) - AxisX(l, ticks[0], left, width) : width;
      if (!fits) l.x_ticks.clear();
      return;
    }
  }
}

double TickTextHeight(const FrameLayout& l) {
  if (l.x_ticks.empty()) return 0;
  if (l.x_upright) return Widest(l.x_ticks, kFont);
  std::size_t lines = 1;
  for (const auto& t : l.x_ticks) lines = std::max(lines, t.lines.size());
  return (lines - 1) * LineStep(kFont) + LineHeight(kFont);
}

}  // namespace

static FrameLayout LayOutFrameWithKeyRows(const FrameSpec& s, int key_rows);

FrameLayout LayOutFrame(const FrameSpec& s) {
  // The legend's rows depend on the plot's width, which depends on the y
  // label, wrapped to the plot's height below the legend: from a guess, then again.
  int rows = KeyRows(s.key, kW - 100), most = rows;
  for (int pass = 0; pass < 3; ++pass) {
    FrameLayout l = LayOutFrameWithKeyRows(s, rows);
    const int fit = KeyRows(s.key, l.right - l.left);
    if (fit == rows) return l;
    rows = fit, most = std::max(most, fit);
  }
  return LayOutFrameWithKeyRows(s, most);
}

static FrameLayout LayOutFrameWithKeyRows(const FrameSpec& s, int key_rows) {
  FrameLayout l;
  l.key_rows = key_rows;
  l.top = s.key.empty() ? 12 : kPad + l.key_rows * 16.5 + 10;
  LayOutY(s, l);
  // The bottom margin holds the tick texts (at most three lines, or upright
  // at most kMaxUpright) and the x label: plan for the most, then keep the plot's height.
  const double upright_room = std::max(kMaxUpright, 2 * LineStep(kFont) + LineHeight(kFont));
  const double max_bottom = kH - kPad - LineHeight(kFont) - kSpace - (s.categories.empty() ? LineHeight(kFont) : upright_room) - kGap - kTick;
  const double plot_height = max_bottom - l.top;
  // The y label along the plot's height, on two lines at most.
  l.ylabel = WrapText(s.ylabel, plot_height - 2 * kPad, kFont, 2).lines;
  const double ylabel_width = l.ylabel.empty() ? 0 : (l.ylabel.size() - 1) * LineStep(kFont) + LineHeight(kFont);
  l.left = kPad + ylabel_width + kSpace + Widest(l.y_ticks, kFont) + kGap + kTick;
  if (s.categories.empty()) {
    LayOutNumericX(s, l, l.left);
  } else {
    l.right = kW - 12;
    LayOutCategories(s, l.left, l.right - l.left, l);
  }
  l.xlabel = FitText(s.xlabel, kW - 2 * kPad, kFont);
  l.bottom = kH - kPad - LineHeight(kFont) - kSpace - TickTextHeight(l) - kGap - kTick;
  return l;
}

std::string Coordinate(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double CanvasX(const FrameLayout& l, double x) { return AxisX(l, x, l.left, l.right - l.left); }

std::string FrameCommands(const FrameLayout& l, const FrameSpec& s) {
  // Screen coordinates run from the bottom; the layout's from the top.
  auto sx = [](double x) { return Screen(x / kW); };
  auto sy = [](double y) { return Screen(1 - y / kH); };
  std::string out = "set lmargin at screen " + sx(l.left) + "\nset rmargin at screen " + sx(l.right) +
                    "\nset tmargin at screen " + sy(l.top) + "\nset bmargin at screen " + sy(l.bottom) + "\n";
  out += "set xrange [" + Coordinate(l.xlow) + ":" + Coordinate(l.xhigh) + "]\nset yrange [" + Coordinate(l.ylow) + ":" + Coordinate(l.yhigh) + "]\n";
  if (l.x_log) out += "set logscale x\n";
  auto marks = [](const std::vector<double>& at) {
    std::string list;
    for (double v : at) list += (list.empty() ? "" : ", ") + std::string("'' ") + Coordinate(v);
    return "(" + list + ")";
  };
  std::vector<double> y_at;
  for (const auto& t : l.y_ticks) y_at.push_back(t.at);
  out += "set xtics " + marks(l.x_marks) + "\nset ytics " + marks(y_at) + "\nunset mxtics\nunset mytics\n";
  // Tick texts: under the marks, the first line's glyphs kGap below the tick's end.
  const double first_line = l.bottom + kTick + kGap;
  for (const auto& t : l.x_ticks) {
    for (std::size_t i = 0; i < t.lines.size(); ++i) {
      if (l.x_upright)  // reading upwards, ending just under the tick
        out += "set label " + GpString(t.lines[i]) + " at first " + Coordinate(t.at) + ", screen " + sy(first_line) +
               " right rotate by 90 front\n";
      else
        out += "set label " + GpString(t.lines[i]) + " at first " + Coordinate(t.at) + ", screen " +
               sy(first_line + kAscent - kCentreShift + i * LineStep(kFont)) + " center front\n";
    }
  }
  const double tick_text_right = l.left - kTick - kGap;
  for (const auto& t : l.y_ticks)
    out += "set label " + GpString(t.lines[0]) + " at screen " + sx(tick_text_right) + ", first " + Coordinate(t.at) +
           " right front\n";
  // The y label's lines, upright, left to right from the canvas's edge.
  for (std::size_t i = 0; i < l.ylabel.size(); ++i)
    out += "set label " + GpString(l.ylabel[i]) + " at screen " + sx(kPad + kAscent - kCentreShift + i * LineStep(kFont)) +
           ", screen " + sy((l.top + l.bottom) / 2) + " center rotate by 90 front\n";
  if (!l.xlabel.empty())
    out += "set label " + GpString(l.xlabel) + " at screen " + sx((l.left + l.right) / 2) + ", screen " +
           sy(kH - kPad - LineHeight(kFont) + kAscent - kCentreShift) + " center front\n";
  if (s.zero_line) out += "set arrow from graph 0, first 0 to graph 1, first 0 nohead dt 2 lc rgb '#555555' back\n";
  if (s.key.empty())
    out += "unset key\n";
  else
    out += "set key at screen 0.5, screen " + sy(kPad) + " center top horizontal\n";
  return out;
}

}  // namespace gig::plot
