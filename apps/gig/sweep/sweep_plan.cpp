#include "sweep_plan.h"

#include <filesystem>

#include "gig/engine.h"
#include "gig/fnv1a.h"
#include "follower_words.h"
#include "gig/slot.h"
#include "sweep_pairing.h"

namespace gig::sweep {

namespace {

std::string Padded(std::size_t value, std::size_t width) {
  std::string s = std::to_string(value);
  return std::string(s.size() < width ? width - s.size() : 0, '0') + s;
}

// The value as --set reads it: YAML in flow style.
std::string FlowText(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// `inner` (a path in the config) is `axis` or lies under it, or the other way round.
bool Related(const std::string& inner, const std::string& axis) {
  if (axis.empty() || inner.empty()) return false;
  auto under = [](const std::string& a, const std::string& b) {
    return a.size() > b.size() && a.compare(0, b.size(), b) == 0 && (a[b.size()] == '.' || a[b.size()] == '[');
  };
  return inner == axis || under(inner, axis) || under(axis, inner);
}

}  // namespace

SweepPlan MakePlan(SweepFile file) {
  SweepPlan plan;
  plan.file = std::move(file);
  const auto& axes = plan.file.axes;
  // Combinations of the set and seed axes; repeat (last, when present) is innermost.
  std::vector<std::vector<std::size_t>> combos{{}};
  for (const auto& axis : axes) {
    std::vector<std::vector<std::size_t>> next;
    const bool zipped = plan.file.zip && axis.kind != Axis::Kind::kRepeat;
    if (zipped && !combos.front().empty()) {
      next = combos;
      for (std::size_t i = 0; i < next.size(); ++i) next[i].push_back(i);
    } else {
      for (const auto& c : combos)
        for (std::size_t v = 0; v < axis.values.size(); ++v) {
          next.push_back(c);
          next.back().push_back(v);
        }
    }
    combos = std::move(next);
  }
  const std::size_t width = std::max<std::size_t>(4, std::to_string(combos.size() - 1).size());
  for (std::size_t i = 0; i < combos.size(); ++i) {
    Point p;
    p.index = i;
    p.value = combos[i];
    p.axes = Json::object();
    for (std::size_t a = 0; a < axes.size(); ++a) p.axes[axes[a].name] = ToJson(axes[a].values[p.value[a]]);
    p.id = "p" + Padded(i, width) + "-" + Fnv1a64Hex(p.axes.dump()).substr(0, 8);
    plan.points.push_back(std::move(p));
  }
  CheckPairing(plan);
  return plan;
}

PointMaker::PointMaker(const SweepPlan& plan, const Registry& registry) : plan_(plan) {
  const SweepFile& f = plan.file;
  if (!f.config.empty()) {
    base_ = LoadDocumentFile(f.config);
    return;
  }
  const SourceInfo source{f.file};
  const SlotSection slot = ValidateSlot(registry, Generator::kKind, f.generator, "generator", source);
  const std::string plugin = f.generator["plugin"].Scalar();
  std::vector<std::size_t> axes;  // the generator axes
  for (std::size_t a = 0; a < f.axes.size(); ++a) {
    const Axis& axis = f.axes[a];
    if (axis.generator_key.empty()) continue;
    axes.push_back(a);
    if (slot.spec->schema.Find(axis.generator_key)) continue;
    std::string keys;
    for (const auto& spec : slot.spec->schema.specs()) keys += (keys.empty() ? "" : ", ") + spec.key;
    throw ConfigError(axis.where, "'" + axis.generator_key + "' is not a key of generator '" + plugin +
                                      "'; its keys: " + (keys.empty() ? "none" : keys),
                      axis.line, f.file);
  }
  if (axes.empty()) {
    generators_[{}] = CreateFromSlot<Generator>(registry, Generator::kKind, slot, nullptr);
    return;
  }
  for (const Point& p : plan.points) {
    const std::vector<std::size_t> key = GeneratorValues(p);
    if (generators_.count(key)) continue;
    YAML::Node section = YAML::Clone(f.generator);
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const Axis& axis = f.axes[axes[i]];
      section[axis.generator_key] = YAML::Clone(axis.values[key[i]]);
    }
    try {
      const SlotSection s = ValidateSlot(registry, Generator::kKind, section, "generator", source);
      generators_[key] = CreateFromSlot<Generator>(registry, Generator::kKind, s, nullptr);
    } catch (const ConfigError& e) {
      for (std::size_t i = 0; i < axes.size(); ++i) {
        const Axis& axis = f.axes[axes[i]];
        if (!Related(e.path(), "generator." + axis.generator_key)) continue;
        throw ConfigError(axis.where + "[" + std::to_string(key[i]) + "]",
                          "value " + FlowText(axis.values[key[i]]) + ": " + e.path() + ": " + e.message(),
                          axis.lines[key[i]], f.file);
      }
      throw;
    }
  }
}

std::vector<std::size_t> PointMaker::GeneratorValues(const Point& point) const {
  std::vector<std::size_t> key;
  for (std::size_t a = 0; a < plan_.file.axes.size(); ++a)
    if (!plan_.file.axes[a].generator_key.empty()) key.push_back(point.value[a]);
  return key;
}

namespace {

// Whether some `set` axis of the sweep file sets a path with this key.
bool AnAxisSets(const SweepFile& f, const std::string& key) {
  for (const Axis& axis : f.axes)
    if (!axis.path.empty() && axis.path.find(key) != std::string::npos) return true;
  return false;
}

}  // namespace

Document PointMaker::Make(const Point& point, std::vector<std::string>* warnings) const {
  const SweepFile& f = plan_.file;
  Document doc;
  if (!generators_.empty()) {
    std::uint64_t seed = 0;
    std::string values;  // the generator axes' values, for messages
    for (std::size_t a = 0; a < f.axes.size(); ++a) {
      if (f.axes[a].kind == Axis::Kind::kSeed) seed = f.axes[a].values[point.value[a]].as<std::uint64_t>();
      if (!f.axes[a].generator_key.empty())
        values += ", " + f.axes[a].generator_key + " " + FlowText(f.axes[a].values[point.value[a]]);
    }
    const std::string name = "<generator " + f.generator["plugin"].Scalar() + ", seed " + std::to_string(seed) + values + ">";
    Json generated;
    try {
      const Generator& generator = *generators_.at(GeneratorValues(point));
      const auto* noted = dynamic_cast<const GenerationNotes*>(&generator);
      if (warnings && noted) {
        std::vector<std::string> notes;
        generated = noted->GenerateWithNotes(seed, notes);
        const std::string kWarning = "warning: ";
        for (const std::string& note : notes) {
          if (note.rfind(kWarning, 0) != 0) continue;
          if (note.find("degenerate") != std::string::npos && AnAxisSets(f, ".anticipates")) continue;
          if (note.find("frozen") != std::string::npos && AnAxisSets(f, ".formulation")) continue;
          warnings->push_back("point " + point.id + " (seed " + std::to_string(seed) + values +
                              "): generator: " + note.substr(kWarning.size()));
        }
      } else {
        generated = generator.Generate(seed);
      }
    } catch (const ConfigError& e) {
      throw ConfigError("generator", "seed " + std::to_string(seed) + values + ": " + e.what(), f.generator_line, f.file);
    }
    doc = LoadDocumentString(generated.dump(), name);
  } else {
    doc = Document(YAML::Clone(base_.root), base_.source);
  }
  for (std::size_t a = 0; a < f.axes.size(); ++a) {
    const Axis& axis = f.axes[a];
    if (axis.path.empty()) continue;
    const std::size_t k = point.value[a];
    try {
      ApplyOverride(doc, axis.path + "=" + FlowText(axis.values[k]));
    } catch (const ConfigError& e) {
      // e's path is "--set <assignment>"; its message says what is wrong.
      throw ConfigError(axis.where + "[" + std::to_string(k) + "]", e.message(), axis.lines[k], f.file);
    }
  }
  return doc;
}

std::string ConfigHash(const Json& config_as_run) { return Fnv1a64Hex(config_as_run.dump()); }

CheckedPoint CheckPoint(const SweepPlan& plan, const PointMaker& maker, const Registry& registry, const Point& p) {
  const auto& axes = plan.file.axes;
  std::vector<std::string> warnings;
  const Document doc = maker.Make(p, &warnings);
  try {
    Composition c = Compose(registry, doc);
    std::string words = FollowerWords(c);
    return {ConfigHash(c.config), std::move(c.config), std::move(c.plugins), std::move(warnings), std::move(words)};
  } catch (const ConfigError& e) {
    for (std::size_t a = 0; a < axes.size(); ++a) {
      if (!Related(e.path(), axes[a].path)) continue;
      const std::size_t k = p.value[a];
      throw ConfigError(axes[a].where + "[" + std::to_string(k) + "]",
                        "value " + FlowText(axes[a].values[k]) + ": " + e.path() + ": " + e.message(),
                        axes[a].lines[k], plan.file.file);
    }
    throw ConfigError(e.path(), "point " + p.id + " " + p.axes.dump() + ": " + e.message(), e.line(),
                      e.file().empty() ? plan.file.file : e.file());
  }
}

std::vector<CheckedPoint> CheckPoints(const SweepPlan& plan, const PointMaker& maker, const Registry& registry) {
  std::vector<CheckedPoint> out;
  out.reserve(plan.points.size());
  for (const Point& p : plan.points) out.push_back(CheckPoint(plan, maker, registry, p));
  return out;
}

}  // namespace gig::sweep
