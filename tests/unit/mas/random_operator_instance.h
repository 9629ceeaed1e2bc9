// Random instances of the operator's program, shared by the tests that
// compare two ways of building or solving it.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gig/mas/operator_program.h"
#include "test_models.h"

namespace gig::mas::testing_instances {

struct Instance {
  std::shared_ptr<const Model> model;
  OperatorProblem problem;
  std::string name;
};

// A random instance: two layers, links with probability `density` (1:
// complete), the top layer controlled, 1–3 anticipated attacks of 1–2 links;
// with `damaged`, one jammed link and one lost robot of the bottom layer.
// `span`: the side of the square the robots are placed in (0: grows with √n).
inline Instance RandomInstance(unsigned seed, int n_top, int n_bottom, double density, Formulation f,
                               bool damaged, double span = 0.0) {
  std::mt19937 rng(seed);
  Instance in;
  if (span == 0.0) span = 0.8 + 0.25 * std::sqrt(n_top + n_bottom);
  in.model = testing::MakeRandomModel(rng, n_top, n_bottom, density, span);
  const Model& model = *in.model;
  OperatorProblem& pb = in.problem;
  pb.model = in.model.get();
  pb.positions = model.initial_positions();
  pb.formulation = f;
  pb.max_move = std::uniform_real_distribution<double>(0.05, 0.5)(rng);
  for (int r = 0; r < n_top; ++r) pb.controlled.push_back(r);
  const int nl = static_cast<int>(model.links().size());
  std::uniform_int_distribution<int> any_link(0, nl - 1);
  if (damaged) {
    const int lost = n_top + std::uniform_int_distribution<int>(0, n_bottom - 1)(rng);
    pb.removed_links.assign(nl, false);
    pb.removed_links[any_link(rng)] = true;
    for (int k = 0; k < nl; ++k)
      if (model.links()[k].i == lost || model.links()[k].j == lost) pb.removed_links[k] = true;
    for (int r = 0; r < model.num_robots(); ++r)
      if (r != lost) pb.alive.push_back(r);
  }
  const int attacks = std::uniform_int_distribution<int>(1, 3)(rng);
  for (int a = 0; a < attacks; ++a) {
    std::vector<int> cut{any_link(rng)};
    if (rng() % 2) cut.push_back(any_link(rng));
    pb.attacks.push_back(cut);
  }
  in.name = "seed " + std::to_string(seed) + ", " + std::to_string(n_top + n_bottom) + " robots, " +
            std::to_string(nl) + " links, " + (f == Formulation::kPaper ? "paper" : "linearized") +
            (damaged ? ", damaged" : "");
  return in;
}

}  // namespace gig::mas::testing_instances
