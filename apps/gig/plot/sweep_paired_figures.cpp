// The paired comparisons of a sweep: a slope chart per comparison, stratum
// and metric (one line per pair from side b to side a, coloured by which
// side is better), and per metric the differences a − b of every pair with
// the paired Student-t interval of their mean and the bootstrap interval of
// their median, as sweep.json's paired_statistics state them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "paired_stats.h"
#include "point_run.h"
#include "safe_text.h"
#include "style.h"
#include "sweep_figure_parts.h"

namespace gig::plot {

namespace {

struct SidePair {
  std::string key;  // the pair_by value (JSON text)
  double a = 0, b = 0;
};

struct Stratum {
  Json group = Json::object();
  std::vector<SidePair> pairs;  // in order of their first point
};

// The pairs of one comparison and metric per stratum, matched as gig sweep
// matches them: equal stratum values and pair_by value, one point per side.
std::vector<Stratum> MatchPairs(const std::vector<Json>& rows, const Json& pairing, const Json& a, const Json& b,
                                const std::string& metric) {
  const std::string axis = pairing.value("axis", ""), pair_by = pairing.value("pair_by", "");
  const Json strata = pairing.value("group_by", Json::array());
  std::vector<Stratum> out;
  std::map<std::string, std::size_t> stratum_of;
  std::vector<std::map<std::string, std::pair<const Json*, const Json*>>> sides;
  std::vector<std::vector<std::string>> order;
  for (const auto& r : rows) {
    const Json& axes = r["axes"];
    if (!axes.contains(axis) || !axes.contains(pair_by)) continue;
    const bool is_a = axes[axis] == a, is_b = axes[axis] == b;
    if (!is_a && !is_b) continue;
    Json g = Json::object();
    for (const auto& k : strata)
      if (k.is_string() && axes.contains(k.get<std::string>())) g[k.get<std::string>()] = axes[k.get<std::string>()];
    const auto [it, fresh] = stratum_of.emplace(g.dump(), out.size());
    if (fresh) {
      out.push_back({g, {}});
      sides.emplace_back();
      order.emplace_back();
    }
    const std::string key = axes[pair_by].dump();
    if (!sides[it->second].count(key)) order[it->second].push_back(key);
    auto& slot = sides[it->second][key];
    const Json*& side = is_a ? slot.first : slot.second;
    if (!side) side = &r;
  }
  for (std::size_t g = 0; g < out.size(); ++g)
    for (const auto& key : order[g]) {
      const auto& [pa, pb] = sides[g][key];
      if (pa && pb && HasValue(*pa, metric) && HasValue(*pb, metric))
        out[g].pairs.push_back({key, (*pa)[metric].get<double>(), (*pb)[metric].get<double>()});
    }
  return out;
}

std::string StratumSuffix(const SweepData& s, const Json& group) {
  return group.empty() ? std::string() : " (" + GroupText(s, group) + ")";
}

FigureScript SlopeFigure(const SweepData& s, const Json& pairing, const std::string& name_a, const std::string& name_b,
                         const Stratum& stratum, std::size_t stratum_index, const std::string& metric,
                         const SweepLanguage& language) {
  FrameSpec frame;
  frame.categories = {PlainText(name_b), PlainText(name_a)};
  frame.ylabel = PlainText(MetricWords(metric, language));
  const bool higher = sweep::HigherIsBetter(metric);
  std::vector<std::string> a_better, b_better, ties;
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const auto& p : stratum.pairs) {
    auto& to = p.a == p.b ? ties : ((p.a > p.b) == higher ? a_better : b_better);
    if (!to.empty()) to.emplace_back();  // a blank line: the next pair is a line of its own
    to.push_back("0 " + Coordinate(p.b));
    to.push_back("1 " + Coordinate(p.a));
    lo = std::min({lo, p.a, p.b}), hi = std::max({hi, p.a, p.b});
  }
  frame.ymin = lo, frame.ymax = hi;
  frame.xlabel = PlainText(CountText({stratum.pairs.size()}, "pair") + ", paired by " + pairing.value("pair_by", "") +
                           StratumSuffix(s, stratum.group));
  ScriptBuilder b;
  std::string data;
  auto add = [&](const std::string& block, const std::vector<std::string>& lines, const std::string& colour,
                 const std::string& title) {
    if (lines.empty()) return;
    const std::string text = PlainText(title + " (" + std::to_string((lines.size() + 1) / 3) + ")");
    data += b.Block(block, lines);
    b.Element("$" + block + " using 1:2 with linespoints lw 1.2 pt 7 ps 0.7*psc lc rgb '" + colour + "' title " +
                  GpString(text),
              block);
    frame.key.push_back(text);
  };
  add("a_better", a_better, "#0072b2", name_a + " better");
  add("b_better", b_better, "#d55e00", name_b + " better");
  add("ties", ties, "#7f7f7f", "tie");
  const std::string stem = FileStem(metric) + "-slope-" + FileStem(name_a + "-vs-" + name_b) +
                           (stratum_index ? "-" + std::to_string(stratum_index + 1) : "");
  return FramedFigure(stem,
                      MetricWords(metric, language) + ": " + name_a + " against " + name_b + " per pair" +
                          StratumSuffix(s, stratum.group) + ", one line per " + pairing.value("pair_by", "") + " value",
                      frame, data, b);
}

std::optional<double> Number(const Json& j, const char* key) {
  const Json v = j.value(key, Json());
  if (!v.is_number()) return std::nullopt;
  return v.get<double>();
}

}  // namespace

std::vector<FigureScript> PairedFigures(const SweepData& s, const std::vector<Json>& rows, const SweepLanguage& language) {
  const Json pairing = s.doc.value("pairing", Json());
  const Json paired = s.doc.value("paired_statistics", Json());
  if (!pairing.is_object() || !pairing.value("comparisons", Json()).is_array() || !paired.is_array()) return {};
  std::vector<FigureScript> out;
  for (const auto& metric : s.metrics) {
    FrameSpec diff;
    diff.zero_line = true;
    diff.ylabel = PlainText("Δ " + MetricWords(metric, language, /*short_form=*/true));
    double lo = 0, hi = 0;
    std::vector<std::string> dots, means, medians;
    std::vector<std::size_t> counts;
    std::string p_text;
    for (const auto& c : pairing["comparisons"]) {
      const Json names = c.value("names", Json::array());
      const std::string name_a = names.size() == 2 && names[0].is_string() ? names[0].get<std::string>() : "a";
      const std::string name_b = names.size() == 2 && names[1].is_string() ? names[1].get<std::string>() : "b";
      const auto strata = MatchPairs(rows, pairing, c.value("a", Json()), c.value("b", Json()), metric);
      for (std::size_t g = 0; g < strata.size(); ++g) {
        if (strata[g].pairs.empty()) continue;
        out.push_back(SlopeFigure(s, pairing, name_a, name_b, strata[g], g, metric, language));
        // The differences at the next position, and the statistics sweep.json states for them.
        const double x = static_cast<double>(diff.categories.size());
        diff.categories.push_back(PlainText(name_a + " − " + name_b + StratumSuffix(s, strata[g].group)));
        counts.push_back(strata[g].pairs.size());
        int k = 0;
        for (const auto& p : strata[g].pairs) {
          dots.push_back(Coordinate(x - 0.12 + 0.5 * Jitter(k++)) + " " + Coordinate(p.a - p.b));
          lo = std::min(lo, p.a - p.b), hi = std::max(hi, p.a - p.b);
        }
        for (const auto& st : paired) {
          if (!st.is_object() || st.value("metric", "") != metric || st.value("group", Json()) != strata[g].group) continue;
          const Json cmp = st.value("comparison", Json::object());
          if (cmp.value("a", Json()) != c.value("a", Json()) || cmp.value("b", Json()) != c.value("b", Json())) continue;
          const auto mean = Number(st, "mean"), low = Number(st, "ci95_low"), high = Number(st, "ci95_high");
          const auto median = Number(st, "median"), mlow = Number(st, "median_ci95_low"), mhigh = Number(st, "median_ci95_high");
          if (mean && low && high) {
            means.push_back(Coordinate(x + 0.12) + " " + Coordinate(*mean) + " " + Coordinate(*low) + " " + Coordinate(*high));
            lo = std::min(lo, *low), hi = std::max(hi, *high);
          }
          if (median && mlow && mhigh) {
            medians.push_back(Coordinate(x + 0.24) + " " + Coordinate(*median) + " " + Coordinate(*mlow) + " " + Coordinate(*mhigh));
            lo = std::min(lo, *mlow), hi = std::max(hi, *mhigh);
          }
          if (const auto p = Number(st.value("wilcoxon", Json::object()), "p")) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.3g", *p);
            p_text = std::string(", Wilcoxon p = ") + buf;
          }
        }
      }
    }
    if (dots.empty()) continue;
    diff.ymin = lo, diff.ymax = hi;
    diff.xlabel = PlainText(CountText(counts, "pair") + ", paired by " + pairing.value("pair_by", "") +
                            (counts.size() == 1 ? p_text : ""));
    ScriptBuilder b;
    std::string data = b.Block("differences", dots);
    b.Element("$differences using 1:2 with points pt 7 ps 0.7*psc lc rgb '#7f7f7f' title 'each pair'", "differences");
    diff.key.push_back("each pair");
    if (!means.empty()) {
      data += b.Block("mean", means);
      b.Element("$mean using 1:2:3:4 with yerrorbars lw 2 pt 7 ps 1.1*psc lc rgb '#0072b2' title 'mean, t interval'",
                "mean and paired t interval");
      diff.key.push_back("mean, t interval");
    }
    if (!medians.empty()) {
      data += b.Block("median", medians);
      b.Element("$median using 1:2:3:4 with yerrorbars lw 2 pt 5 ps 1.1*psc lc rgb '#d55e00' "
                "title 'median, bootstrap'",
                "median and bootstrap interval");
      diff.key.push_back("median, bootstrap");
    }
    out.push_back(FramedFigure(FileStem(metric) + "-differences",
                               "Paired differences of " + MetricWords(metric, language) +
                                   ": every pair, the mean with its paired Student-t 95 % interval and the median with "
                                   "its bootstrap 95 % interval",
                               diff, data, b));
  }
  return out;
}

}  // namespace gig::plot
