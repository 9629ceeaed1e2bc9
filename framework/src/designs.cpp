#include "gig/designs.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "gig/engine.h"
#include "gig/error.h"
#include "gig/output_folder.h"
#include "gig/team_composition.h"

namespace gig {

namespace {

// The variant's document: the config as run with `edit` applied. Its source
// names the variant, since an error in it has no line of the user's file.
Document VariantDocument(const Json& config, const std::string& file, const std::string& name) {
  SourceInfo source{(file.empty() ? std::string("<config>") : file) + " (" + name + " variant)"};
  return Document(FromJson(config), source);
}

// The follower the designs are assessed by, from the config as run.
Json AssessedFollower(const Json& config, const std::string& file) {
  if (config.contains("assess") && config["assess"].is_object()) return config["assess"];
  for (const Json& player : config["game"]["players"])
    if (player["anticipates"].is_object()) return player["anticipates"]["follower"];
  throw ConfigError("assess",
                    "gig designs compares the designs under one exact follower: give `assess`, "
                    "or let a player anticipate one",
                    -1, file);
}

double TenDigits(const Json& summary, const std::string& key) {
  const auto it = summary.find(key);
  return it != summary.end() && it->is_number() ? it->get<double>()
                                                : std::numeric_limits<double>::quiet_NaN();
}

// A measure, or null with the reason when it is undefined.
void Put(Json& measures, const std::string& key, double value, const std::string& undefined_why) {
  if (std::isfinite(value) && undefined_why.empty()) {
    measures[key] = value;
  } else {
    measures[key] = nullptr;
    measures[key + "_undefined"] = undefined_why.empty() ? "a variant has no value" : undefined_why;
  }
}

}  // namespace

DesignDocuments MakeDesignDocuments(const Registry& registry, const Document& document) {
  const std::string& file = document.source.file;
  const Composition composition = Compose(registry, document);
  Json config = composition.config;

  DesignDocuments out;
  out.assess = AssessedFollower(config, file);
  config["assess"] = out.assess;
  // Checked before anything runs: a heuristic assessor would make the
  // comparison meaningless.
  {
    const Composition assessed = Compose(registry, VariantDocument(config, file, "secure"));
    if (!assessed.assessor || !assessed.assessor->Properties().exact)
      throw ConfigError("assess",
                        "the follower '" + out.assess.value("plugin", std::string()) +
                            "' is a heuristic; gig designs assesses every design by an exact "
                            "follower (give one under `assess`)",
                        -1, file);
  }

  out.variants.push_back({"secure", VariantDocument(config, file, "secure")});

  Json naive = config;
  for (Json& player : naive["game"]["players"]) player["anticipates"] = "none";
  out.variants.push_back({"naive", VariantDocument(naive, file, "naive")});

  const auto* team = dynamic_cast<const TeamComposition*>(composition.game.get());
  if (!team) {
    out.team_unavailable = "the game '" + config["model"].value("game", std::string()) +
                           "' cannot merge its players into one (it declares no TeamComposition)";
    return out;
  }
  std::vector<Json> players(config["game"]["players"].begin(), config["game"]["players"].end());
  Json team_config = config;
  try {
    team_config["game"]["players"] = Json::array({team->TeamPlayer(players)});
  } catch (const ConfigError& e) {
    throw ConfigError(e.path(), "no team variant: " + e.message(), -1, file);
  }
  out.variants.push_back({"team", VariantDocument(team_config, file, "team")});
  return out;
}

DesignsReport RunDesigns(const Registry& registry, const Document& document,
                         const DesignsOptions& options) {
  const DesignDocuments designs = MakeDesignDocuments(registry, document);
  if (!options.output_dir.empty()) MakeOutputFolder(options.output_dir);

  DesignsReport report;
  Json& result = report.result;
  result["format"] = "gig-designs";
  result["format_version"] = kDesignsFormatVersion;
  result["config_file"] = document.source.file;
  result["assess"] = designs.assess;
  result["variants"] = Json::object();
  std::string value_name;
  for (const DesignVariant& variant : designs.variants) {
    if (options.on_variant) options.on_variant(variant.name);
    RunOptions run = options.run;
    run.output_dir = options.output_dir.empty()
                         ? ""
                         : (std::filesystem::path(options.output_dir) / variant.name).string();
    const RunReport ran = RunDocument(registry, variant.document, run);
    const Json& summary = ran.result["summary"];
    value_name = ran.result.value("value_name", std::string("value"));
    Json entry;
    entry["status"] = ran.result.value("status", std::string());
    entry["value"] = summary.contains(value_name) ? summary[value_name] : Json(nullptr);
    entry["value_under_attack"] = summary.value("follower_value", Json(nullptr));
    entry["follower_action"] = summary.value("follower_action", Json(nullptr));
    entry["steps"] = summary.value("steps", 0);
    entry["solves"] = summary.value("solves", 0);
    entry["solver_failures"] = summary.value("solver_failures", 0);
    entry["wall_seconds"] = summary.value("wall_seconds", 0.0);
    entry["players"] = Json::array();
    for (const Json& p : ran.result["config"]["game"]["players"]) entry["players"].push_back(p["name"]);
    if (!run.output_dir.empty()) entry["run"] = variant.name + "/run.json";
    result["variants"][variant.name] = entry;
    if (ran.outcome.solver_failures > 0) report.complete = false;
    if (ran.stopped_by != 0) {
      report.stopped_by = ran.stopped_by;
      report.complete = false;
      break;
    }
  }
  result["value_name"] = value_name;
  if (!designs.team_unavailable.empty()) result["team_unavailable"] = designs.team_unavailable;

  const Json& variants = result["variants"];
  auto get = [&](const char* variant, const char* key) {
    return variants.contains(variant) ? TenDigits(variants[variant], key)
                                      : std::numeric_limits<double>::quiet_NaN();
  };
  Json measures = Json::object();
  const double secure_attacked = get("secure", "value_under_attack");
  const double team_attacked = get("team", "value_under_attack");
  std::string anarchy_why;
  if (!variants.contains("team"))
    anarchy_why = designs.team_unavailable.empty() ? "the team variant did not run"
                                                   : designs.team_unavailable;
  else if (!(secure_attacked > 0))
    anarchy_why = "the secure design's value under attack is not positive";
  Put(measures, "price_of_anarchy", team_attacked / secure_attacked, anarchy_why);
  Put(measures, "price_of_security", get("naive", "value") - get("secure", "value"), "");
  Put(measures, "value_of_security",
      secure_attacked - get("naive", "value_under_attack"), "");
  result["measures"] = measures;
  result["complete"] = report.complete;
  if (report.stopped_by != 0) result["stopped_by"] = report.stopped_by;

  if (!options.output_dir.empty())
    WriteFileAtomically((std::filesystem::path(options.output_dir) / "designs.json").string(),
                        result.dump(2) + "\n");
  return report;
}

}  // namespace gig
