// The `mas` generator against independent checks: every pair of robots is
// measured from the document it writes, the links it lists are compared with
// a brute-force reading of the rule, and connectivity is a BFS of our own.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <tuple>
#include <map>
#include <queue>
#include <random>
#include <set>

#include "gig/error.h"
#include "gig/params.h"
#include "generated_network.h"
#include "mas_generator.h"

namespace gig::mas::gen {
namespace GIG_TEST_LOCAL {

using testing::Make;
using testing::Network;
Network Read(const Json& doc) { return testing::ReadNetwork(doc); }

bool Connected(const Network& net) {
  const int n = static_cast<int>(net.x.size());
  std::vector<std::vector<int>> adj(n);
  for (auto [a, b] : net.links) {
    adj[a].push_back(b);
    adj[b].push_back(a);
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

// Components of the graph of all pairs at most r apart (brute force).
int ComponentsWithin(const Network& net, double r) {
  const int n = static_cast<int>(net.x.size());
  std::vector<int> comp(n, -1);
  int c = 0;
  for (int s = 0; s < n; ++s) {
    if (comp[s] >= 0) continue;
    std::queue<int> q;
    q.push(s);
    comp[s] = c;
    while (!q.empty()) {
      const int u = q.front();
      q.pop();
      for (int v = 0; v < n; ++v)
        if (comp[v] < 0 && net.Dist(u, v) <= r) {
          comp[v] = c;
          q.push(v);
        }
    }
    ++c;
  }
  return c;
}

TEST(MasGenerator, TheSameSeedGivesTheSameDocumentAndAnotherSeedAnother) {
  const std::string params = "{layers: 3, robots: [8, 6, 4], links: 'disk:2.5', protected_links: 2}";
  const Json a = Make(params)->Generate(7), b = Make(params)->Generate(7);
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_NE(a.dump(), Make(params)->Generate(8).dump());
}

TEST(MasGenerator, TheFirstPositionIsTheEnginesFirstWordsMappedAsDocumented) {
  // std::mt19937_64's sequence is fixed by the standard; the mapping is the
  // top 53 bits as a fraction of the box, rounded to 1e-4.
  std::mt19937_64 engine(42);
  const double ux = static_cast<double>(engine() >> 11) * 0x1.0p-53;
  const double uy = static_cast<double>(engine() >> 11) * 0x1.0p-53;
  const Json doc = Make("{layers: 1, robots: [2], box: [-5, 0, 5, 20], links: complete}")->Generate(42);
  const Json& p = doc["model"]["layers"][0]["robots"][0];
  EXPECT_DOUBLE_EQ(p[0].get<double>(), std::round((-5 + 10 * ux) * 1e4) / 1e4);
  EXPECT_DOUBLE_EQ(p[1].get<double>(), std::round((20 * uy) * 1e4) / 1e4);
}

TEST(MasGenerator, EveryPairRespectsItsMinimumDistanceAndTheBox) {
  // Two layers at one altitude and one close above, so that the cross-layer
  // distance binds in 3-D.
  const Json doc = Make("{layers: 3, robots: [40, 30, 20], altitudes: [0, 0, 0.5], box: [0, 0, 12, 9], "
                        "min_distance: [1.0, 0.7, 1.4], cross_min_distance: 0.9, links: 'knn:3'}")
                       ->Generate(3);
  const Network net = Read(doc);
  ASSERT_EQ(net.x.size(), 90u);
  int binding = 0;
  for (std::size_t a = 0; a < net.x.size(); ++a) {
    EXPECT_GE(net.x[a][0], 0);
    EXPECT_LE(net.x[a][0], 12);
    EXPECT_GE(net.x[a][1], 0);
    EXPECT_LE(net.x[a][1], 9);
    for (std::size_t b = a + 1; b < net.x.size(); ++b) {
      const double need = net.layer[a] == net.layer[b] ? net.rho[net.layer[a]] : net.cross_rho;
      EXPECT_GE(net.Dist(a, b), need) << net.ids[a] << " " << net.ids[b];
      if (net.Dist(a, b) < need * 1.5) ++binding;
    }
  }
  EXPECT_GT(binding, 0);  // the constraints are not slack by construction
}

TEST(MasGenerator, DiskLinksAreEveryPairWithinRPlusTheFewestLinksThatConnect) {
  for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
    SCOPED_TRACE(seed);
    const double r = 1.6;
    std::vector<std::string> notes;
    const Json doc = Make("{layers: 2, robots: [25, 15], box: [0, 0, 12, 12], links: 'disk:1.6', budget: 0}")
                         ->GenerateWithNotes(seed, notes);
    const Network net = Read(doc);
    const int n = static_cast<int>(net.x.size());
    int longer = 0;
    for (auto [a, b] : net.links)
      if (net.Dist(a, b) > r) ++longer;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (net.Dist(a, b) <= r) EXPECT_TRUE(net.links.count({a, b})) << net.ids[a] << " " << net.ids[b];
    EXPECT_TRUE(Connected(net));
    // A spanning forest of the disk graph's components needs exactly c − 1.
    const int components = ComponentsWithin(net, r);
    EXPECT_EQ(longer, components - 1);
    if (longer > 0) {
      ASSERT_EQ(notes.size(), 1u);
      EXPECT_NE(notes[0].find(std::to_string(longer) + " shortest links"), std::string::npos) << notes[0];
    } else {
      EXPECT_TRUE(notes.empty());
    }
  }
}

TEST(MasGenerator, KnnLinksEachRobotToItsKNearest) {
  const int k = 3;
  const Json doc = Make("{layers: 2, robots: [30, 20], links: 'knn:3'}")->Generate(11);
  const Network net = Read(doc);
  const int n = static_cast<int>(net.x.size());
  std::vector<int> degree(n, 0);
  for (auto [a, b] : net.links) ++degree[a], ++degree[b];
  for (int a = 0; a < n; ++a) {
    EXPECT_GE(degree[a], k) << net.ids[a];
    std::vector<std::pair<double, int>> by_distance;
    for (int b = 0; b < n; ++b)
      if (b != a) by_distance.emplace_back(net.Dist(a, b), b);
    std::sort(by_distance.begin(), by_distance.end());
    for (int j = 0; j < k; ++j) {
      const int b = by_distance[j].second;
      EXPECT_TRUE(net.links.count({std::min(a, b), std::max(a, b)})) << net.ids[a] << " " << net.ids[b];
    }
  }
  EXPECT_TRUE(Connected(net));
}

// Kruskal over every pair, the rule's links joined first: the least total
// length of links that connect the rule's components.
double SpanningLength(const Network& net, const std::set<std::pair<int, int>>& rule) {
  const int n = static_cast<int>(net.x.size());
  std::vector<int> parent(n);
  for (int i = 0; i < n; ++i) parent[i] = i;
  std::function<int(int)> find = [&](int a) { return parent[a] == a ? a : parent[a] = find(parent[a]); };
  for (auto [a, b] : rule) parent[find(a)] = find(b);
  std::vector<std::tuple<double, int, int>> pairs;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) pairs.emplace_back(net.Dist(a, b), a, b);
  std::sort(pairs.begin(), pairs.end());
  double total = 0;
  for (auto [d, a, b] : pairs)
    if (find(a) != find(b)) {
      parent[find(a)] = find(b);
      total += d;
    }
  return total;
}

TEST(MasGenerator, KnnLinksThatDoNotConnectAreJoinedByAShortestSpanningTree) {
  for (std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    const Json doc = Make("{layers: 2, robots: [40, 30], box: [0, 0, 20, 20], links: 'knn:1'}")->Generate(seed);
    const Network net = Read(doc);
    const int n = static_cast<int>(net.x.size());
    std::set<std::pair<int, int>> rule;  // each robot and its nearest, by brute force
    for (int a = 0; a < n; ++a) {
      int nearest = -1;
      for (int b = 0; b < n; ++b)
        if (b != a && (nearest < 0 || net.Dist(a, b) < net.Dist(a, nearest))) nearest = b;
      rule.insert({std::min(a, nearest), std::max(a, nearest)});
    }
    double added = 0;
    int count = 0;
    for (const auto& link : net.links) {
      if (rule.count(link)) continue;
      added += net.Dist(link.first, link.second);
      ++count;
    }
    for (const auto& link : rule) EXPECT_TRUE(net.links.count(link));
    EXPECT_TRUE(Connected(net));
    int components = 0;  // of the rule's graph, counted by BFS from each unseen robot
    {
      std::vector<bool> seen(n, false);
      for (int s = 0; s < n; ++s) {
        if (seen[s]) continue;
        ++components;
        std::queue<int> q;
        q.push(s);
        seen[s] = true;
        while (!q.empty()) {
          const int u = q.front();
          q.pop();
          for (auto [a, b] : rule)
            for (int v : {a == u ? b : -1, b == u ? a : -1})
              if (v >= 0 && !seen[v]) {
                seen[v] = true;
                q.push(v);
              }
        }
      }
    }
    ASSERT_GT(components, 1);  // knn:1 leaves pairs apart
    EXPECT_EQ(count, components - 1);
    EXPECT_NEAR(added, SpanningLength(net, rule), 1e-9);
  }
}

TEST(MasGenerator, CompleteLinksEveryPair) {
  const Json doc = Make("{layers: 3, robots: [4, 3, 2], links: complete}")->Generate(5);
  EXPECT_EQ(doc["model"]["layers"][0]["links"], "complete");
  EXPECT_EQ(doc["model"]["cross_layer"]["links"], "complete");
  EXPECT_EQ(Read(doc).links.size(), 9u * 8 / 2);
}

TEST(MasGenerator, PlayersProtectedLinksAndTheAttackerAreWritten) {
  const Json doc = Make("{layers: 3, robots: [5], protected_links: 3, budget: 2, players: per-layer}")->Generate(2);
  ASSERT_EQ(doc["game"]["players"].size(), 3u);
  EXPECT_EQ(doc["game"]["players"][2]["controls"], Json::array({"L3"}));
  EXPECT_EQ(doc["game"]["players"][0]["anticipates"]["follower"]["budget"], 2);
  ASSERT_EQ(doc["model"]["protected_links"].size(), 3u);
  const Network net = Read(doc);
  for (const Json& p : doc["model"]["protected_links"]) {
    const int a = net.Id(p[0]), b = net.Id(p[1]);
    EXPECT_TRUE(net.links.count({std::min(a, b), std::max(a, b)})) << p.dump();
  }
  const Json team = Make("{layers: 2, players: team, budget: 0}")->Generate(2);
  ASSERT_EQ(team["game"]["players"].size(), 1u);
  EXPECT_EQ(team["game"]["players"][0]["controls"], Json::array({"L1", "L2"}));
  EXPECT_EQ(team["game"]["players"][0]["anticipates"], "none");
}

ConfigError ErrorOf(const std::string& params, std::uint64_t seed = 1) {
  try {
    Make(params)->Generate(seed);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << params;
  return ConfigError("", "");
}

TEST(MasGenerator, RobotsThatCannotFitAreAnErrorAtTheBoxWithTheNumbers) {
  // Beyond any packing: refused before drawing.
  const ConfigError packed = ErrorOf("{layers: 1, robots: [200], box: [0, 0, 5, 5], min_distance: [1]}");
  EXPECT_EQ(packed.path(), "box");
  EXPECT_NE(packed.message().find("200 × π·(1/2)²"), std::string::npos) << packed.message();
  // Within the packing bound but beyond what random placement reaches (about
  // 55 % of the area): the draws give up and say so.
  const ConfigError drawn = ErrorOf("{layers: 1, robots: [95], box: [0, 0, 9, 9], min_distance: [1]}");
  EXPECT_EQ(drawn.path(), "box");
  EXPECT_NE(drawn.message().find("in 10000 draws"), std::string::npos) << drawn.message();
  EXPECT_NE(drawn.message().find("9 × 9 = 81"), std::string::npos) << drawn.message();
}

TEST(MasGenerator, BadParametersAreErrorsNamingThem) {
  for (const char* rule : {"disk:-1", "disk:inf", "disk:nan", "disk:", "knn:0", "knn:1.5", "ring", "disk:1e7"})
    EXPECT_EQ(ErrorOf(std::string("{links: '") + rule + "'}").path(), "links") << rule;
  EXPECT_EQ(ErrorOf("{robots: [5], layers: 1, links: 'knn:5'}").path(), "links");
  EXPECT_EQ(ErrorOf("{layers: 2, robots: [60000, 50000]}").path(), "robots");
  EXPECT_EQ(ErrorOf("{layers: 3, robots: [3, 3]}").path(), "robots");
  EXPECT_EQ(ErrorOf("{layers: 2, altitudes: [0]}").path(), "altitudes");
  EXPECT_EQ(ErrorOf("{box: [0, 0, -1, 3]}").path(), "box");
  EXPECT_EQ(ErrorOf("{c1: 6, c2: 2}").path(), "c2");
  EXPECT_EQ(ErrorOf("{layers: 1, robots: [3], links: complete, protected_links: 4}").path(), "protected_links");
  EXPECT_EQ(ErrorOf("{layers: 1, robots: [3], links: complete, protected_links: 1, budget: 3}").path(), "budget");
  EXPECT_EQ(ErrorOf("{layers: 1, robots: [4], targets: cross-layer}").path(), "budget");
  EXPECT_THROW(Make("{robots: [.inf]}"), ConfigError);
  EXPECT_THROW(Make("{box: [0, 0, 1e999, 3]}"), ConfigError);
}

TEST(MasGenerator, AThousandRobotsAreQuick) {
  const auto start = std::chrono::steady_clock::now();
  const Json doc = Make("{layers: 4, robots: [250], box: [0, 0, 40, 40], links: 'disk:2.5'}")->Generate(9);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(Connected(Read(doc)));
  EXPECT_LT(seconds, 5.0);
}

}  // namespace
}  // namespace gig::mas::gen
