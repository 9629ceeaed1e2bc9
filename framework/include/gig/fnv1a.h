// FNV-1a, 64 bits: a small dependency-free checksum. It names a file's
// content well enough to tell two results apart (it is not a defence
// against someone forging a file).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "gig/plugin_object.h"

namespace gig {

GIG_API std::uint64_t Fnv1a64(std::string_view data);
// The same as 16 lowercase hex digits.
GIG_API std::string Fnv1a64Hex(std::string_view data);

}  // namespace gig
