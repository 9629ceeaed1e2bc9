// The class of a program a player's best response hands a solver: conic
// (ConvexProgram: LMIs, cones, linear rows; an SDP or an LP) or nonlinear
// (NonlinearProgram). Players, games and solvers declare theirs, so that a
// mismatch is a config error at composition.
#pragma once

namespace gig {

enum class ProgramClass { kConic, kNonlinear };
const char* ToString(ProgramClass program_class);  // "conic", "nonlinear"
// The solver family's name as plugins declare it ("conic", "nonlinear").
const char* FamilyName(ProgramClass program_class);

}  // namespace gig
