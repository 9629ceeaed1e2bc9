#include "gig/program_memory.h"

#include <algorithm>

namespace gig {

ProgramShapeEstimate::~ProgramShapeEstimate() = default;
WorkingMemoryEstimate::~WorkingMemoryEstimate() = default;

double ProgramShape::LargestMatrixBlock() const {
  double largest = 0.0;
  for (const LmiShape& lmi : lmis)
    if (lmi.count > 0.0 && lmi.side >= 2.0) largest = std::max(largest, lmi.side);
  for (const ConeShape& cone : cones)
    if (cone.count > 0.0 && cone.rows > 0.0) largest = std::max(largest, cone.rows + 1.0);
  return largest;
}

ProgramShape ShapeOf(const ConvexProgram& program) {
  ProgramShape shape;
  shape.variables = program.num_variables();
  for (const LmiBlock& block : program.lmis()) {
    double nonzeros = 0.0;
    for (const SparseMatrix& f : block.coefficients) nonzeros += static_cast<double>(f.nonZeros());
    shape.lmis.push_back({static_cast<double>(block.constant.rows()), nonzeros, 1.0});
  }
  for (const SecondOrderCone& cone : program.cones())
    shape.cones.push_back({static_cast<double>(cone.a.rows()),
                           static_cast<double>((cone.a.array() != 0.0).count()),
                           static_cast<double>((cone.g.array() != 0.0).count()), 1.0});
  shape.inequalities = program.num_inequalities();
  shape.inequality_nonzeros = static_cast<double>(program.inequality_matrix().nonZeros());
  shape.equalities = program.num_equalities();
  shape.equality_nonzeros = static_cast<double>(program.equality_matrix().nonZeros());
  return shape;
}

namespace {

// An Eigen::SparseMatrix object with its column index allocated, beside 4
// bytes per column; an entry (value and row index); a collected row entry
// (an Eigen::Triplet: two ints and the value).
constexpr double kSparseMatrixBytes = 96.0;
constexpr double kSparseEntryBytes = 12.0;
constexpr double kTripletBytes = 16.0;

}  // namespace

double ProgramBytes(const ProgramShape& shape) {
  const double v = shape.variables;
  double bytes = 8.0 * v;  // the objective
  for (const LmiShape& lmi : shape.lmis)
    bytes += lmi.count * (8.0 * lmi.side * lmi.side + kSparseEntryBytes * lmi.nonzeros +
                          v * (kSparseMatrixBytes + 4.0 * (lmi.side + 1.0)));
  for (const ConeShape& cone : shape.cones)
    bytes += cone.count * 8.0 * ((cone.rows + 1.0) * v + cone.rows);
  bytes += kTripletBytes * (shape.inequality_nonzeros + shape.equality_nonzeros) +
           8.0 * (shape.inequalities + shape.equalities);
  return bytes;
}

MemoryPlan SolverWorkingMemory(const Solver& solver, const ProgramShape& shape) {
  const auto* estimate = dynamic_cast<const WorkingMemoryEstimate*>(&solver);
  return estimate ? estimate->WorkingMemory(shape) : MemoryPlan{};
}

MemoryPlan ProgramWorkingMemory(const Player& player, const Solver& solver) {
  const auto* described = dynamic_cast<const ProgramShapeEstimate*>(&player);
  return described ? SolverWorkingMemory(solver, described->LargestProgram()) : MemoryPlan{};
}

}  // namespace gig
