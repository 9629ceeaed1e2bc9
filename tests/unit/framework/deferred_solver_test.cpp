// gig::DeferredConicSolver: the solver is made once, at the first Solve or
// WorkingMemory, not before; a failed making is tried again; both calls reach
// the made solver. OpenEngineEntry names the file it cannot open.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "gig/deferred_solver.h"
#include "gig/error.h"

namespace gig {
namespace GIG_TEST_LOCAL {

class KnownSolver : public ConicSolver, public WorkingMemoryEstimate {
 public:
  SolveResult Solve(const ConvexProgram&) override {
    SolveResult r;
    r.solver_message = "known";
    return r;
  }
  MemoryPlan WorkingMemory(const ProgramShape& shape) const override {
    return {{shape.variables, "for the test", true}};
  }
};

TEST(DeferredConicSolver, MakesTheSolverOnceAtItsFirstUse) {
  int made = 0;
  DeferredConicSolver deferred([&made] {
    ++made;
    return std::make_shared<KnownSolver>();
  });
  EXPECT_EQ(made, 0);
  EXPECT_FALSE(deferred.made());
  ProgramShape shape;
  shape.variables = 7.0;
  const MemoryPlan plan = deferred.WorkingMemory(shape);
  ASSERT_EQ(plan.size(), 1u);
  EXPECT_EQ(plan[0].bytes, 7.0);
  EXPECT_EQ(deferred.Solve(ConvexProgram(1)).solver_message, "known");
  EXPECT_EQ(deferred.Solve(ConvexProgram(1)).solver_message, "known");
  EXPECT_EQ(made, 1);
  EXPECT_TRUE(deferred.made());
}

TEST(DeferredConicSolver, TriesAgainAfterAFailedMaking) {
  int calls = 0;
  DeferredConicSolver deferred([&calls]() -> std::shared_ptr<ConicSolver> {
    if (++calls == 1) throw PluginError("no engine");
    return std::make_shared<KnownSolver>();
  });
  EXPECT_THROW(deferred.Solve(ConvexProgram(1)), PluginError);
  EXPECT_FALSE(deferred.made());
  EXPECT_EQ(deferred.Solve(ConvexProgram(1)).solver_message, "known");
  EXPECT_EQ(calls, 2);
}

TEST(OpenEngineEntry, NamesTheEngineItCannotOpen) {
  // An address in this test program: its engines folder has no such file.
  static int anchor = 0;
  try {
    OpenEngineEntry(&anchor, "libgig-no-such-engine.so", "entry");
    FAIL() << "opened a missing engine";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("/../engines/libgig-no-such-engine.so"));
  }
  EXPECT_EQ(EngineFolderFor("/usr/lib/gig/plugins/libgig-csdp.so"), "/usr/lib/gig/plugins/../engines");
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig
