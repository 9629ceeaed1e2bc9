// A set of bit strings of one fixed width (a whole number of 64-bit words),
// stored one after another in one array and found through an open-addressing
// hash table of their indices: the bases visited and the distinct label sets
// of the vertex enumeration (gig/finite/pivoting_vertices.h), possibly
// millions of them, without an allocation each.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace gig::finite {

class BitsetTable {
 public:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  explicit BitsetTable(int words);

  int words() const { return words_; }
  std::size_t size() const { return count_; }
  // The i-th string added (valid until the next Insert).
  const std::uint64_t* operator[](std::size_t i) const { return &bits_[i * words_]; }

  // Adds the words() words at `bits` unless present: the string's index, and
  // whether it is new.
  std::pair<std::size_t, bool> Insert(const std::uint64_t* bits);
  // The index of the string, or kNone.
  std::size_t Find(const std::uint64_t* bits) const;

  // Bytes held per string at most: its words twice (the array's capacity
  // doubles as it grows) and four slots (they are kept at most half full and
  // double, so between two and four per string).
  static double BytesPerString(int words) { return 16.0 * words + 4.0 * sizeof(std::size_t); }

 private:
  std::uint64_t Hash(const std::uint64_t* bits) const;
  bool Equal(std::size_t index, const std::uint64_t* bits) const;
  void Rehash(std::size_t slot_count);

  int words_;
  std::size_t count_ = 0;
  std::vector<std::uint64_t> bits_;
  std::vector<std::size_t> slots_;  // index + 1; 0 is an empty slot
};

}  // namespace gig::finite
