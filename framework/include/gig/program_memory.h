// The working memory a player's programs need in the solver that solves
// them: the player describes its largest program's shape (ProgramShape: its
// blocks' sides and non-zeros, variables, cones, rows), the solver plans its
// own workspace for that shape, and the engine adds the plans up with every
// plugin's own estimate (gig/memory_estimate.h). Neither side knows the
// other: a game need not know what a solver copies, a solver need not know
// what a robot is.
#pragma once

#include <vector>

#include "gig/convex_program.h"
#include "gig/memory_estimate.h"
#include "gig/player.h"
#include "gig/solver.h"

namespace gig {

// `count` LMI blocks of side `side`, each with a dense constant and
// coefficients (all variables together) of `nonzeros` entries. Sizes are
// doubles: a description may be far larger than anything that fits.
struct LmiShape {
  double side = 0.0;
  double nonzeros = 0.0;
  double count = 1.0;
};

// `count` second-order cones ‖A y + b‖ ≤ gᵀy + h with `rows` rows of A,
// `nonzeros` entries of A and `g_nonzeros` of g each.
struct ConeShape {
  double rows = 0.0;
  double nonzeros = 0.0;
  double g_nonzeros = 0.0;
  double count = 1.0;
};

// A conic program's size (gig/convex_program.h), as a player describes it
// before building it.
struct GIG_API ProgramShape {
  double variables = 0.0;
  std::vector<LmiShape> lmis;
  std::vector<ConeShape> cones;
  double inequalities = 0.0;  // rows of G y ≤ h
  double inequality_nonzeros = 0.0;
  double equalities = 0.0;  // rows of E y = f
  double equality_nonzeros = 0.0;

  // The largest matrix block of the block form interior-point solvers build
  // (an LMI's side from 2 on, or rows + 1 for a cone): the size the solver
  // "auto" switches on. 0 when there is none.
  double LargestMatrixBlock() const;
};

// The shape of a program that exists (what a description is checked against).
GIG_API ProgramShape ShapeOf(const ConvexProgram& program);

// What a ConvexProgram of `shape` holds: each LMI's dense constant and sparse
// coefficients (one per variable, with its column index even when empty),
// each cone's dense A and g, and the linear rows as collected.
GIG_API double ProgramBytes(const ProgramShape& shape);

// Optional capability of a player: the shape of the largest program its
// BestResponse will hand the solver, known before any is built.
class GIG_API ProgramShapeEstimate {
 public:
  virtual ~ProgramShapeEstimate();
  virtual ProgramShape LargestProgram() const = 0;
};

// Optional capability of a solver: what it holds while it solves a program
// of `shape` (transient parts: one solve runs at a time) and what it keeps
// from one solve to the next (kept parts). A solver that holds other
// solvers plans what it hands them through SolverWorkingMemory.
class GIG_API WorkingMemoryEstimate {
 public:
  virtual ~WorkingMemoryEstimate();
  virtual MemoryPlan WorkingMemory(const ProgramShape& shape) const = 0;
};

// `solver`'s plan for `shape` (empty: it plans nothing).
GIG_API MemoryPlan SolverWorkingMemory(const Solver& solver, const ProgramShape& shape);

// What `solver` will hold while it solves `player`'s largest program (empty:
// the player or the solver describes nothing).
GIG_API MemoryPlan ProgramWorkingMemory(const Player& player, const Solver& solver);

}  // namespace gig
