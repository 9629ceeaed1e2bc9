// The finite-games plugin library: the finite game, its player and follower,
// its leader of a game of followers, and four concepts (fictitious play,
// all equilibria, Lemke–Howson, pure Nash equilibria by enumeration).
#include "all_equilibria.h"
#include "fictitious_play.h"
#include "finite_follower.h"
#include "gig/finite/finite_model_reader.h"
#include "finite_leader.h"
#include "finite_player.h"
#include "lemke_howson_concept.h"
#include "pure_nash_concept.h"

namespace {

std::unique_ptr<gig::PluginObject> CreateFiniteGame(const gig::CreateContext& ctx) {
  return std::make_unique<gig::finite::FiniteGame>(gig::finite::ReadFiniteModel(ctx.params));
}

gig::Manifest BuildManifest() {
  using namespace gig;
  Manifest m;
  m.library = "gig-finite-plugins";
  m.plugins.push_back(PluginSpec{"finite", kind::kGame, "1.0.0",
                                 "a normal-form game (payoff tables, generated or textbook); state: "
                                 "mixed strategies; value: NashConv",
                                 finite::FiniteModelSchema(), CreateFiniteGame});
  m.plugins.push_back(PluginSpec{"finite-player", kind::kPlayer, "1.0.0",
                                 "a player of a finite game: pure best response, or the strong "
                                 "Stackelberg commitment (one LP per follower reply) as a leader",
                                 finite::FinitePlayer::ParamSchema(), finite::FinitePlayer::Create});
  m.plugins.push_back(PluginSpec{"finite-leader", kind::kPlayer, "1.0.0",
                                 "a player of a finite game leading a game of followers: pure "
                                 "commitments enumerated, or its mixed one by one LP per pure "
                                 "profile of the followers",
                                 finite::FiniteLeader::ParamSchema(), finite::FiniteLeader::Create});
  m.plugins.push_back(PluginSpec{"finite-follower", kind::kFollower, "1.0.0",
                                 "a player of a finite game as the follower of another (pure "
                                 "replies, ties in the leader's favour)",
                                 finite::FiniteFollower::ParamSchema(),
                                 finite::FiniteFollower::Create});
  m.plugins.push_back(PluginSpec{"fictitious-play", kind::kConcept, "1.0.0",
                                 "fictitious play: every round each player best-responds to the "
                                 "others' empirical frequencies",
                                 finite::FictitiousPlay::ParamSchema(),
                                 finite::FictitiousPlay::Create});
  m.plugins.push_back(PluginSpec{"all-equilibria", kind::kConcept, "1.0.0",
                                 "every extreme Nash equilibrium of a two-player finite game, "
                                 "recorded in one step",
                                 finite::AllEquilibria::ParamSchema(),
                                 finite::AllEquilibria::Create});
  m.plugins.push_back(PluginSpec{"lemke-howson", kind::kConcept, "1.0.0",
                                 "equilibria of a two-player finite game by Lemke–Howson "
                                 "pivoting from each label, recorded in one step",
                                 finite::LemkeHowsonConcept::ParamSchema(),
                                 finite::LemkeHowsonConcept::Create});
  m.plugins.push_back(PluginSpec{"pure-nash", kind::kConcept, "1.0.0",
                                 "the pure Nash equilibria of a finite game node by enumeration, "
                                 "one selected (optimistic or pessimistic for a player), in one step",
                                 finite::PureNashConcept::ParamSchema(),
                                 finite::PureNashConcept::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
