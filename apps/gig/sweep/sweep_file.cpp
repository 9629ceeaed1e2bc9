#include "sweep_file.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "gig/config.h"
#include "sweep_pairing.h"
#include "comma_list.h"

namespace gig::sweep {

namespace {

// labels: {axis name: ["text", ...]}: one non-empty, distinct label per value.
template <typename Error>
void ReadLabels(const YAML::Node& labels, const std::vector<std::string>& names, std::vector<Axis>& axes,
                const Error& error) {
  if (!labels.IsDefined() || labels.IsNull()) return;
  if (!labels.IsMap()) throw error("labels", labels, "expected a map of axis names to lists of labels (axis: [\"a\", \"b\"])");
  for (const auto& kv : labels) {
    const std::string name = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const std::string where = "labels." + name;
    auto axis = std::find_if(axes.begin(), axes.end(), [&](const Axis& a) { return a.name == name; });
    if (axis == axes.end())
      throw error(where, kv.first, "'" + name + "' is not an axis; the axes are " + (names.empty() ? "none" : CommaList(names)));
    if (!axis->labels.empty()) throw error(where, kv.first, "the axis is given twice");
    const std::string count = std::to_string(axis->values.size());
    if (!kv.second.IsSequence() || kv.second.size() != axis->values.size())
      throw error(where, kv.second.IsDefined() ? kv.second : kv.first,
                  "expected a list of " + count + " labels, one per value of " + axis->where + ", got " +
                      (kv.second.IsSequence() ? std::to_string(kv.second.size()) + " labels" : std::string("no list")));
    std::set<std::string> seen;
    for (std::size_t i = 0; i < kv.second.size(); ++i) {
      const YAML::Node item = kv.second[i];
      const std::string at = where + "[" + std::to_string(i) + "]";
      if (!item.IsScalar() || item.Scalar().find_first_not_of(" \t") == std::string::npos)
        throw error(at, item, "expected a non-empty label (text), got " + std::string(item.IsScalar() ? "an empty one" : "a list or map"));
      if (!seen.insert(item.Scalar()).second) throw error(at, item, "the label '" + item.Scalar() + "' is given twice");
      axis->labels.push_back(item.Scalar());
    }
  }
}

}  // namespace

const std::vector<std::string>& RowMetrics() {
  static const std::vector<std::string> kMetrics{"value",  "follower_value",  "steps",  "solves",
                                                 "solver_failures", "wall_seconds", "epsilon"};
  return kMetrics;
}

Schema SweepSchema() {
  Schema s;
  s.String("config", "the base config file, relative to the sweep file's folder (or `generator`)");
  s.Any("generator", "a generator plugin section {plugin: NAME, ...} whose seeded documents are the points");
  s.Any("set", "grids over config paths: `key.path: [value, ...]`, each value applied as `--set key.path=value`; "
               "`generator.KEY: [value, ...]` replaces a key of the generator section");
  s.Any("labels", "a label per value of an axis: `axis.name: [\"text\", ...]`, one per value in its order");
  auto seeds = std::make_shared<Schema>();
  seeds->Int("from", "the first seed").Required().Min(0);
  seeds->Int("to", "the last seed (inclusive)").Required().Min(0);
  seeds->String("path", "the config path that takes the seed (with `config`); the generator's seed otherwise")
      .Default(std::string());
  s.Object("seeds", seeds, "a range of seeds, one axis named `seed`");
  s.Enum("combine", {"product", "zip"}, "how the axes combine: every combination, or the i-th values together")
      .Default(std::string("product"));
  s.Int("repeat", "runs of every combination (an axis named `repeat`, 0 .. repeat-1)").Default(1).Min(1).Max(10000);
  s.ListOfScalars("group_by", ParamType::kString, "axes the statistics are grouped by (default: the `set` axes)");
  s.ListOfScalars("metrics", ParamType::kString, "the metrics aggregated (default: value, follower_value, steps, wall_seconds)");
  s.String("pair_by", "the axis whose equal values make a pair (e.g. seed); with `compare`");
  s.Any("compare", "paired comparisons: [[a, b], ...] or {axis: NAME, pairs: [[a, b], ...], resamples, seed}");
  return s;
}

SweepFile LoadSweepFile(const std::string& path) {
  const Document doc = LoadDocumentFile(path);
  const SourceInfo source{path};
  auto error = [&](const std::string& key, const YAML::Node& at, const std::string& message) {
    return ConfigError(key, message, at.IsDefined() ? LineOf(at) : -1, path);
  };
  const YAML::Node node = Validate(doc.root, SweepSchema(), "", source);
  SweepFile sweep;
  sweep.file = path;
  sweep.as_run = ToJson(node);

  const YAML::Node config = doc.root["config"], generator = doc.root["generator"];
  const bool has_config = config.IsDefined() && !config.IsNull();
  const bool has_generator = generator.IsDefined() && !generator.IsNull();
  if (has_config == has_generator)
    throw error(has_config ? "generator" : "", has_config ? generator : doc.root,
                has_config ? "give either `config` or `generator`, not both"
                           : "missing the points' source: `config: FILE` (a base config) or `generator: {plugin: NAME, ...}`");
  if (has_config) {
    const std::string file = node["config"].as<std::string>();
    if (file.empty()) throw error("config", config, "expected a config file name, got an empty one");
    const std::filesystem::path p(file);
    sweep.config = p.is_absolute() ? file : (std::filesystem::path(path).parent_path() / p).lexically_normal().string();
  } else {
    if (!generator.IsMap() || !generator["plugin"].IsDefined() || !generator["plugin"].IsScalar())
      throw error("generator", generator, "expected a generator section {plugin: NAME, ...}");
    sweep.generator = generator;
    sweep.generator_line = LineOf(generator);
  }

  // set: key.path -> non-empty list of values.
  const YAML::Node set = doc.root["set"];
  std::set<std::string> paths;
  if (set.IsDefined() && !set.IsNull()) {
    if (!set.IsMap()) throw error("set", set, "expected a map of config paths to lists of values (key.path: [a, b])");
    for (const auto& kv : set) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
      const std::string where = "set." + key;
      if (key.empty()) throw error("set", kv.first, "expected a config path (key.path) as the key");
      if (!paths.insert(key).second) throw error(where, kv.first, "the path is given twice");
      if (!kv.second.IsSequence())
        throw error(where, kv.second.IsDefined() ? kv.second : kv.first,
                    "expected a list of values [a, b, ...] (a grid), got " +
                        std::string(kv.second.IsNull() ? "nothing" : kv.second.IsMap() ? "a map" : "a single value") +
                        (kv.second.IsScalar() ? " (write [" + kv.second.Scalar() + "] for one value)" : ""));
      if (kv.second.size() == 0) throw error(where, kv.second, "an empty grid: expected at least one value");
      Axis axis;
      axis.kind = Axis::Kind::kSet;
      axis.name = axis.path = key;
      axis.where = where;
      axis.line = LineOf(kv.first);
      const std::string kGeneratorPrefix = "generator.";
      if (key.compare(0, kGeneratorPrefix.size(), kGeneratorPrefix) == 0) {
        // A generator parameter: no config path; PointMaker checks the key
        // against the generator's schema and makes a generator per value.
        if (!has_generator)
          throw error(where, kv.first,
                      "a `generator.*` axis varies the sweep file's `generator:` section, and this sweep has none "
                      "(its points start from `config:`; give the config's own key path instead)");
        const std::string gkey = key.substr(kGeneratorPrefix.size());
        if (gkey.empty() || gkey.find_first_of(".[") != std::string::npos)
          throw error(where, kv.first, "expected `generator.KEY`, one top-level key of the generator section, got '" + key + "'");
        if (gkey == "plugin") throw error(where, kv.first, "the generator's plugin cannot be an axis (one generator per sweep)");
        axis.path.clear();
        axis.generator_key = gkey;
      }
      for (const auto& v : kv.second) {
        axis.values.push_back(v);
        axis.lines.push_back(LineOf(v));
      }
      sweep.axes.push_back(std::move(axis));
    }
  }

  // seeds: one axis named seed.
  const YAML::Node seeds = doc.root["seeds"];
  if (seeds.IsDefined() && !seeds.IsNull()) {
    const int from = node["seeds"]["from"].as<int>(), to = node["seeds"]["to"].as<int>();
    const std::string seed_path = node["seeds"]["path"].as<std::string>();
    if (to < from) throw error("seeds.to", seeds["to"], "expected a seed ≥ seeds.from (" + std::to_string(from) + "), got " + std::to_string(to));
    if (static_cast<std::size_t>(to - from) + 1 > kMaxPoints)
      throw error("seeds", seeds, "more than " + std::to_string(kMaxPoints) + " seeds");
    if (has_generator && !seed_path.empty())
      throw error("seeds.path", seeds["path"], "a generator takes the seed itself; give no path");
    if (has_config && seed_path.empty())
      throw error("seeds", seeds, "missing required key 'path': the config path that takes the seed (e.g. model.generate.seed)");
    if (paths.count(seed_path)) throw error("seeds.path", seeds["path"], "'" + seed_path + "' is also a `set` axis");
    Axis axis;
    axis.kind = Axis::Kind::kSeed;
    axis.name = "seed";
    axis.path = seed_path;
    axis.where = "seeds";
    axis.line = LineOf(seeds);
    for (int s = from; s <= to; ++s) {
      axis.values.push_back(YAML::Node(s));
      axis.lines.push_back(axis.line);
    }
    sweep.axes.push_back(std::move(axis));
  } else if (has_generator) {
    throw error("seeds", doc.root, "missing required key 'seeds': a generator needs seeds ({from: 1, to: 20})");
  }

  sweep.zip = node["combine"].as<std::string>() == "zip";
  sweep.repeat = node["repeat"].as<int>();
  // The number of points, before anything is expanded.
  std::size_t count = 1;
  for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
    const Axis& axis = sweep.axes[a];
    if (sweep.zip) {
      if (a > 0 && axis.values.size() != sweep.axes[0].values.size())
        throw error(axis.where, doc.root[axis.kind == Axis::Kind::kSeed ? "seeds" : "set"],
                    "combine: zip needs axes of one length: " + sweep.axes[0].where + " has " +
                        std::to_string(sweep.axes[0].values.size()) + " values, this one " +
                        std::to_string(axis.values.size()));
      count = axis.values.size();
    } else {
      count *= axis.values.size();
      if (count > kMaxPoints)
        throw error(axis.where, doc.root, "the grid has more than " + std::to_string(kMaxPoints) + " points");
    }
  }
  if (count * static_cast<std::size_t>(sweep.repeat) > kMaxPoints)
    throw error("repeat", doc.root["repeat"], "the sweep has more than " + std::to_string(kMaxPoints) + " points");
  if (sweep.repeat > 1) {
    Axis axis;
    axis.kind = Axis::Kind::kRepeat;
    axis.name = "repeat";
    axis.where = "repeat";
    axis.line = LineOf(doc.root["repeat"]);
    for (int r = 0; r < sweep.repeat; ++r) {
      axis.values.push_back(YAML::Node(r));
      axis.lines.push_back(axis.line);
    }
    sweep.axes.push_back(std::move(axis));
  }

  std::vector<std::string> names;
  for (const auto& a : sweep.axes) names.push_back(a.name);
  ReadLabels(doc.root["labels"], names, sweep.axes, error);
  if (doc.root["group_by"].IsDefined() && !doc.root["group_by"].IsNull()) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < doc.root["group_by"].size(); ++i) {
      const YAML::Node item = doc.root["group_by"][i];
      const std::string name = item.Scalar();
      const std::string where = "group_by[" + std::to_string(i) + "]";
      if (std::find(names.begin(), names.end(), name) == names.end())
        throw error(where, item, "'" + name + "' is not an axis; the axes are " + (names.empty() ? "none" : CommaList(names)));
      if (!seen.insert(name).second) throw error(where, item, "'" + name + "' is given twice");
      sweep.group_by.push_back(name);
    }
  } else {
    for (const auto& a : sweep.axes)
      if (a.kind == Axis::Kind::kSet) sweep.group_by.push_back(a.name);
  }
  if (doc.root["metrics"].IsDefined() && !doc.root["metrics"].IsNull()) {
    for (std::size_t i = 0; i < doc.root["metrics"].size(); ++i) {
      const YAML::Node item = doc.root["metrics"][i];
      const std::string name = item.Scalar();
      const auto& known = RowMetrics();
      if (std::find(known.begin(), known.end(), name) == known.end())
        throw error("metrics[" + std::to_string(i) + "]", item,
                    "unknown metric '" + name + "'; the metrics are " + CommaList(known));
      if (std::find(sweep.metrics.begin(), sweep.metrics.end(), name) == sweep.metrics.end())
        sweep.metrics.push_back(name);
    }
    if (sweep.metrics.empty()) throw error("metrics", doc.root["metrics"], "expected at least one metric");
  } else {
    sweep.metrics = {"value", "follower_value", "steps", "wall_seconds"};
  }
  sweep.as_run["group_by"] = sweep.group_by;
  sweep.as_run["metrics"] = sweep.metrics;
  sweep.pairing = ReadPairing(doc.root, sweep.axes, path);
  if (sweep.pairing.enabled()) {
    const Axis* axis = nullptr;
    for (const auto& a : sweep.axes)
      if (a.name == sweep.pairing.axis) axis = &a;
    Json pairs = Json::array();
    for (const auto& c : sweep.pairing.comparisons)
      pairs.push_back(Json::array({ToJson(axis->values[c.a]), ToJson(axis->values[c.b])}));
    sweep.as_run["compare"] = {{"axis", sweep.pairing.axis},
                               {"names", sweep.pairing.names},
                               {"pairs", pairs},
                               {"resamples", sweep.pairing.resamples},
                               {"seed", sweep.pairing.seed}};
  }
  return sweep;
}

}  // namespace gig::sweep
