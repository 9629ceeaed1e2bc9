// Random numbers that are the same on every machine and standard library,
// for everything gig draws from a seed (generated games and instances).
// std::mt19937_64's output sequence is fixed by the C++ standard, but
// std::uniform_int_distribution and std::uniform_real_distribution are
// implementation-defined; these map the engine's 64-bit words to values
// themselves. Templates so that a test can feed chosen words.
#pragma once

#include <cstdint>
#include <limits>
#include <random>

#include "gig/error.h"

namespace gig {

using SeededEngine = std::mt19937_64;

template <typename Engine>
constexpr void RequireFullWords() {
  static_assert(Engine::min() == 0 && Engine::max() == std::numeric_limits<std::uint64_t>::max(),
                "the engine must produce uniform 64-bit words");
}

// Uniform on [lo, hi] (inclusive): rejection of the top partial block of
// 2⁶⁴ words, so that every value has the same number of accepted words.
template <typename Engine>
std::int64_t UniformInt(Engine& engine, std::int64_t lo, std::int64_t hi) {
  RequireFullWords<Engine>();
  if (lo > hi) throw Error("UniformInt: empty range");
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
  if (span == std::numeric_limits<std::uint64_t>::max())
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + engine());
  const std::uint64_t count = span + 1;
  // 2⁶⁴ mod count words at the top are redrawn, so that the accepted words,
  // [0, 2⁶⁴ − r), are a whole number of blocks of count.
  const std::uint64_t r = (std::numeric_limits<std::uint64_t>::max() % count + 1) % count;
  const std::uint64_t limit = 0 - r;  // 2⁶⁴ − r (unsigned wrap-around); 0 when r = 0
  for (;;) {
    const std::uint64_t w = engine();
    if (r == 0 || w < limit)
      return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + w % count);
  }
}

// Uniform on [0, 1): the top 53 bits of one word as a binary fraction
// (exact in a double).
template <typename Engine>
double UniformUnit(Engine& engine) {
  RequireFullWords<Engine>();
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

// Uniform on [lo, hi).
template <typename Engine>
double UniformReal(Engine& engine, double lo, double hi) {
  return lo + (hi - lo) * UniformUnit(engine);
}

}  // namespace gig
