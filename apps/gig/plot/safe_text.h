// Names from a run.json (robots, layers, events, players) are untrusted: one
// written as "s`touch x`" or holding a newline and "EOD" would run commands
// or end a data block if pasted into gnuplot's input as they are. These are
// the only ways a string is written into gnuplot's input, an SVG, a page, a
// file name or a message.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gig::plot {

// Offset of the first byte that is not part of well-formed UTF-8 (no
// overlong forms, no surrogates, nothing above U+10FFFF), or npos.
std::size_t FindInvalidUtf8(std::string_view text);

// `text` with every character outside a whitelist replaced by '?': ASCII
// letters, digits, space, the punctuation - _ . , : ; + = ( ) [ ] < > / | ! ?
// % * & ~ # and printable non-ASCII characters (no controls, line or
// paragraph separators, bidirectional overrides, zero-width characters or
// noncharacters). So it never holds a quote, backquote, backslash, @, $ or
// a newline: it cannot end a gnuplot string or a data block line, expand a
// macro or run a command. Longer than `max_chars` characters, it is cut
// there and ends with "…".
std::string PlainText(std::string_view text, std::size_t max_chars = 100);

// A gnuplot string literal ('...') of PlainText(text).
std::string GpString(std::string_view text);

// A field of a gnuplot data block ("...") of PlainText(text).
std::string DataText(std::string_view text);

// A file name stem for `text`: letters, digits, - and _ only, at most about
// 40 bytes. A text that is not kept whole (other characters, longer) gets
// 8 hex digits of a hash of the whole text appended, so that e.g. "x/1" and
// "x_1" give different stems.
std::string FileStem(std::string_view text);

// `text` for XML and HTML: & < > " ' escaped; controls other than tab and
// newline, noncharacters and bytes that are not UTF-8 replaced by U+FFFD
// (XML allows none of them, even escaped).
std::string XmlEscape(std::string_view text);

// `text` for an error message on a terminal: controls and bytes that are
// not UTF-8 as \xNN, cut after `max_chars` characters.
std::string Shown(std::string_view text, std::size_t max_chars = 80);

} // namespace gig::plot
