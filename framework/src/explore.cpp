#include "gig/explore.h"

#include <cmath>
#include <filesystem>

#include "gig/engine.h"
#include "gig/error.h"
#include "gig/exploration.h"
#include "gig/output_folder.h"

namespace gig {

namespace {

constexpr int kMaxStarts = 100000;

void CheckOptions(const ExploreOptions& o) {
  if (o.starts < 0 || o.starts > kMaxStarts)
    throw ConfigError("--starts", "expected 0 to " + std::to_string(kMaxStarts) + ", got " +
                                      std::to_string(o.starts));
  const auto non_negative = [](const char* key, double v) {
    if (!(std::isfinite(v) && v >= 0))
      throw ConfigError(key, "expected a finite number ≥ 0, got " + std::to_string(v));
  };
  non_negative("--scale", o.scale);
  non_negative("--distance-tolerance", o.distance_tolerance);
  non_negative("--value-tolerance", o.value_tolerance);
}

std::string StartName(int start) {
  std::string s = std::to_string(start);
  return std::string(s.size() < 4 ? 4 - s.size() : 0, '0') + s;
}

double NumberOr(const Json& j, const std::string& key, double fallback) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

struct Cluster {
  int representative = 0;  // the index of its first start
  Json final_step;
  double value = 0;
  std::vector<int> members;
  double spread = 0;  // the largest member's distance from the representative
};

}  // namespace

ExploreReport RunExplore(const Registry& registry, const Document& document,
                         const ExploreOptions& options) {
  CheckOptions(options);
  const std::string& file = document.source.file;
  const Composition composition = Compose(registry, document);
  const auto* exploration = dynamic_cast<const Exploration*>(composition.game.get());
  if (!exploration)
    throw ConfigError("model.game",
                      "the game '" + composition.config["model"].value("game", std::string()) +
                          "' cannot perturb its start or compare states (it declares no Exploration)",
                      -1, file);
  const Json& config = composition.config;
  const SourceInfo source{(file.empty() ? std::string("<config>") : file) + " (perturbed start)"};
  // Every start is made before anything runs, so that a scale too large
  // for the start fails at once.
  std::vector<Document> starts;
  starts.push_back(Document(FromJson(config), source));
  for (int k = 1; k <= options.starts; ++k) {
    Json perturbed = config;
    try {
      perturbed["model"] = exploration->PerturbedModel(config["model"], options.seed + k, options.scale);
    } catch (const ConfigError& e) {
      throw ConfigError("--" + e.path(), "start " + std::to_string(k) + ": " + e.message(), -1, file);
    }
    starts.push_back(Document(FromJson(perturbed), source));
  }
  if (!options.output_dir.empty()) MakeOutputFolder(options.output_dir);

  ExploreReport report;
  Json& result = report.result;
  result["format"] = "gig-explore";
  result["format_version"] = kExploreFormatVersion;
  result["config_file"] = file;
  result["options"] = {{"starts", options.starts},
                       {"seed", options.seed},
                       {"scale", options.scale},
                       {"distance_tolerance", options.distance_tolerance},
                       {"value_tolerance", options.value_tolerance}};
  result["symmetries"] = exploration->Symmetries();
  result["starts"] = Json::array();
  std::string value_name = "value";
  std::vector<Cluster> clusters;
  for (size_t k = 0; k < starts.size(); ++k) {
    const int start = static_cast<int>(k);
    if (options.on_start) options.on_start(start, static_cast<int>(starts.size()));
    RunOptions run = options.run;
    if (!options.output_dir.empty())
      run.output_dir = (std::filesystem::path(options.output_dir) / "starts" / StartName(start)).string();
    const RunReport ran = RunDocument(registry, starts[k], run);
    value_name = ran.result.value("value_name", value_name);
    const Json& summary = ran.result["summary"];
    Json entry = {{"start", start},
                  {"seed", start == 0 ? Json(nullptr) : Json(options.seed + k)},
                  {"status", ran.result.value("status", std::string())},
                  {"converged", summary.value("converged", false)},
                  {"value", summary.contains(value_name) ? summary[value_name] : Json(nullptr)},
                  {"value_under_attack", summary.value("follower_value", Json(nullptr))},
                  {"steps", summary.value("steps", 0)}};
    if (!run.output_dir.empty()) entry["run"] = "starts/" + StartName(start) + "/run.json";
    if (ran.outcome.solver_failures > 0) report.complete = false;
    if (ran.stopped_by != 0 || ran.result["steps"].empty()) {
      entry["cluster"] = nullptr;
      result["starts"].push_back(entry);
      if (ran.stopped_by != 0) {
        report.stopped_by = ran.stopped_by;
        report.complete = false;
        break;
      }
      continue;
    }
    const Json& final_step = ran.result["steps"].back();
    const double value = NumberOr(summary, value_name, std::nan(""));
    int joined = -1;
    double distance = 0;
    for (size_t c = 0; c < clusters.size() && joined < 0; ++c) {
      distance = exploration->DistanceModuloSymmetry(clusters[c].final_step, final_step);
      if (distance <= options.distance_tolerance &&
          std::abs(clusters[c].value - value) <= options.value_tolerance)
        joined = static_cast<int>(c);
    }
    if (joined < 0) {
      clusters.push_back({start, final_step, value, {}, 0});
      joined = static_cast<int>(clusters.size()) - 1;
      distance = 0;
    }
    clusters[joined].members.push_back(start);
    clusters[joined].spread = std::max(clusters[joined].spread, distance);
    entry["cluster"] = joined;
    entry["distance_to_representative"] = distance;
    result["starts"].push_back(entry);
  }
  result["value_name"] = value_name;

  const Json& runs = result["starts"];
  result["equilibria"] = Json::array();
  for (size_t c = 0; c < clusters.size(); ++c) {
    const Cluster& cl = clusters[c];
    const Json& rep = runs[static_cast<size_t>(cl.representative)];
    int converged = 0;
    for (int m : cl.members) converged += runs[static_cast<size_t>(m)]["converged"].get<bool>() ? 1 : 0;
    Json e = {{"id", c},
              {"basin", cl.members.size()},
              {"share", static_cast<double>(cl.members.size()) / static_cast<double>(runs.size())},
              {"converged", converged},
              {"value", rep["value"]},
              {"value_under_attack", rep["value_under_attack"]},
              {"representative", cl.representative},
              {"members", cl.members},
              {"spread", cl.spread}};
    if (rep.contains("run")) e["run"] = rep["run"];
    result["equilibria"].push_back(e);
  }
  result["complete"] = report.complete;
  if (report.stopped_by != 0) result["stopped_by"] = report.stopped_by;
  if (!options.output_dir.empty())
    WriteFileAtomically((std::filesystem::path(options.output_dir) / "explore.json").string(),
                        result.dump(2) + "\n");
  return report;
}

}  // namespace gig
