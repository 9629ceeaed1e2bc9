// stackelberg with anticipation: reaction hands the leader the follower's
// reaction (gig/reaction.h) — and only that — and refuses, with a message
// naming the fix, a follower without a reaction or no follower at all.
#include <gtest/gtest.h>

#include "gig/attacker.h"
#include "gig/concept.h"
#include "nodes.h"
#include "gig/config.h"
#include "gig/error.h"
#include "gig/registry.h"
#include "gig/slot.h"

namespace gig {
namespace GIG_TEST_LOCAL {

struct Tag : Action {
  explicit Tag(int id) : id(id) {}
  Json ToJson() const override { return id; }
  int id;
};

struct Point : State {
  std::unique_ptr<State> Clone() const override { return std::make_unique<Point>(*this); }
  double DistanceTo(const State&) const override { return 0; }
};

// Actions are 1, 2; the reaction is 7.
struct Reactive : Attacker, ReactionFunction {
  FollowerProperties Properties() const override {
    FollowerProperties p = Attacker::Properties();
    p.reaction = true;
    return p;
  }
  std::vector<std::shared_ptr<const Action>> Actions(const State&) const override {
    return {std::make_shared<Tag>(1), std::make_shared<Tag>(2)};
  }
  AttackResponse BestResponse(const State&) const override { return {}; }
  std::shared_ptr<const Action> Reaction(const State&) const override {
    return std::make_shared<Tag>(7);
  }
};

struct Finite : Attacker {
  std::vector<std::shared_ptr<const Action>> Actions(const State&) const override { return {}; }
  AttackResponse BestResponse(const State&) const override { return {}; }
};

struct Recorder : Player {
  Response BestResponse(const State&, const std::vector<std::shared_ptr<const Action>>& a,
                        Solver&) override {
    seen.clear();
    for (const auto& x : a) seen.push_back(dynamic_cast<const Tag&>(*x).id);
    return {};
  }
  std::vector<int> seen;
};

struct NoSolver : ConicSolver {
  SolveResult Solve(const ConvexProgram&) override { return {}; }
};

std::shared_ptr<SubgameConcept> MakeStackelberg(const std::string& anticipation) {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  Document doc = LoadDocumentString(
      "a: {concept: stackelberg, anticipation: " + anticipation + "}", "<test>");
  SlotSection slot =
      ValidateSlot(*registry, kind::kConcept, doc.root["a"], "a", doc.source, "concept");
  return std::dynamic_pointer_cast<SubgameConcept>(
      CreateFromSlot<PluginObject>(*registry, kind::kConcept, slot, nullptr));
}

TEST(StackelbergReaction, LeaderIsHandedTheReactionOnly) {
  auto concept_ = MakeStackelberg("reaction");
  ASSERT_TRUE(concept_);
  Recorder leader;
  Reactive follower;
  NoSolver solver;
  const Response r = concept_->Respond(testing::Lead(leader, &follower), Point{}, solver);
  EXPECT_EQ(leader.seen, std::vector<int>{7});
  EXPECT_EQ(r.details["anticipated_actions"], 1);
}

TEST(StackelbergReaction, EnumerateStillEnumeratesAReactiveFollower) {
  auto concept_ = MakeStackelberg("enumerate");
  Recorder leader;
  Reactive follower;
  NoSolver solver;
  concept_->Respond(testing::Lead(leader, &follower), Point{}, solver);
  EXPECT_EQ(leader.seen, (std::vector<int>{1, 2}));
}

TEST(StackelbergReaction, FollowerWithoutReactionIsAnErrorNamingEnumerate) {
  auto concept_ = MakeStackelberg("reaction");
  Recorder leader;
  Finite follower;
  NoSolver solver;
  try {
    concept_->Respond(testing::Lead(leader, &follower), Point{}, solver);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("anticipation: enumerate"), std::string::npos);
  }
}

TEST(StackelbergReaction, NoFollowerIsAnError) {
  auto concept_ = MakeStackelberg("reaction");
  Recorder leader;
  NoSolver solver;
  EXPECT_THROW(concept_->Respond(testing::Lead(leader), Point{}, solver), Error);
}

}  // namespace
}  // namespace gig
