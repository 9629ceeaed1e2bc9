// Reading a figure's layout back from gnuplot's SVG, independently of the
// code that laid it out: every text element with its box (the advance widths
// of its characters read from the DejaVu Sans font file itself, its cmap and
// hmtx tables; height ascent to descent from its hhea table; turned as the
// element's transform says), the plot's border, and each plot element's paths.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gig::testing {

// Advance widths of a TrueType font (cmap format 4: the Basic Multilingual Plane).
class FontMetrics {
 public:
  explicit FontMetrics(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    b_ = s.str();
    const std::size_t tables = U16(4);
    for (std::size_t i = 0; i < tables; ++i) {
      const std::size_t rec = 12 + 16 * i;
      table_[b_.substr(rec, 4)] = U32(rec + 8);
    }
    units_ = U16(Table("head") + 18);
    ascent_ = static_cast<std::int16_t>(U16(Table("hhea") + 4));
    descent_ = -static_cast<std::int16_t>(U16(Table("hhea") + 6));
    metrics_ = U16(Table("hhea") + 34);
    hmtx_ = Table("hmtx");
    const std::size_t cmap = Table("cmap");
    for (std::size_t i = 0, n = U16(cmap + 2); i < n; ++i) {
      const std::size_t rec = cmap + 4 + 8 * i;
      if (U16(rec) == 3 && U16(rec + 2) == 1 && U16(cmap + U32(rec + 4)) == 4) format4_ = cmap + U32(rec + 4);
    }
    if (!format4_) throw std::runtime_error(path + ": no Unicode cmap of format 4");
  }
  // In em.
  double Advance(char32_t cp) const {
    const std::size_t glyph = Glyph(cp);
    const std::size_t at = hmtx_ + 4 * std::min<std::size_t>(glyph, metrics_ - 1);
    return U16(at) / static_cast<double>(units_);
  }
  double Width(const std::string& utf8) const {
    double em = 0;
    for (std::size_t i = 0; i < utf8.size();) {
      const unsigned char c = utf8[i];
      const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : 4;
      char32_t cp = n == 1 ? c : c & (0x7F >> n);
      for (std::size_t k = 1; k < n; ++k) cp = (cp << 6) | (utf8[i + k] & 0x3F);
      em += Advance(cp);
      i += n;
    }
    return em;
  }
  double Ascent() const { return ascent_ / static_cast<double>(units_); }
  double Descent() const { return descent_ / static_cast<double>(units_); }

 private:
  std::size_t U16(std::size_t at) const {
    return (std::size_t(std::uint8_t(b_.at(at))) << 8) | std::uint8_t(b_.at(at + 1));
  }
  std::size_t U32(std::size_t at) const { return (U16(at) << 16) | U16(at + 2); }
  std::size_t Table(const std::string& tag) const {
    const auto it = table_.find(tag);
    if (it == table_.end()) throw std::runtime_error("font has no " + tag + " table");
    return it->second;
  }
  std::size_t Glyph(char32_t cp) const {
    if (cp > 0xFFFF) return 0;
    const std::size_t segs = U16(format4_ + 6) / 2;
    const std::size_t ends = format4_ + 14, starts = ends + 2 * segs + 2, deltas = starts + 2 * segs,
                      offsets = deltas + 2 * segs;
    for (std::size_t i = 0; i < segs; ++i) {
      if (cp > U16(ends + 2 * i)) continue;
      if (cp < U16(starts + 2 * i)) return 0;
      const std::size_t ro = U16(offsets + 2 * i);
      if (ro == 0) return (cp + U16(deltas + 2 * i)) & 0xFFFF;
      const std::size_t g = U16(offsets + 2 * i + ro + 2 * (cp - U16(starts + 2 * i)));
      return g == 0 ? 0 : (g + U16(deltas + 2 * i)) & 0xFFFF;
    }
    return 0;
  }
  std::string b_;
  std::map<std::string, std::size_t> table_;
  std::size_t units_ = 2048, metrics_ = 0, hmtx_ = 0, format4_ = 0;
  double ascent_ = 0, descent_ = 0;
};

struct Box {
  double x0, y0, x1, y1;
  double width() const { return x1 - x0; }
  bool Overlaps(const Box& o, double slack = 0.5) const {
    return x0 < o.x1 - slack && o.x0 < x1 - slack && y0 < o.y1 - slack && o.y0 < y1 - slack;
  }
};

struct SvgText {
  std::string text;
  double x = 0, y = 0, rotate = 0, size = 0;
  std::string anchor;  // start, middle, end
  Box box{};
};

struct PlotElement {
  std::string label;  // its <title>
  std::vector<std::vector<std::pair<double, double>>> paths;  // each (sub)path's points, from one M to the next
};

struct SvgLayout {
  double width = 0, height = 0;
  Box border{};  // the plot's border (the first closed rectangle path)
  std::vector<SvgText> texts;  // non-empty ones
  std::vector<PlotElement> elements;
};

inline std::string Unescape(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&apos;", "'"}, {"&amp;", "&"}})
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  return s;
}

// The subpaths of a path's data: each M starts one (gnuplot draws all the
// bars of an element in one path, each bar a subpath).
inline std::vector<std::vector<std::pair<double, double>>> Subpaths(const std::string& d) {
  std::vector<std::vector<std::pair<double, double>>> out;
  static const std::regex kPoint(R"re(([ML])\s*([-0-9.]+),([-0-9.]+))re");
  for (std::sregex_iterator it(d.begin(), d.end(), kPoint), end; it != end; ++it) {
    if ((*it)[1] == "M" || out.empty()) out.emplace_back();
    out.back().emplace_back(std::stod((*it)[2]), std::stod((*it)[3]));
  }
  return out;
}

// Parses gnuplot's SVG (terminal svg, as gig draws it).
inline SvgLayout ReadSvgLayout(const std::string& svg, const FontMetrics& font) {
  SvgLayout l;
  std::smatch m;
  if (std::regex_search(svg, m, std::regex(R"re(<svg[^>]*viewBox="0 0 ([0-9.]+) ([0-9.]+)")re")))
    l.width = std::stod(m[1]), l.height = std::stod(m[2]);
  static const std::regex kText(
      R"re(<g transform="translate\(([-0-9.]+),([-0-9.]+)\)(?: rotate\(([-0-9.]+)\))?"[^>]*font-size="([0-9.]+)"[^>]*text-anchor="([a-z]+)">\s*<text>([^<]*)</text>)re");
  for (std::sregex_iterator it(svg.begin(), svg.end(), kText), end; it != end; ++it) {
    SvgText t;
    t.x = std::stod((*it)[1]), t.y = std::stod((*it)[2]);
    t.rotate = (*it)[3].matched ? std::stod((*it)[3]) : 0;
    t.size = std::stod((*it)[4]);
    t.anchor = (*it)[5];
    t.text = Unescape((*it)[6]);
    if (t.text.empty()) continue;
    const double w = font.Width(t.text) * t.size, asc = font.Ascent() * t.size, desc = font.Descent() * t.size;
    const double start = t.anchor == "middle" ? -w / 2 : t.anchor == "end" ? -w : 0;
    // The box in the text's own frame: [start, start + w] along, [-asc, desc] across.
    if (t.rotate == 0) t.box = {t.x + start, t.y - asc, t.x + start + w, t.y + desc};
    else if (std::fabs(t.rotate + 90) < 1e-9 || std::fabs(t.rotate - 270) < 1e-9)  // along: upwards
      t.box = {t.x - asc, t.y - start - w, t.x + desc, t.y - start};
    else throw std::runtime_error("a text turned by " + std::to_string(t.rotate) + "°: not read by this test");
    l.texts.push_back(t);
  }
  static const std::regex kRect(
      R"re(d='M([-0-9.]+),([-0-9.]+) L([-0-9.]+),([-0-9.]+) L([-0-9.]+),([-0-9.]+) L([-0-9.]+),([-0-9.]+) L\1,\2 Z)re");
  if (std::regex_search(svg, m, kRect)) {
    const double xs[] = {std::stod(m[1]), std::stod(m[3]), std::stod(m[5]), std::stod(m[7])};
    const double ys[] = {std::stod(m[2]), std::stod(m[4]), std::stod(m[6]), std::stod(m[8])};
    l.border = {*std::min_element(xs, xs + 4), *std::min_element(ys, ys + 4), *std::max_element(xs, xs + 4),
                *std::max_element(ys, ys + 4)};
  }
  // Plot elements: each <g id="gnuplot_plot_N"> to its </g>.
  static const std::regex kElement(R"re(<g id="gnuplot_plot_[0-9]+" ><title>([^<]*)</title>)re");
  std::vector<std::pair<std::size_t, std::string>> starts;
  for (std::sregex_iterator it(svg.begin(), svg.end(), kElement), end; it != end; ++it)
    starts.emplace_back(it->position(), Unescape((*it)[1]));
  static const std::regex kPath(R"re(<path[^>]* d='([^']*)')re");
  for (std::size_t i = 0; i < starts.size(); ++i) {
    // To the element's own </g>: the <g> and </g> after it balanced.
    std::size_t to = starts[i].first + 2;
    for (int depth = 1; depth > 0;) {
      const std::size_t open = svg.find("<g", to), close = svg.find("</g>", to);
      if (close == std::string::npos) throw std::runtime_error("plot element " + starts[i].second + " is not closed");
      if (open < close) ++depth, to = open + 2;
      else --depth, to = close + 4;
    }
    const std::string part = svg.substr(starts[i].first, to - starts[i].first);
    PlotElement e{starts[i].second, {}};
    for (std::sregex_iterator it(part.begin(), part.end(), kPath), end; it != end; ++it)
      for (auto& sub : Subpaths((*it)[1])) e.paths.push_back(std::move(sub));
    l.elements.push_back(std::move(e));
  }
  return l;
}

// The y label: the upright texts left of the plot, their lines left to right.
inline std::string YLabelText(const SvgLayout& l) {
  std::vector<const SvgText*> lines;
  for (const auto& t : l.texts)
    if (t.rotate != 0 && t.box.x1 < l.border.x0) lines.push_back(&t);
  std::sort(lines.begin(), lines.end(), [](const SvgText* a, const SvgText* b) { return a->x < b->x; });
  std::string out;
  for (const auto* t : lines) out += (out.empty() ? "" : " ") + t->text;
  return out;
}

}  // namespace gig::testing
