// The MAS connectivity plugin library: the game, its weight functions, its
// operator player and its network designer.
#include "designer_player.h"
#include "exponential_decay.h"
#include "gig/mas/mas_game.h"
#include "operator_player.h"

namespace {

gig::Manifest BuildManifest() {
  using namespace gig;
  Manifest m;
  m.library = "gig-mas-connectivity";

  Schema weight;
  weight.Double("delta", "δ: weight at squared distance c₂ (0 < δ ≤ 1; 1 gives constant weights)").Default(0.1).Min(0.0, true).Max(1.0);
  weight.Double("c1", "c₁: squared distance of weight 1").Default(2.0);
  weight.Double("c2", "c₂: squared distance of weight δ (c₂ > c₁)").Default(6.0);
  weight.Bool("cap_below_c1", "cap the weight at 1 for squared distances below c₁").Default(false);
  weight.Bool("cutoff_beyond_c2", "weight 0 for squared distances beyond c₂").Default(false);
  weight.Enum("of", {"squared-distance", "distance"},
              "the argument d of f: the squared distance (the paper's reading) or the "
              "distance (a variant; c₁, c₂ are then distances)")
      .Default("squared-distance");
  m.plugins.push_back(PluginSpec{
      "exponential-decay", mas::kWeightKind, "1.0.0",
      "the paper's f(d) = δ^((c₁−d)/(c₁−c₂)) of squared distance d", weight,
      [](const CreateContext& ctx) -> std::unique_ptr<PluginObject> {
        const double c1 = ctx.params.GetDouble("c1"), c2 = ctx.params.GetDouble("c2");
        if (!(c2 > c1)) throw ctx.params.Error("c2", "expected c2 > c1 (" + std::to_string(c1) + ")");
        return std::make_unique<mas::ExponentialDecay>(ctx.params.GetDouble("delta"), c1, c2,
                                                       ctx.params.GetBool("cap_below_c1"),
                                                       ctx.params.GetBool("cutoff_beyond_c2"),
                                                       ctx.params.GetString("of") == "distance");
      }});

  m.plugins.push_back(PluginSpec{"mas-connectivity", kind::kGame, "1.0.0",
                                 "multi-layer mobile robot networks maximising algebraic connectivity λ₂",
                                 mas::MasGameSchema(), mas::CreateMasGame});

  m.plugins.push_back(PluginSpec{"mas-operator", kind::kPlayer, "1.0.0",
                                 "layer operator: robust best response by the SDP Q̄ᵧᵏ (paper eq. ap2)",
                                 mas::OperatorPlayer::ParamSchema(), mas::OperatorPlayer::Create});
  m.plugins.push_back(PluginSpec{"mas-designer", kind::kPlayer, "1.0.0",
                                 "network designer: which k links to protect, leading the operators' game",
                                 mas::DesignerPlayer::ParamSchema(), mas::DesignerPlayer::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
