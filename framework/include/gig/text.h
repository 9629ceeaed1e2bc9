// User text in a config: whether it is UTF-8, whether it is a valid name, and
// how to quote it in a message without pasting megabytes or bad bytes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "gig/plugin_object.h"

namespace gig {

// Names of layers, players, events and plugin instances (compare): 1 to
// kMaxNameLength characters from A-Z a-z 0-9 _ . -, the first a letter, a
// digit or '_'. Names end up in file columns, run.json keys and messages.
inline constexpr std::size_t kMaxNameLength = 128;
GIG_API bool IsName(std::string_view text);
// What IsName asks for, for messages: "a name of 1 to 128 characters ...".
GIG_API std::string NameRule();

// The offset of the first byte that does not belong to a well-formed UTF-8
// sequence (no overlong forms, surrogates or code points above U+10FFFF);
// text.size() when the whole text is UTF-8.
GIG_API std::size_t FirstInvalidUtf8(std::string_view text);

// `text` as it may appear inside a message: at most 60 characters (then
// "…(N bytes)"), with " and \ escaped, a newline as \n, and other control
// characters and bytes that are not UTF-8 as \xHH.
GIG_API std::string Printable(std::string_view text);

}  // namespace gig
