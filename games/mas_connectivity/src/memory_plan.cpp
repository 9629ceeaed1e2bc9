#include "gig/mas/memory_plan.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <string>

#include "gig/mas/sparse_spectrum.h"

namespace gig::mas {

namespace {

// Bytes per link of the model: the Link itself, its node in the model's
// index (std::map) and in the set that removes repeats while reading, and
// a few per-link vectors (weights, flags).
constexpr double kBytesPerLink = 200.0;
constexpr double kBytesPerRobot = 200.0;  // position, id, layer, per-robot vectors
// A dense n×n matrix of doubles.
double Dense(double n) { return 8.0 * n * n; }
// Dense matrices the dense eigen-solve holds: the Laplacian, the
// eigenvectors and LAPACK dsyevd's workspace (about 2n² + 6n doubles).
constexpr double kDenseSpectrumCopies = 4.0;
// Lanczos: the sparse Laplacian and its LDLᵀ factor (fill-in of a
// geometric graph taken as 8× its entries), 12 bytes an entry, and a Krylov
// basis of up to 60 vectors.
constexpr double kLanczosFill = 8.0;
constexpr double kKrylovVectors = 60.0;
// Blocks of the first scenario round: the reply at the current state and
// one more (the warm start or the first generated attack).
constexpr double kFirstRoundBlocks = 2.0;
// Coefficient entries a link adds to an attack block: 4 entries for each of
// up to 4 move variables.
constexpr double kCoefficientsPerLink = 4.0 * 4.0;
// What the builder keeps beside the program, per link: its LinkTerm (indices,
// weight and a gradient of up to 4 entries) and its index.
constexpr double kLinkTermBytes = 120.0;
// A sparse n×n coefficient: the Eigen::SparseMatrix object and its column
// index allocation, beside 4 bytes per column.
constexpr double kSparseMatrixBytes = 96.0;

std::string Count(double x) {
  char out[32];
  std::snprintf(out, sizeof out, x < 1e7 ? "%.0f" : "%.3g", x);
  return out;
}

std::string Square(double n) { return Count(n) + "×" + Count(n); }

}  // namespace

NetworkSize SizeOf(const Model& model) {
  return {model.num_robots(), static_cast<double>(model.links().size())};
}

MemoryPlan NetworkMemory(const NetworkSize& size) {
  MemoryPlan plan = ModelMemory(size);
  for (MemoryItem& item : SpectrumMemory(size)) plan.push_back(std::move(item));
  return plan;
}

MemoryPlan ModelMemory(const NetworkSize& size) {
  return {{kBytesPerLink * size.links, "for the model's " + Count(size.links) + " links"},
          {kBytesPerRobot * static_cast<double>(size.robots),
           "for its " + Count(static_cast<double>(size.robots)) + " robots"}};
}

MemoryPlan SpectrumMemory(const NetworkSize& size) {
  const double n = static_cast<double>(size.robots);
  const double links = std::min(size.links, 9.2e18);
  if (UseLanczos(static_cast<int>(std::min<long>(size.robots, 2147483647L)),
                 static_cast<long>(links)))
    return {{12.0 * (n + 2.0 * size.links) * (1.0 + kLanczosFill) + 8.0 * n * kKrylovVectors,
             "for λ₂ by Lanczos (the sparse Laplacian, its factor and a Krylov basis)",
             /*transient=*/true}};
  return {{kDenseSpectrumCopies * Dense(n),
           "for λ₂ by the dense eigen-solver (" + Square(n) + " matrices)", /*transient=*/true}};
}

ProgramShape OperatorProgramShape(const NetworkSize& size, long controlled,
                                  Formulation formulation, double distance_rows) {
  const double n = static_cast<double>(size.robots);
  const double moves = 2.0 * static_cast<double>(controlled);  // (x, y) per robot: at most
  ProgramShape shape;
  shape.variables = 1.0 + moves;
  // Each attack block: −α I and the link terms of the moved robots.
  shape.lmis.push_back({n, n + kCoefficientsPerLink * size.links, kFirstRoundBlocks});
  // The reduced EDM block: r×r, r ≤ 3, dense in every move variable.
  if (formulation == Formulation::kPaper) shape.lmis.push_back({3.0, 9.0 * moves, 1.0});
  // ‖δᵢ‖ ≤ dᵧ: 2 rows, in the robot's 2 moves (paper: in every basis column).
  const double cone_entries = formulation == Formulation::kPaper ? 2.0 * moves : 2.0;
  shape.cones.push_back({2.0, cone_entries, 0.0, static_cast<double>(controlled)});
  shape.inequalities = distance_rows;
  shape.inequality_nonzeros = (formulation == Formulation::kPaper ? moves : 4.0) * distance_rows;
  return shape;
}

MemoryPlan OperatorMemory(const NetworkSize& size, long controlled, Formulation formulation,
                          double distance_rows) {
  const double n = static_cast<double>(size.robots);
  const double m = static_cast<double>(controlled);
  const ProgramShape shape = OperatorProgramShape(size, controlled, formulation, distance_rows);
  const double moves = shape.variables - 1.0;
  MemoryPlan plan{
      {ProgramBytes(shape), "for its program at the first scenario round (" +
                                Count(kFirstRoundBlocks) + " blocks of " + Square(n) + ", " +
                                Count(distance_rows) + " minimum-distance rows)"},
      // The builder's state part: L(w) + γ11ᵀ over all links, the summed link
      // coefficients per move variable, and the link terms.
      {Dense(n) + moves * (kSparseMatrixBytes + 4.0 * (n + 1.0)) +
           (12.0 * kCoefficientsPerLink + kLinkTermBytes) * size.links,
       "for the program's state part (" + Square(n) + " and the link terms)"}};
  if (formulation == Formulation::kPaper)
    plan.push_back({8.0 * (2.0 * Dense(n) + 6.0 * n * m + 4.0 * m * m),
                    "for the EDM constraint's reduction (formulation: paper)"});
  return plan;
}

MemoryPlan JammingMemory(const NetworkSize& size, int spectra) {
  const double n = static_cast<double>(size.robots);
  // The full Laplacian, a copy with links cut, dsyevd's workspace (two), and
  // per spectrum its eigenvectors twice (by eigenvalue and by robot).
  const double copies = 4.0 + 2.0 * std::max(spectra, 1);
  return {{copies * Dense(n),
           "for the jamming attacker's dense spectra (" + std::to_string(std::max(spectra, 1)) +
               " of " + Square(n) + ")",
           /*transient=*/true}};
}

}  // namespace gig::mas
