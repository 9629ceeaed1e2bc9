#include "safe_text.h"

#include <cstdint>
#include <cstdio>

namespace gig::plot {

namespace {

// Decodes the character at text[at]: its length in bytes, or 0 when the
// bytes there are not well-formed UTF-8 (RFC 3629).
std::size_t Decode(std::string_view text, std::size_t at, char32_t &cp) {
  const auto byte = [&](std::size_t i) {
    return static_cast<unsigned char>(text[i]);
  };
  const unsigned char b0 = byte(at);
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  }
  std::size_t length;
  char32_t min;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2, min = 0x80, cp = b0 & 0x1F;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3, min = 0x800, cp = b0 & 0x0F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4, min = 0x10000, cp = b0 & 0x07;
  } else {
    return 0;
  }
  if (at + length > text.size())
    return 0;
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(at + i) & 0xC0) != 0x80)
      return 0;
    cp = (cp << 6) | (byte(at + i) & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
    return 0;
  return length;
}

bool IsNoncharacter(char32_t cp) {
  return (cp >= 0xFDD0 && cp <= 0xFDEF) || (cp & 0xFFFE) == 0xFFFE;
}

// Printable non-ASCII characters: none that controls, separates lines,
// reorders or hides text.
bool IsPlainNonAscii(char32_t cp) {
  if (cp < 0xA0 || cp == 0xAD || IsNoncharacter(cp))
    return false;
  if (cp >= 0x2000 && cp <= 0x200F)
    return cp < 0x200B; // spaces yes; zero-width, marks no
  if (cp >= 0x2028 && cp <= 0x202E)
    return false; // separators, bidirectional embedding
  if (cp >= 0x2060 && cp <= 0x206F)
    return false; // invisible operators, isolates
  if (cp == 0xFEFF || (cp >= 0xFFF0 && cp <= 0xFFFB))
    return false;
  return true;
}

bool IsPlainAscii(char c) {
  static constexpr std::string_view kPunctuation = " -_.,:;+=()[]<>/|!?%*&~#";
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
         (c >= '0' && c <= '9') ||
         kPunctuation.find(c) != std::string_view::npos;
}

std::string Hex(unsigned value, int digits) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%0*x", digits, value);
  return buf;
}

} // namespace

std::size_t FindInvalidUtf8(std::string_view text) {
  char32_t cp;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t n = Decode(text, at, cp);
    if (n == 0)
      return at;
    at += n;
  }
  return std::string_view::npos;
}

namespace {

// `text` code point by code point, at most `max_chars` of them (then "…"):
// `put(out, at, n, cp)` appends what stands for the n bytes at `at` (n = 0:
// one byte that is not UTF-8).
template <typename Put>
std::string EachCodePoint(std::string_view text, std::size_t max_chars, Put put) {
  std::string out;
  std::size_t chars = 0;
  char32_t cp = 0;
  for (std::size_t at = 0; at < text.size(); ++chars) {
    if (chars == max_chars)
      return out + "…";
    const std::size_t n = Decode(text, at, cp);
    put(out, at, n, cp);
    at += n ? n : 1;
  }
  return out;
}

}  // namespace

std::string PlainText(std::string_view text, std::size_t max_chars) {
  return EachCodePoint(text, max_chars,
                       [&](std::string& out, std::size_t at, std::size_t n, char32_t cp) {
                         if (n == 1 && IsPlainAscii(text[at]))
                           out += text[at];
                         else if (n > 1 && IsPlainNonAscii(cp))
                           out.append(text, at, n);
                         else
                           out += '?';
                       });
}

std::string GpString(std::string_view text) {
  return "'" + PlainText(text) + "'";
}

std::string DataText(std::string_view text) {
  return "\"" + PlainText(text) + "\"";
}

std::string FileStem(std::string_view text) {
  constexpr std::size_t kMaxKept = 32;
  std::string out;
  bool whole = text.size() <= kMaxKept && !text.empty();
  for (char c : text.substr(0, kMaxKept)) {
    if ((c & 0xC0) ==
        0x80) { // a UTF-8 continuation byte: its character is one '_'
      whole = false;
      continue;
    }
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                      (c >= '0' && c <= '9') || c == '-' || c == '_';
    out += keep ? c : '_';
    whole &= keep;
  }
  if (whole)
    return out;
  std::uint32_t hash = 2166136261u; // FNV-1a
  for (char c : text)
    hash = (hash ^ static_cast<unsigned char>(c)) * 16777619u;
  return out + (out.empty() ? "" : "-") + Hex(hash, 8);
}

std::string XmlEscape(std::string_view text) {
  std::string out;
  char32_t cp;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t n = Decode(text, at, cp);
    if (n == 0 || (cp < 0x20 && cp != '\t' && cp != '\n') || cp == 0x7F ||
        IsNoncharacter(cp)) {
      out += "\uFFFD";
    } else if (n > 1) {
      out.append(text, at, n);
    } else {
      switch (text[at]) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += text[at];
      }
    }
    at += n ? n : 1;
  }
  return out;
}

std::string Shown(std::string_view text, std::size_t max_chars) {
  return EachCodePoint(text, max_chars,
                       [&](std::string& out, std::size_t at, std::size_t n, char32_t cp) {
                         if (n == 0 || cp < 0x20 || cp == 0x7F || (n > 1 && !IsPlainNonAscii(cp))) {
                           for (std::size_t i = 0; i < (n ? n : 1); ++i)
                             out += "\\x" + Hex(static_cast<unsigned char>(text[at + i]), 2);
                         } else {
                           out.append(text, at, n);
                         }
                       });
}

} // namespace gig::plot
