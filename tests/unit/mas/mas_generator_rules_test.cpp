// The `mas` generator's defaults and network rules against independent
// truths: the expected-degree formula against the closed form of the
// distance of two uniform points of a rectangle and against sampling,
// degree:K against the mean degree of many generated networks, kconn: 2
// against a brute-force bridge search, and the frozen and degenerate
// warnings against the affine rank of the fixed robots and an enumeration
// of every cut of at most ψ links.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <queue>
#include <random>
#include <set>

#include "expected_degree.h"
#include "gig/error.h"
#include "gig/params.h"
#include "generated_network.h"
#include "mas_generator.h"

namespace gig::mas::gen {
namespace GIG_TEST_LOCAL {

using testing::Make;

// A generated document, its notes, and the network it describes.
struct Generated : testing::Network {
  Json doc;
  std::vector<std::string> notes;
  bool Warns(const std::string& text) const {
    for (const auto& n : notes)
      if (n.rfind("warning: ", 0) == 0 && n.find(text) != std::string::npos) return true;
    return false;
  }
};

Generated Generate(const std::string& params, std::uint64_t seed) {
  Generated g;
  g.doc = Make(params)->GenerateWithNotes(seed, g.notes);
  static_cast<testing::Network&>(g) = testing::ReadNetwork(g.doc);
  return g;
}

// Connected after removing `gone` (BFS of our own).
bool ConnectedWithout(int n, const std::set<std::pair<int, int>>& links, const std::set<std::pair<int, int>>& gone) {
  std::vector<std::vector<int>> adj(n);
  for (const auto& l : links)
    if (!gone.count(l)) {
      adj[l.first].push_back(l.second);
      adj[l.second].push_back(l.first);
    }
  std::vector<bool> seen(n, false);
  std::queue<int> q;
  q.push(0);
  seen[0] = true;
  int count = 1;
  while (!q.empty()) {
    const int u = q.front();
    q.pop();
    for (int v : adj[u])
      if (!seen[v]) {
        seen[v] = true;
        ++count;
        q.push(v);
      }
  }
  return count == n;
}

int BridgesByRemoval(int n, const std::set<std::pair<int, int>>& links) {
  int bridges = 0;
  for (const auto& l : links) bridges += ConnectedWithout(n, links, {l}) ? 0 : 1;
  return bridges;
}

// P(‖u − v‖ ≤ s) for u, v uniform in W × H, s ≤ min(W, H): the closed form
// (π s² W H − 4/3 s³ (W + H) + s⁴/2) / (W² H²).
double ClosedForm(double s, double w, double h) {
  return (M_PI * s * s * w * h - 4.0 / 3.0 * s * s * s * (w + h) + s * s * s * s / 2) / (w * w * h * h);
}

TEST(MasGeneratorRules, PlanarWithinIsTheClosedFormAndWhatSamplingGives) {
  for (const auto& [w, h] : {std::pair{10.0, 10.0}, std::pair{5.0, 8.0}, std::pair{3.0, 1.0}})
    for (double f : {0.01, 0.2, 0.5, 0.9, 1.0}) {
      const double s = f * std::min(w, h);
      EXPECT_NEAR(PlanarWithin(s, w, h), ClosedForm(s, w, h), 1e-12) << w << " " << h << " " << s;
    }
  // Beyond min(W, H), where the closed form above no longer holds: sampling.
  std::mt19937_64 engine(5);
  std::uniform_real_distribution<double> u(0, 1);
  const double w = 5, h = 2;
  for (double s : {2.5, 4.0, 5.2}) {
    const int draws = 400000;
    int within = 0;
    for (int i = 0; i < draws; ++i) {
      const double dx = w * (u(engine) - u(engine)), dy = h * (u(engine) - u(engine));
      within += dx * dx + dy * dy <= s * s ? 1 : 0;
    }
    const double p = static_cast<double>(within) / draws, se = std::sqrt(p * (1 - p) / draws);
    EXPECT_NEAR(PlanarWithin(s, w, h), p, 4 * se + 1e-9) << s;
  }
  EXPECT_NEAR(PlanarWithin(std::hypot(w, h), w, h), 1.0, 1e-12);
  EXPECT_EQ(PlanarWithin(1.001 * std::hypot(w, h), w, h), 1.0);
  EXPECT_EQ(PlanarWithin(0, w, h), 0.0);
}

// The radius the generator chose, from its note.
double NotedRadius(const Generated& g) {
  for (const auto& n : g.notes) {
    const std::size_t at = n.find("disk radius ");
    if (at != std::string::npos) return std::stod(n.substr(at + 12));
  }
  ADD_FAILURE() << "no radius noted";
  return 0;
}

TEST(MasGeneratorRules, DegreeKGivesKNeighboursOnAverageOverManyNetworks) {
  // Placement uniform in the box (no minimum distances), 3 layers 1.2 apart.
  const std::string params = "{layers: 3, robots: [10], box: [0, 0, 8, 8], min_distance: [0], links: 'degree:4', budget: 0}";
  const int seeds = 300;
  double sum = 0, sum_sq = 0, radius = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Generated g = Generate(params, seed);
    radius = NotedRadius(g);
    const int n = static_cast<int>(g.x.size());
    int within = 0;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (g.Dist(a, b) <= radius) {
          ++within;
          EXPECT_TRUE(g.links.count({a, b})) << "a pair within the radius is a link";
        }
    const double degree = 2.0 * within / n;
    sum += degree;
    sum_sq += degree * degree;
  }
  const double mean = sum / seeds, se = std::sqrt((sum_sq / seeds - mean * mean) / (seeds - 1));
  EXPECT_NEAR(mean, 4.0, 4 * se) << "radius " << radius << ", se " << se;
  EXPECT_LT(se, 0.05);
}

TEST(MasGeneratorRules, KconnTwoLeavesNoBridgeAddingTheShortestLinksAcrossThem) {
  int added_somewhere = 0;
  for (int seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE(seed);
    const std::string base = "{layers: 2, robots: [6], box: [0, 0, 6, 6], links: 'disk:2.0', budget: 0";
    const Generated plain = Generate(base + "}", seed), two = Generate(base + ", kconn: 2}", seed);
    ASSERT_EQ(plain.x, two.x);
    const int n = static_cast<int>(two.x.size());
    EXPECT_EQ(BridgesByRemoval(n, two.links), 0);
    std::set<std::pair<int, int>> added;
    for (const auto& l : plain.links) EXPECT_TRUE(two.links.count(l));
    for (const auto& l : two.links)
      if (!plain.links.count(l)) added.insert(l);
    if (BridgesByRemoval(n, plain.links) == 0) {
      EXPECT_TRUE(added.empty());
      continue;
    }
    ASSERT_FALSE(added.empty());
    ++added_somewhere;
    // No pair shorter than the shortest link added would have helped: each
    // lies within a 2-edge-connected part, so it removes no bridge.
    double shortest = 1e300;
    for (const auto& l : added) shortest = std::min(shortest, two.Dist(l.first, l.second));
    const int before = BridgesByRemoval(n, plain.links);
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (plain.links.count({a, b}) || two.Dist(a, b) >= shortest) continue;
        auto with = plain.links;
        with.insert({a, b});
        EXPECT_EQ(BridgesByRemoval(n, with), before) << a << "-" << b;
      }
  }
  EXPECT_GT(added_somewhere, 6);
}

// Rank of the centred positions of `robots` (the affine span's dimension).
int AffineRank(const Generated& g, const std::vector<int>& robots) {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(robots.size()), 3);
  for (std::size_t i = 0; i < robots.size(); ++i)
    for (int c = 0; c < 3; ++c) x(static_cast<Eigen::Index>(i), c) = g.x[robots[i]][c];
  x.rowwise() -= x.colwise().mean();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(x);
  int rank = 0;
  for (Eigen::Index k = 0; k < svd.singularValues().size(); ++k) rank += svd.singularValues()(k) > 1e-9 ? 1 : 0;
  return rank;
}

TEST(MasGeneratorRules, APaperPlayerWhoseFixedRobotsSpanThreeDimensionsIsWarnedFrozen) {
  for (int layers : {2, 3}) {
    for (int seed = 1; seed <= 4; ++seed) {
      SCOPED_TRACE(std::to_string(layers) + " layers, seed " + std::to_string(seed));
      const std::string params = "{layers: " + std::to_string(layers) + ", robots: [4], budget: 0, formulation: paper}";
      const Generated g = Generate(params, seed);
      bool any = false;
      for (int l = 0; l < layers; ++l) {
        std::vector<int> fixed;
        for (int r = 0; r < static_cast<int>(g.x.size()); ++r)
          if (g.layer[r] != l) fixed.push_back(r);
        const bool frozen = AffineRank(g, fixed) == 3;  // docs/model.md §3
        any = any || frozen;
        EXPECT_EQ(g.Warns("P" + std::to_string(l + 1)), frozen) << "P" << l + 1;
      }
      EXPECT_EQ(any, layers == 3);
      EXPECT_FALSE(Generate("{layers: " + std::to_string(layers) + ", robots: [4], budget: 0}", seed).Warns("frozen"));
      EXPECT_FALSE(Generate(params.substr(0, params.size() - 1) + ", players: team}", seed).Warns("frozen"));
    }
  }
}

// Whether some ≤ ψ cuttable links disconnect the network, by enumeration.
bool SomeCutDisconnects(const Generated& g, int budget, const std::string& targets) {
  std::vector<std::pair<int, int>> cuttable;
  for (const auto& l : g.links) {
    const bool cross = g.layer[l.first] != g.layer[l.second];
    if (g.protected_links.count(l) || (targets == "cross-layer" && !cross) || (targets == "in-layer" && cross)) continue;
    cuttable.push_back(l);
  }
  const int n = static_cast<int>(g.x.size());
  std::set<std::pair<int, int>> cut;
  std::function<bool(std::size_t)> walk = [&](std::size_t first) {
    if (!cut.empty() && !ConnectedWithout(n, g.links, cut)) return true;
    if (static_cast<int>(cut.size()) == budget) return false;
    for (std::size_t i = first; i < cuttable.size(); ++i) {
      cut.insert(cuttable[i]);
      const bool found = walk(i + 1);
      cut.erase(cuttable[i]);
      if (found) return true;
    }
    return false;
  };
  return walk(0);
}

TEST(MasGeneratorRules, EverySolveDegenerateIsWarnedExactlyWhenSomeCutOfPsiLinksDisconnects) {
  int warned = 0, quiet = 0;
  for (int budget : {1, 2})
    for (const char* targets : {"all", "cross-layer"})
      for (int seed = 1; seed <= 6; ++seed) {
        SCOPED_TRACE(std::to_string(budget) + " " + targets + " " + std::to_string(seed));
        const std::string params = std::string("{layers: 2, robots: [4], box: [0, 0, 5, 5], links: 'disk:3', protected_links: 2, ") +
                                   "budget: " + std::to_string(budget) + ", targets: " + targets + "}";
        const Generated g = Generate(params, seed);
        const bool truth = SomeCutDisconnects(g, budget, targets);
        EXPECT_EQ(g.Warns("every solve will be degenerate"), truth);
        (truth ? warned : quiet) += 1;
      }
  EXPECT_GT(warned, 0);
  EXPECT_GT(quiet, 0);
}

TEST(MasGeneratorRules, TheDefaultFormulationIsTheOperatorsLinearized) {
  const Json doc = Make("{layers: 3}")->Generate(1);
  for (const Json& p : doc["game"]["players"]) EXPECT_EQ(p["formulation"], "linearized");
  EXPECT_EQ(Make("{layers: 3, formulation: paper}")->Generate(1)["game"]["players"][0]["formulation"], "paper");
}

TEST(MasGeneratorRules, BadDegreeAndKconnAreErrorsNamingTheirKey) {
  auto path_of = [](const std::string& params) {
    try {
      Make(params)->Generate(1);
    } catch (const ConfigError& e) {
      return e.path();
    }
    return std::string("no error");
  };
  for (const char* rule : {"degree:0", "degree:-1", "degree:x", "degree:", "degree:nan", "degree:14"})
    EXPECT_EQ(path_of(std::string("{layers: 3, robots: [5], links: '") + rule + "'}"), "links") << rule;
  EXPECT_EQ(path_of("{layers: 3, robots: [5], links: 'degree:13.5'}"), "no error");
  EXPECT_EQ(path_of("{kconn: 3}"), "kconn");
  EXPECT_EQ(path_of("{kconn: 0}"), "kconn");
  EXPECT_EQ(path_of("{layers: 1, robots: [2], kconn: 2, budget: 0}"), "kconn");
  EXPECT_EQ(path_of("{layers: 1, robots: [2001], box: [0, 0, 100, 100], kconn: 2}"), "kconn");
}

}  // namespace GIG_TEST_LOCAL
}  // namespace gig::mas::gen
