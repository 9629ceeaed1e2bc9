// The built-in plugins against the conformance kits (gig/testing/*.h), the
// same checks an out-of-tree plugin runs. A new plugin adds one line here.
// The MAS kits (mas_gtest.h) for the MAS game; the family-neutral ones
// (gtest.h: followers, players, concepts on a fixture) for every family.
#include "gig/testing/finite_fixture.h"
#include "gig/testing/markets_fixture.h"
#include "gig/testing/mas_gtest.h"

GIG_ATTACKER_CONFORMANCE(JammingExactBudget1, "jamming-exact", "{budget: 1}")
GIG_ATTACKER_CONFORMANCE(JammingExactBudget2, "jamming-exact", "{budget: 2}")
GIG_PLAYER_CONFORMANCE(MasOperatorPaper, "mas-operator", "{controls: [ugv]}")
GIG_PLAYER_CONFORMANCE(MasOperatorLinearized, "mas-operator",
                       "{controls: [uav, ugv.1], formulation: linearized, max_move: 0.3}")
// Anticipating random failures: its reaction, a weighted scenario set (Monte
// Carlo here, at most 30 patterns), by the sample-average program.
GIG_PLAYER_CONFORMANCE(MasOperatorAnticipatingRandomFailures, "mas-operator",
                       "{controls: [ugv], formulation: linearized}",
                       {.attacker = "random-failures",
                        .attacker_params = "{p: 0.2, targets: cross-layer, exact_up_to: 0, samples: 30}"})
GIG_SOLVER_CONFORMANCE(Csdp, "csdp", "{}")
GIG_ATTACKER_CONFORMANCE(JammingExactCrossLayer, "jamming-exact",
                         "{budget: 2, targets: cross-layer}", {.greedy_over_actions = true})
GIG_CONCEPT_CONFORMANCE(Stackelberg, "stackelberg", "{}")
GIG_CONCEPT_CONFORMANCE(NashSequential, "nash", "{schedule: {max_steps: 4}}")
GIG_CONCEPT_CONFORMANCE(NashSimultaneous, "nash", "{schedule: {order: simultaneous, max_steps: 4}}")
GIG_ATTACKER_CONFORMANCE(JammingExactEnumerate, "jamming-exact", "{budget: 2, search: enumerate}")
// The greedy attackers rank links by the Fiedler vector: heuristics, so no
// comparison with the λ₂-greedy cut.
GIG_ATTACKER_CONFORMANCE(JammingGreedy, "jamming-greedy", "{budget: 2}",
                         {.claims_best_response = false})
GIG_ATTACKER_CONFORMANCE(JammingGreedyIterative, "jamming-greedy-iterative", "{budget: 2}",
                         {.claims_best_response = false})
// The robot attackers declare robots valued by the remaining network: the
// kit checks their robots (alive, not protected) and their values by that
// rule, and compares the exact one with greedy over robots.
GIG_ATTACKER_CONFORMANCE(NodeExactBudget1, "node-exact", "{budget: 1}")
GIG_ATTACKER_CONFORMANCE(NodeExactBudget2, "node-exact", "{budget: 2}")
GIG_ATTACKER_CONFORMANCE(NodeExactProtected, "node-exact", "{budget: 2, protected_robots: [uav.1, ugv.2]}")
GIG_ATTACKER_CONFORMANCE(NodeExactEnumerate, "node-exact", "{budget: 2, search: enumerate}")
GIG_ATTACKER_CONFORMANCE(NodeGreedy, "node-greedy", "{budget: 2}", {.claims_best_response = false})
// Links and robots under one cost budget: with every item costing 1, at most
// 2 of them (its budget is a cost, not a count, so the kit takes this rule).
GIG_ATTACKER_CONFORMANCE(MixedExact, "mixed-exact", "{budget: 2.0}",
                         {.action_rule = [](const gig::mas::Model&, const gig::mas::MasState&,
                                            const gig::mas::NetworkAttack& a) -> std::string {
                           const std::size_t items = a.links().size() + a.robots().size();
                           return items <= 2 ? "" : "it takes " + std::to_string(items) +
                                                        " items of cost 1, the budget is 2";
                         }})
GIG_SOLVER_CONFORMANCE(Sdpa, "sdpa", "{}")
GIG_SOLVER_CONFORMANCE(Auto, "auto", "{}")
// Every block restricted (the kit's programs are small), with and without a
// remembered start.
GIG_SOLVER_CONFORMANCE(Subspace, "subspace", "{min_block: 2}")
GIG_SOLVER_CONFORMANCE(SubspaceFresh, "subspace", "{min_block: 2, remember: false, inner: {plugin: csdp}}")

// The family-neutral follower kit, on each family's fixture.
GIG_FOLLOWER_CONFORMANCE(JammingExactOnMas, ::gig::testing::MasFixture(), "jamming-exact",
                         "{budget: 2}")
GIG_FOLLOWER_CONFORMANCE(JammingGreedyOnMas, ::gig::testing::MasFixture(), "jamming-greedy",
                         "{budget: 1}")
GIG_FOLLOWER_CONFORMANCE(MarketFollower, ::gig::testing::MarketsFixture(), "market-follower",
                         "{firm: F2}")
// A zero-sum game's follower declares the zero-sum property: the kit then
// checks that its reply is the leader's worst one.
GIG_FOLLOWER_CONFORMANCE(FiniteFollower, ::gig::testing::FiniteFixture(), "finite-follower",
                         "{player: col}")
GIG_FOLLOWER_CONFORMANCE(FiniteFollowerZeroSum, ::gig::testing::FiniteFixture("zero-sum"),
                         "finite-follower", "{player: col}")

// The family-neutral player kit, on the markets and finite families.
GIG_PLAYER_CONFORMANCE_ON(MarketFirm, ::gig::testing::MarketsFixture(), "market-firm", "{firm: F1}")
GIG_PLAYER_CONFORMANCE_ON(MarketFirmLeader, ::gig::testing::MarketsFixture(), "market-firm",
                          "{firm: F1}", {.follower = "market-follower",
                                         .follower_params = "{firm: F2}"})
GIG_PLAYER_CONFORMANCE_ON(MarketRegulator, ::gig::testing::MarketsFixture(), "market-regulator",
                          "{tax: {min: -5, max: 5}}")
GIG_PLAYER_CONFORMANCE_ON(FinitePlayer, ::gig::testing::FiniteFixture(), "finite-player",
                          "{player: row}")
GIG_PLAYER_CONFORMANCE_ON(FinitePlayerLeader, ::gig::testing::FiniteFixture(), "finite-player",
                          "{player: row}", {.follower = "finite-follower",
                                            .follower_params = "{player: col}"})

// The family-neutral concept kit, on the markets and finite families.
GIG_CONCEPT_CONFORMANCE_ON(NashOnMarkets, ::gig::testing::MarketsFixture(), "nash",
                           "{schedule: {max_steps: 4}}",
                           {.players = {{.name = "F1", .plugin = "market-firm", .params = "{firm: F1}"},
                                        {.name = "F2", .plugin = "market-firm", .params = "{firm: F2}",
                                         .period = 2},
                                        {.name = "F3", .plugin = "market-firm", .params = "{firm: F3}"}}})
GIG_CONCEPT_CONFORMANCE_ON(StackelbergOnMarkets, ::gig::testing::MarketsFixture(), "stackelberg",
                           "{anticipation: reaction}",
                           {.players = {{.name = "F1", .plugin = "market-firm", .params = "{firm: F1}",
                                         .follower = "market-follower",
                                         .follower_params = "{firm: F2}"}},
                            .without_follower = false})
GIG_CONCEPT_CONFORMANCE_ON(FictitiousPlay, ::gig::testing::FiniteFixture(), "fictitious-play",
                           "{schedule: {max_steps: 6}}",
                           {.players = {{.name = "row", .plugin = "finite-player", .params = "{player: row}"},
                                        {.name = "col", .plugin = "finite-player", .params = "{player: col}"}}})
GIG_CONCEPT_CONFORMANCE_ON(NashOnFinite, ::gig::testing::FiniteFixture(), "nash",
                           "{schedule: {order: simultaneous, max_steps: 4}}",
                           {.players = {{.name = "row", .plugin = "finite-player", .params = "{player: row}"},
                                        {.name = "col", .plugin = "finite-player", .params = "{player: col}"}}})
