// The stackelberg plugin hands the leader every action of the follower's
// action set (anticipation: enumerate), and nothing when there is no follower.
#include <gtest/gtest.h>

#include "gig/concept.h"
#include "gig/config.h"
#include "gig/registry.h"
#include "gig/slot.h"

namespace gig {
namespace {

struct Token : Action {
  explicit Token(int id) : id(id) {}
  Json ToJson() const override { return id; }
  int id;
};

struct Point : State {
  std::unique_ptr<State> Clone() const override { return std::make_unique<Point>(*this); }
  double DistanceTo(const State&) const override { return 0; }
};

struct ThreeActions : Attacker {
  std::vector<std::shared_ptr<const Action>> Actions(const State&) const override {
    return {std::make_shared<Token>(1), std::make_shared<Token>(2), std::make_shared<Token>(3)};
  }
  AttackResponse BestResponse(const State&) const override { return {}; }
};

struct Recorder : Player {
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>& a,
                        Solver&) override {
    seen.clear();
    for (const auto& x : a) seen.push_back(dynamic_cast<const Token&>(*x).id);
    return {};
  }
  std::vector<int> seen;
};

struct NoSolver : Solver {
  SolveResult Solve(const ConvexProgram&) override { return {}; }
};

std::shared_ptr<SubgameConcept> MakeStackelberg() {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  Document doc = LoadDocumentString("a: {concept: stackelberg}", "<test>");
  SlotSection slot =
      ValidateSlot(*registry, kind::kConcept, doc.root["a"], "a", doc.source, "concept");
  return std::dynamic_pointer_cast<SubgameConcept>(
      CreateFromSlot<PluginObject>(*registry, kind::kConcept, slot, nullptr));
}

TEST(Stackelberg, LeaderAnticipatesEveryActionOfTheFollower) {
  auto concept_ = MakeStackelberg();
  ASSERT_TRUE(concept_);
  Recorder leader;
  ThreeActions follower;
  NoSolver solver;
  Response r = concept_->Respond(leader, &follower, Point{}, solver);
  EXPECT_EQ(leader.seen, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(r.details["anticipated_actions"], 3);
}

TEST(Stackelberg, WithoutFollowerTheLeaderAnticipatesNothing) {
  auto concept_ = MakeStackelberg();
  Recorder leader;
  leader.seen = {99};
  NoSolver solver;
  concept_->Respond(leader, nullptr, Point{}, solver);
  EXPECT_TRUE(leader.seen.empty());
}

}  // namespace
}  // namespace gig
