#include "gig/finite/bitset_table.h"

#include <algorithm>

namespace gig::finite {

BitsetTable::BitsetTable(int words) : words_(std::max(words, 1)), slots_(64, 0) {}

std::uint64_t BitsetTable::Hash(const std::uint64_t* bits) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int w = 0; w < words_; ++w) {
    // splitmix64's finaliser on each word, chained.
    std::uint64_t z = bits[w] + h;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    h = z ^ (z >> 31);
  }
  return h;
}

bool BitsetTable::Equal(std::size_t index, const std::uint64_t* bits) const {
  // A loop, not std::equal: that calls memcmp, costly for the one or two
  // words a string usually has.
  const std::uint64_t* stored = &bits_[index * words_];
  for (int w = 0; w < words_; ++w)
    if (stored[w] != bits[w]) return false;
  return true;
}

void BitsetTable::Rehash(std::size_t slot_count) {
  slots_.assign(slot_count, 0);
  const std::size_t mask = slot_count - 1;
  for (std::size_t i = 0; i < count_; ++i) {
    std::size_t s = Hash(&bits_[i * words_]) & mask;
    while (slots_[s] != 0) s = (s + 1) & mask;
    slots_[s] = i + 1;
  }
}

std::size_t BitsetTable::Find(const std::uint64_t* bits) const {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t s = Hash(bits) & mask;; s = (s + 1) & mask) {
    if (slots_[s] == 0) return kNone;
    if (Equal(slots_[s] - 1, bits)) return slots_[s] - 1;
  }
}

std::pair<std::size_t, bool> BitsetTable::Insert(const std::uint64_t* bits) {
  const std::size_t mask = slots_.size() - 1;
  std::size_t s = Hash(bits) & mask;
  for (; slots_[s] != 0; s = (s + 1) & mask)
    if (Equal(slots_[s] - 1, bits)) return {slots_[s] - 1, false};
  bits_.insert(bits_.end(), bits, bits + words_);
  slots_[s] = ++count_;
  if (2 * count_ > slots_.size()) Rehash(2 * slots_.size());  // at most half full
  return {count_ - 1, true};
}

}  // namespace gig::finite
