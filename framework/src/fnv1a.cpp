#include "gig/fnv1a.h"

#include <cstdio>

namespace gig {

std::uint64_t Fnv1a64(std::string_view data) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // offset basis
  for (unsigned char byte : data) {
    h ^= byte;
    h *= 0x100000001b3ULL;  // FNV prime
  }
  return h;
}

std::string Fnv1a64Hex(std::string_view data) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(Fnv1a64(data)));
  return buf;
}

}  // namespace gig
