// What the MAS game's objects will hold at the peak of a run, estimated from
// the network's size alone, before anything large is built (the contract is
// in docs/reliability.md, "Memory"; the constants are calibrated against
// measured peaks in docs/performance.md, "Memory estimate").
#pragma once

#include "gig/memory_estimate.h"
#include "gig/program_memory.h"
#include "gig/mas/model.h"
#include "gig/mas/operator_program.h"

namespace gig::mas {

struct NetworkSize {
  long robots = 0;
  double links = 0.0;  // a double: a complete network of 10⁶ robots has 5·10¹¹
};

NetworkSize SizeOf(const Model& model);

// The model: its links, their index, and the set that removes repeats while
// they are read.
MemoryPlan ModelMemory(const NetworkSize& size);
// One λ₂ of the network: the dense solver's matrices, or Lanczos's sparse
// factorisation and Krylov basis (UseLanczos decides, as network.cpp does).
MemoryPlan SpectrumMemory(const NetworkSize& size);
// What the game itself holds: the model and one λ₂.
MemoryPlan NetworkMemory(const NetworkSize& size);
// The shape of an operator's program (operator_program.h) at the first
// scenario round: 2 attack blocks of the network's side, the move limits, and
// `distance_rows` minimum-distance rows. Each further scenario round adds one
// block of the same size (not described: how many there will be is known
// only when the rounds run). The solver plans its own working memory for it
// (gig/program_memory.h).
ProgramShape OperatorProgramShape(const NetworkSize& size, long controlled,
                                  Formulation formulation, double distance_rows);
// What an operator moving `controlled` robots keeps between its turns: that
// program and its builder's state part.
MemoryPlan OperatorMemory(const NetworkSize& size, long controlled, Formulation formulation,
                          double distance_rows);
// A jamming attacker that keeps `spectra` dense spectra at once (branch and
// bound: one per level of its search, ψ + 1), its dense Laplacian and a copy.
MemoryPlan JammingMemory(const NetworkSize& size, int spectra);

}  // namespace gig::mas
