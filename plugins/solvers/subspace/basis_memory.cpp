#include "basis_memory.h"

namespace gig::sdp {

namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

void Mix(std::uint64_t& h, std::uint64_t v) {
  for (int byte = 0; byte < 8; ++byte) {
    h ^= (v >> (8 * byte)) & 0xffu;
    h *= kFnvPrime;
  }
}

}  // namespace

std::uint64_t FamilyOf(const LmiBlock& block) {
  std::uint64_t h = kFnvOffset;
  Mix(h, static_cast<std::uint64_t>(block.constant.rows()));
  Mix(h, block.coefficients.size());
  for (const SparseMatrix& f : block.coefficients) {
    Mix(h, static_cast<std::uint64_t>(f.nonZeros()));
    for (int col = 0; col < f.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(f, col); it; ++it)
        Mix(h, (static_cast<std::uint64_t>(it.row()) << 32) | static_cast<std::uint64_t>(it.col()));
  }
  return h;
}

std::vector<Eigen::MatrixXd> BasisMemory::Recall(std::uint64_t family) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [key, bases] : entries_)
    if (key == family) return bases;
  return {};
}

void BasisMemory::Remember(std::uint64_t family, std::vector<Eigen::MatrixXd> bases) {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_.remove_if([&](const auto& entry) { return entry.first == family; });
  entries_.emplace_front(family, std::move(bases));
  while (entries_.size() > capacity_) entries_.pop_back();
}

}  // namespace gig::sdp
