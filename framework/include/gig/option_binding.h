// One declarative binding of a plugin's options struct to its config keys,
// from which the schema, the reader and the checks are all generated, so
// that an option is written once (name, member, meaning, range):
//
//   const OptionBinding<CsdpOptions>& Binding() {
//     static const auto b = OptionBinding<CsdpOptions>("csdp")
//         .Double("axtol", &CsdpOptions::axtol, "relative primal infeasibility tolerance",
//                 Range::Positive())
//         .Int("maxiter", &CsdpOptions::maxiter, "iteration limit", Range::AtLeast(1))
//         .Require("minstepfrac", [](const CsdpOptions& o) { return o.minstepfrac <= o.maxstepfrac; },
//                  "must not exceed maxstepfrac");
//     return b;
//   }
//   spec.schema = Binding().MakeSchema();            // defaults: the struct's own
//   CsdpOptions o = Binding().Read(ctx.params);      // ConfigError at the key
//   Binding().Check(o);                              // SolverError "csdp: <key> ..."
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "gig/error.h"
#include "gig/params.h"

namespace gig {

// The values an option may take: a closed or open interval, either end optional.
struct Range {
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;

  static Range Any() { return {}; }
  static Range Positive() { return {0.0, std::nullopt, true, false}; }
  static Range NonNegative() { return {0.0, std::nullopt, false, false}; }
  static Range AtLeast(double v) { return {v, std::nullopt, false, false}; }
  static Range Above(double v) { return {v, std::nullopt, true, false}; }
  static Range Flag() { return {0.0, 1.0, false, false}; }  // an int 0 or 1
  // (lo, hi), [lo, hi), (lo, hi], [lo, hi] as the flags say.
  static Range Between(double lo, double hi, bool lo_open = false, bool hi_open = false) {
    return {lo, hi, lo_open, hi_open};
  }

  bool Holds(double v) const {
    if (min && (min_exclusive ? !(v > *min) : !(v >= *min))) return false;
    if (max && (max_exclusive ? !(v < *max) : !(v <= *max))) return false;
    return true;
  }
  // "> 0", "in [0, 1)", ...
  std::string Text() const {
    const auto num = [](double v) {
      std::string s = std::to_string(v);
      s.erase(s.find_last_not_of('0') + 1);
      if (!s.empty() && s.back() == '.') s.pop_back();
      return s;
    };
    if (min && max)
      return "in " + std::string(min_exclusive ? "(" : "[") + num(*min) + ", " + num(*max) +
             (max_exclusive ? ")" : "]");
    if (min) return std::string(min_exclusive ? "> " : ">= ") + num(*min);
    if (max) return std::string(max_exclusive ? "< " : "<= ") + num(*max);
    return "any number";
  }
};

template <typename Options>
class OptionBinding {
 public:
  // `owner` names the plugin in the checks' messages ("csdp: axtol must be > 0").
  explicit OptionBinding(std::string owner) : owner_(std::move(owner)) {}

  OptionBinding&& Double(const char* key, double Options::*member, const char* doc,
                         Range range = Range::Any()) && {
    bindings_.push_back({key, doc, member, range, {}});
    return std::move(*this);
  }
  OptionBinding&& Int(const char* key, int Options::*member, const char* doc,
                      Range range = Range::Any()) && {
    bindings_.push_back({key, doc, member, range, {}});
    return std::move(*this);
  }
  OptionBinding&& Enum(const char* key, std::string Options::*member,
                       std::vector<std::string> choices, const char* doc) && {
    bindings_.push_back({key, doc, member, Range::Any(), std::move(choices)});
    return std::move(*this);
  }
  // A rule between options, reported at `key` with `what` ("must not exceed maxstepfrac").
  OptionBinding&& Require(const char* key, std::function<bool(const Options&)> holds,
                          std::string what) && {
    rules_.push_back({key, std::move(holds), std::move(what)});
    return std::move(*this);
  }

  // Every option with its meaning, range and default (the struct's own).
  Schema MakeSchema() const {
    const Options defaults{};
    Schema s;
    for (const Binding& b : bindings_) {
      if (const auto* m = std::get_if<double Options::*>(&b.member)) {
        Schema::Builder k = s.Double(b.key, b.doc);
        k.Default(defaults.*(*m));
        if (b.range.min) k.Min(*b.range.min, b.range.min_exclusive);
        if (b.range.max) k.Max(*b.range.max);  // an open upper end is checked by Read
      } else if (const auto* m = std::get_if<int Options::*>(&b.member)) {
        Schema::Builder k = s.Int(b.key, b.doc);
        k.Default(defaults.*(*m));
        if (b.range.min) k.Min(*b.range.min, b.range.min_exclusive);
        if (b.range.max) k.Max(*b.range.max);
      } else {
        const auto text = std::get<std::string Options::*>(b.member);
        s.Enum(b.key, b.choices, b.doc).Default(defaults.*text);
      }
    }
    return s;
  }

  // The options of validated `params`; a range or rule that does not hold
  // is a ConfigError at its key.
  Options Read(const Params& params) const {
    Options o{};
    for (const Binding& b : bindings_) {
      if (const auto* m = std::get_if<double Options::*>(&b.member))
        o.*(*m) = params.GetDouble(b.key);
      else if (const auto* m = std::get_if<int Options::*>(&b.member))
        o.*(*m) = params.GetInt(b.key);
      else
        o.*(std::get<std::string Options::*>(b.member)) = params.GetString(b.key);
    }
    if (const auto broken = FirstBroken(o)) throw params.Error(broken->first, broken->second);
    return o;
  }

  // The same checks on options made in code (a solver's constructor).
  void Check(const Options& o) const {
    if (const auto broken = FirstBroken(o))
      throw SolverError(owner_ + ": " + broken->first + " " + broken->second);
  }

 private:
  using Member = std::variant<double Options::*, int Options::*, std::string Options::*>;
  struct Binding {
    std::string key, doc;
    Member member;
    Range range;
    std::vector<std::string> choices;
  };
  struct Rule {
    std::string key;
    std::function<bool(const Options&)> holds;
    std::string what;
  };

  // The first option out of its range or rule: (key, "must be ..."), or none.
  std::optional<std::pair<std::string, std::string>> FirstBroken(const Options& o) const {
    for (const Binding& b : bindings_) {
      if (const auto* m = std::get_if<double Options::*>(&b.member)) {
        const double v = o.*(*m);
        if (!std::isfinite(v)) return std::make_pair(b.key, std::string("must be a finite number"));
        if (!b.range.Holds(v)) return std::make_pair(b.key, "must be " + b.range.Text());
      } else if (const auto* m = std::get_if<int Options::*>(&b.member)) {
        if (!b.range.Holds(o.*(*m))) return std::make_pair(b.key, "must be " + b.range.Text());
      } else {
        const std::string& v = o.*(std::get<std::string Options::*>(b.member));
        bool known = false;
        std::string list;
        for (const std::string& c : b.choices) {
          known = known || c == v;
          list += (list.empty() ? "" : ", ") + c;
        }
        if (!known) return std::make_pair(b.key, "must be one of " + list + ", not '" + v + "'");
      }
    }
    for (const Rule& r : rules_)
      if (!r.holds(o)) return std::make_pair(r.key, r.what);
    return std::nullopt;
  }

  std::string owner_;
  std::vector<Binding> bindings_;
  std::vector<Rule> rules_;
};

}  // namespace gig
