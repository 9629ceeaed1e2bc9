#include "text_extent.h"

#include <algorithm>
#include <cstdint>

namespace gig::plot {

namespace {

// DejaVu Sans advance widths of ASCII 32 … 126, in units of 1/2048 em (its hmtx table).
constexpr std::uint16_t kAscii[95] = {
    651,  821,  942,  1716, 1303, 1946, 1597, 563,  799,  799,  1024, 1716, 651,  739,  651,  690,   // ' ' … '/'
    1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 690,  690,  1716, 1716, 1716, 1087,  // '0' … '?'
    2048, 1401, 1405, 1430, 1577, 1294, 1178, 1587, 1540, 604,  604,  1343, 1141, 1767, 1532, 1612,  // '@' … 'O'
    1235, 1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403, 1251, 1403, 799,  690,  799,  1716, 1024,  // 'P' … '_'
    1024, 1255, 1300, 1126, 1300, 1260, 721,  1300, 1298, 569,  569,  1186, 569,  1995, 1298, 1253,  // '`' … 'o'
    1300, 1300, 842,  1067, 803,  1298, 1212, 1675, 1212, 1212, 1075, 1303, 690,  1303, 1716};       // 'p' … '~'

// The characters gig writes itself beyond ASCII, with their DejaVu Sans advances (1/2048 em).
struct Advance {
  char32_t cp;
  std::uint16_t width;
};
constexpr Advance kWritten[] = {{0x00B7, 651},  {0x0394, 1401}, {0x03B5, 1107}, {0x03BB, 1212}, {0x2019, 651},
                                {0x2026, 2048}, {0x2082, 821},  {0x2212, 1716}};

// A character's width in em: ASCII and the characters gig writes from the
// font's table; others wide (1 em for scripts whose glyphs are square, 0.8
// em else), so that an estimate errs wide.
double CharEm(char32_t cp) {
  if (cp >= 32 && cp <= 126) return kAscii[cp - 32] / 2048.0;
  for (const auto& a : kWritten)
    if (a.cp == cp) return a.width / 2048.0;
  if (cp >= 0x1100) return 1.0;
  return 0.8;
}

// The code points of UTF-8 text (a byte that starts no character counts as one).
template <typename F>
void EachChar(std::string_view text, F f) {
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char b = static_cast<unsigned char>(text[i]);
    const std::size_t n = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 1;
    char32_t cp = n == 1 ? b : b & (0x7F >> n);
    for (std::size_t k = 1; k < n && i + k < text.size(); ++k) cp = (cp << 6) | (text[i + k] & 0x3F);
    f(i, n, cp);
    i += n;
  }
}

}  // namespace

double TextWidth(std::string_view text, double font) {
  double em = 0;
  EachChar(text, [&](std::size_t, std::size_t, char32_t cp) { em += CharEm(cp); });
  return em * font;
}

std::string FitText(std::string_view text, double width, double font) {
  if (TextWidth(text, font) <= width) return std::string(text);
  const double room = width - TextWidth("…", font);
  std::string out;
  double used = 0;
  bool full = false;
  EachChar(text, [&](std::size_t at, std::size_t n, char32_t cp) {
    if (full) return;
    const double w = CharEm(cp) * font;
    if (used + w > room) {
      full = true;
      return;
    }
    used += w;
    out.append(text.substr(at, n));
  });
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out + "…";
}

WrappedText WrapText(std::string_view text, double width, double font, int max_lines) {
  WrappedText out;
  std::vector<std::string> lines;
  std::string line;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t end = std::min(text.find(' ', at), text.size());
    std::string word(text.substr(at, end - at));
    at = end + 1;
    if (word.empty()) continue;
    if (TextWidth(word, font) > width) {  // a word wider than a line: cut
      word = FitText(word, width, font);
      out.whole = false;
    }
    const std::string joined = line.empty() ? word : line + " " + word;
    if (line.empty() || TextWidth(joined, font) <= width) {
      line = joined;
    } else {
      lines.push_back(line);
      line = word;
    }
  }
  if (!line.empty()) lines.push_back(line);
  const std::size_t keep = static_cast<std::size_t>(std::max(1, max_lines));
  if (lines.size() > keep) {  // the last line kept ends with "…"
    out.whole = false;
    std::string rest = lines[keep - 1];
    for (std::size_t i = keep; i < lines.size(); ++i) rest += " " + lines[i];
    lines.resize(keep);
    lines.back() = FitText(rest, width, font);
  }
  out.lines = std::move(lines);
  return out;
}

}  // namespace gig::plot
