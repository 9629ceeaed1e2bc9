// The certificate of a recorded run: its config as run composed again, the
// state of its last step restored, certified (gig/certificate.h).
#include <memory>

#include "gig/certificate.h"
#include "gig/config.h"
#include "gig/error.h"

namespace gig {

Json CertifyRun(const Registry& registry, const Json& run, const std::string& name,
                const CertificateOptions& options) {
  if (!run.is_object() || !run.contains("config") || !run["config"].is_object())
    throw ConfigError("config", "expected the config as run (an object)", -1, name);
  if (!run.contains("steps") || !run["steps"].is_array() || run["steps"].empty())
    throw ConfigError("steps", "expected the recorded steps (a non-empty list)", -1, name);
  // JSON is YAML: the config as run reads back as the document it came from.
  const Document document = LoadDocumentString(run["config"].dump(), name + " (config)");
  Composition composition = Compose(registry, document);
  const auto* restore = dynamic_cast<const StateFromRecord*>(composition.game.get());
  if (!restore)
    throw ConfigError("model.game", "this game cannot restore a recorded state (gig::StateFromRecord)",
                      -1, name);
  // The game's own checks of the composition (e.g. a market's firms) run here.
  (void)composition.game->InitialState();
  const std::size_t last = run["steps"].size() - 1;
  const std::string path = "steps[" + std::to_string(last) + "]";
  std::unique_ptr<State> state;
  try {
    state = restore->RestoreState(run["steps"][last], path);
  } catch (const ConfigError& e) {
    throw ConfigError(e.path(), e.message(), -1, name);
  }
  Json c = Certify(composition, *state, options);
  c["step"] = run["steps"][last].value("step", Json(static_cast<long>(last)));
  return c;
}

}  // namespace gig
