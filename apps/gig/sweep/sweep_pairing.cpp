#include "sweep_pairing.h"

#include <algorithm>
#include <map>

#include "comma_list.h"
#include "gig/error.h"

namespace gig::sweep {

namespace {

// Values are matched as JSON, maps regardless of key order.
nlohmann::json Plain(const Json& value) { return nlohmann::json::parse(value.dump()); }

std::string Quoted(const Json& value) { return "'" + ValueText(value) + "'"; }

std::string AxisValues(const Axis& axis) {
  std::string out;
  for (const auto& v : axis.values) out += (out.empty() ? "" : ", ") + ValueText(ToJson(v));
  return out;
}

std::string Names(const std::vector<Axis>& axes, const std::string& skip = "") {
  std::string out;
  for (const auto& a : axes)
    if (a.name != skip) out += (out.empty() ? "" : ", ") + a.name;
  return out.empty() ? "none" : out;
}

// The index of `side` among the axis's values, or kNoPoint.
std::size_t ValueIndex(const Axis& axis, const YAML::Node& side) {
  const nlohmann::json want = Plain(ToJson(side));
  for (std::size_t v = 0; v < axis.values.size(); ++v)
    if (Plain(ToJson(axis.values[v])) == want) return v;
  return kNoPoint;
}

const Axis* FindAxis(const std::vector<Axis>& axes, const std::string& name) {
  for (const auto& a : axes)
    if (a.name == name) return &a;
  return nullptr;
}

std::size_t AxisIndex(const SweepFile& file, const std::string& name) {
  for (std::size_t a = 0; a < file.axes.size(); ++a)
    if (file.axes[a].name == name) return a;
  return kNoPoint;
}

}  // namespace

Schema CompareSchema() {
  Schema s;
  s.String("axis", "the axis whose values the pairs name (default: the one axis holding every side)")
      .Default(std::string());
  s.ListOfScalars("names", ParamType::kString, "a short name per value of the axis, in its order; sides may be named by them");
  s.Any("pairs", "the comparisons, [[a, b], ...]: two values (or names) of the axis each; differences are a − b").Required();
  s.Int("resamples", "bootstrap resamples of the median difference").Default(10000).Min(100).Max(1000000);
  s.Int("seed", "the seed of the bootstrap's generator (mt19937_64)").Default(1).Min(0);
  return s;
}

std::string ValueText(const Json& value) {
  constexpr std::size_t kLongest = 60;
  std::string text = value.is_string() ? value.get<std::string>() : value.dump();
  if (text.size() > kLongest) text = text.substr(0, kLongest - 3) + "...";
  return text;
}

Pairing ReadPairing(const YAML::Node& root, const std::vector<Axis>& axes, const std::string& file) {
  auto error = [&](const std::string& key, const YAML::Node& at, const std::string& message) {
    return ConfigError(key, message, at.IsDefined() ? LineOf(at) : -1, file);
  };
  const YAML::Node pair_by = root["pair_by"], compare = root["compare"];
  const bool has_pair_by = pair_by.IsDefined() && !pair_by.IsNull();
  const bool has_compare = compare.IsDefined() && !compare.IsNull();
  Pairing pairing;
  if (!has_pair_by && !has_compare) return pairing;
  if (!has_compare)
    throw error("pair_by", pair_by, "pair_by needs `compare`: the values to compare, e.g. compare: [[secure, naive]]");
  if (!has_pair_by)
    throw error("compare", compare, "compare needs `pair_by`: the axis whose equal values make a pair, e.g. pair_by: seed");
  pairing.pair_by = pair_by.Scalar();
  pairing.pair_by_line = LineOf(pair_by);
  if (!FindAxis(axes, pairing.pair_by))
    throw error("pair_by", pair_by, "'" + pairing.pair_by + "' is not an axis; the axes are " + Names(axes));

  // compare: [[a, b], ...] or {axis, pairs, resamples, seed}.
  std::string base = "compare";
  YAML::Node pairs = compare;
  if (compare.IsMap()) {
    const YAML::Node checked = Validate(compare, CompareSchema(), "compare", SourceInfo{file});
    pairing.axis = checked["axis"].as<std::string>();
    pairing.resamples = checked["resamples"].as<int>();
    pairing.seed = checked["seed"].as<std::uint64_t>();
    pairs = compare["pairs"];
    base = "compare.pairs";
    if (checked["names"].IsDefined() && !checked["names"].IsNull())
      for (const auto& n : checked["names"]) pairing.names.push_back(n.as<std::string>());
  }
  if (!pairs.IsSequence() || pairs.size() == 0)
    throw error(base, pairs, "expected a non-empty list of pairs of values, [[a, b], ...]");
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (!pairs[k].IsSequence() || pairs[k].size() != 2)
      throw error(base + "[" + std::to_string(k) + "]", pairs[k],
                  "expected a pair of values [a, b] (differences a − b), got " +
                      (pairs[k].IsSequence() ? std::to_string(pairs[k].size()) + " values" : std::string("one value")));
  auto side_where = [&](std::size_t k, std::size_t j) {
    return base + "[" + std::to_string(k) + "][" + std::to_string(j) + "]";
  };

  if (pairing.axis.empty() && !pairing.names.empty())
    throw error("compare.names", compare["names"], "names need `compare.axis`: the axis whose values they name");
  if (pairing.axis.empty()) {
    // The one axis (other than pair_by) that holds every side.
    std::vector<std::string> holders;
    for (const auto& a : axes) {
      if (a.name == pairing.pair_by) continue;
      bool all = true;
      for (std::size_t k = 0; k < pairs.size() && all; ++k)
        for (std::size_t j = 0; j < 2 && all; ++j) all = ValueIndex(a, pairs[k][j]) != kNoPoint;
      if (all) holders.push_back(a.name);
    }
    if (holders.size() > 1) {
      std::string list;
      for (const auto& h : holders) list += (list.empty() ? "" : ", ") + h;
      throw error("compare", compare, "the values are on several axes (" + list +
                                          "); name one: compare: {axis: " + holders[0] + ", pairs: [...]}");
    }
    if (holders.empty()) {
      for (std::size_t k = 0; k < pairs.size(); ++k)
        for (std::size_t j = 0; j < 2; ++j) {
          bool anywhere = false;
          for (const auto& a : axes) anywhere = anywhere || (a.name != pairing.pair_by && ValueIndex(a, pairs[k][j]) != kNoPoint);
          if (!anywhere)
            throw error(side_where(k, j), pairs[k][j],
                        Quoted(ToJson(pairs[k][j])) + " is not a value of any axis (other than pair_by '" +
                            pairing.pair_by + "'); the axes are " + Names(axes, pairing.pair_by));
        }
      throw error("compare", compare, "no one axis holds every value compared; name it: compare: {axis: NAME, pairs: [...]}");
    }
    pairing.axis = holders[0];
  }
  const Axis* axis = FindAxis(axes, pairing.axis);
  if (!axis)
    throw error("compare.axis", compare["axis"], "'" + pairing.axis + "' is not an axis; the axes are " + Names(axes));
  if (pairing.axis == pairing.pair_by)
    throw error("compare.axis", compare["axis"], "'" + pairing.axis + "' is also pair_by: a pair holds one value of each");

  if (!pairing.names.empty()) {
    const YAML::Node names = compare["names"];
    if (pairing.names.size() != axis->values.size())
      throw error("compare.names", names,
                  "expected a name per value of axis '" + axis->name + "' (" + std::to_string(axis->values.size()) +
                      ": " + AxisValues(*axis) + "), got " + std::to_string(pairing.names.size()));
    for (std::size_t i = 0; i < pairing.names.size(); ++i) {
      const std::string where = "compare.names[" + std::to_string(i) + "]";
      if (pairing.names[i].empty()) throw error(where, names[i], "expected a name, got an empty one");
      for (std::size_t j = 0; j < i; ++j)
        if (pairing.names[j] == pairing.names[i]) throw error(where, names[i], "'" + pairing.names[i] + "' is given twice");
      // A name that reads as another value would make a side ambiguous.
      const std::size_t as_value = ValueIndex(*axis, YAML::Node(pairing.names[i]));
      if (as_value != kNoPoint && as_value != i)
        throw error(where, names[i], "'" + pairing.names[i] + "' is the text of value " + std::to_string(as_value) +
                                         " of the axis; name value " + std::to_string(i) + " otherwise");
    }
  }
  // A side: a name of compare.names, else a value of the axis.
  auto side_index = [&](const YAML::Node& side) {
    if (side.IsScalar())
      for (std::size_t i = 0; i < pairing.names.size(); ++i)
        if (pairing.names[i] == side.Scalar()) return i;
    return ValueIndex(*axis, side);
  };
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    Comparison c;
    c.where = base + "[" + std::to_string(k) + "]";
    c.line = LineOf(pairs[k]);
    std::size_t sides[2];
    for (std::size_t j = 0; j < 2; ++j) {
      sides[j] = side_index(pairs[k][j]);
      if (sides[j] == kNoPoint)
        throw error(side_where(k, j), pairs[k][j],
                    Quoted(ToJson(pairs[k][j])) + " is not a value of axis '" + axis->name + "'; its values are " +
                        AxisValues(*axis) + (pairing.names.empty() ? "" : ", named " + CommaList(pairing.names)));
    }
    c.a = sides[0];
    c.b = sides[1];
    if (c.a == c.b) throw error(c.where, pairs[k], "compares " + Quoted(ToJson(pairs[k][0])) + " with itself");
    for (const auto& earlier : pairing.comparisons)
      if (earlier.a == c.a && earlier.b == c.b) throw error(c.where, pairs[k], "the same pair as " + earlier.where);
    pairing.comparisons.push_back(c);
  }
  return pairing;
}

std::string SideName(const SweepFile& file, std::size_t value) {
  const Pairing& p = file.pairing;
  if (value < p.names.size()) return p.names[value];
  for (const auto& a : file.axes)
    if (a.name == p.axis) return ValueText(ToJson(a.values[value]));
  return "?";
}

std::vector<std::string> PairingStrata(const SweepFile& file) {
  std::vector<std::string> out;
  for (const auto& g : file.group_by)
    if (g != file.pairing.axis && g != file.pairing.pair_by) out.push_back(g);
  return out;
}

std::vector<MatchedGroup> MatchPairs(const SweepPlan& plan, const Comparison& c) {
  const SweepFile& f = plan.file;
  const std::size_t axis = AxisIndex(f, f.pairing.axis), by = AxisIndex(f, f.pairing.pair_by);
  const std::vector<std::string> strata = PairingStrata(f);
  std::vector<MatchedGroup> groups;
  std::map<std::string, std::size_t> group_of;
  std::vector<std::map<std::string, std::size_t>> pair_of;
  for (const Point& p : plan.points) {
    const std::size_t v = p.value[axis];
    if (v != c.a && v != c.b) continue;
    Json g = Json::object();
    for (const auto& s : strata) g[s] = p.axes[s];
    const auto [git, fresh] = group_of.emplace(g.dump(), groups.size());
    if (fresh) {
      groups.push_back({g, {}});
      pair_of.emplace_back();
    }
    MatchedGroup& group = groups[git->second];
    const Json key = p.axes[f.pairing.pair_by];
    const auto [pit, new_pair] = pair_of[git->second].emplace(key.dump(), group.pairs.size());
    if (new_pair) group.pairs.push_back({key, kNoPoint, kNoPoint});
    std::size_t& slot = v == c.a ? group.pairs[pit->second].a : group.pairs[pit->second].b;
    if (slot != kNoPoint) {
      // Another axis varies within the pair: name it.
      const Point& other = plan.points[slot];
      std::string varies;
      for (std::size_t a = 0; a < f.axes.size() && varies.empty(); ++a)
        if (a != axis && a != by && other.value[a] != p.value[a]) varies = f.axes[a].name;
      throw ConfigError("pair_by",
                        f.pairing.pair_by + " " + ValueText(key) + " has two points of '" + SideName(f, v) + "'" + (strata.empty() ? "" : " in group " + g.dump()) +
                            " (" + other.id + ", " + p.id + "), which differ in '" + varies + "'; add '" + varies +
                            "' to group_by (a comparison per value) or pair by it",
                        f.pairing.pair_by_line, f.file);
    }
    slot = p.index;
  }
  return groups;
}

void CheckPairing(const SweepPlan& plan) {
  const SweepFile& f = plan.file;
  if (!f.pairing.enabled()) return;
  for (const auto& c : f.pairing.comparisons)
    for (const auto& group : MatchPairs(plan, c))
      for (const auto& pair : group.pairs) {
        if (pair.a != kNoPoint && pair.b != kNoPoint) continue;
        const bool has_a = pair.a != kNoPoint;
        throw ConfigError("pair_by",
                          f.pairing.pair_by + " " + ValueText(pair.key) + " has a point of '" +
                              SideName(f, has_a ? c.a : c.b) + "' but none of '" + SideName(f, has_a ? c.b : c.a) + "'" +
                              (group.group.empty() ? "" : " in group " + group.group.dump()) + " (" + c.where +
                              "): every pair needs both sides",
                          f.pairing.pair_by_line, f.file);
      }
}

}  // namespace gig::sweep
