// The `mas` generator made from its YAML section, and the network a document
// it generated describes, read back from the document: the tests measure
// every pair of robots from it and compare its links with their own reading
// of the rules.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gig/error.h"
#include "gig/params.h"
#include "mas_generator.h"

namespace gig::mas::gen::testing {

inline std::unique_ptr<MasGenerator> Make(const std::string& yaml) {
  const YAML::Node node = Validate(YAML::Load(yaml), MasGenerator::ParamSchema(), "", SourceInfo{});
  auto object = MasGenerator::Create(CreateContext{Params(node, "", SourceInfo{}), nullptr, nullptr});
  return std::unique_ptr<MasGenerator>(static_cast<MasGenerator*>(object.release()));
}

struct Network {
  std::vector<std::array<double, 3>> x;
  std::vector<int> layer;
  std::vector<std::string> ids;
  std::vector<double> rho;  // per layer
  double cross_rho = 0;
  std::set<std::pair<int, int>> links;
  std::set<std::pair<int, int>> protected_links;

  double Dist(int a, int b) const {
    double s = 0;
    for (int c = 0; c < 3; ++c) s += (x[a][c] - x[b][c]) * (x[a][c] - x[b][c]);
    return std::sqrt(s);
  }
  int Id(const std::string& id) const {
    return static_cast<int>(std::find(ids.begin(), ids.end(), id) - ids.begin());
  }
};

inline Network ReadNetwork(const Json& doc) {
  Network net;
  std::vector<int> first;
  const Json& layers = doc["model"]["layers"];
  for (std::size_t l = 0; l < layers.size(); ++l) {
    first.push_back(static_cast<int>(net.x.size()));
    net.rho.push_back(layers[l]["min_distance"].get<double>());
    int k = 0;
    for (const Json& r : layers[l]["robots"]) {
      net.x.push_back({r[0].get<double>(), r[1].get<double>(), layers[l]["altitude"].get<double>()});
      net.layer.push_back(static_cast<int>(l));
      net.ids.push_back(layers[l]["name"].get<std::string>() + "." + std::to_string(++k));
    }
  }
  const int n = static_cast<int>(net.x.size());
  auto add = [&](int a, int b) { net.links.insert({std::min(a, b), std::max(a, b)}); };
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const Json& links = layers[l]["links"];
    const int size = static_cast<int>(layers[l]["robots"].size());
    if (links == "complete") {
      for (int a = 0; a < size; ++a)
        for (int b = a + 1; b < size; ++b) add(first[l] + a, first[l] + b);
    } else if (links != "none") {
      for (const Json& p : links) add(first[l] + p[0].get<int>() - 1, first[l] + p[1].get<int>() - 1);
    }
  }
  const Json& cross = doc["model"]["cross_layer"]["links"];
  net.cross_rho = doc["model"]["cross_layer"]["min_distance"].get<double>();
  if (cross == "complete") {
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (net.layer[a] != net.layer[b]) add(a, b);
  } else if (cross != "none") {
    for (const Json& p : cross) add(net.Id(p[0]), net.Id(p[1]));
  }
  if (doc["model"].contains("protected_links"))
    for (const Json& p : doc["model"]["protected_links"]) {
      const int a = net.Id(p[0]), b = net.Id(p[1]);
      net.protected_links.insert({std::min(a, b), std::max(a, b)});
    }
  return net;
}

}  // namespace gig::mas::gen::testing
