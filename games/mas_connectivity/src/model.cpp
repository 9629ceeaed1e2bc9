#include "gig/mas/model.h"

#include <algorithm>

namespace gig::mas {

WeightFunction::~WeightFunction() = default;

Model::Model(std::vector<Layer> layers, std::vector<std::string> robot_ids,
             Eigen::MatrixXd initial_positions, std::vector<Link> links,
             double cross_layer_min_distance, std::shared_ptr<const WeightFunction> weight)
    : layers_(std::move(layers)),
      robot_ids_(std::move(robot_ids)),
      initial_positions_(std::move(initial_positions)),
      links_(std::move(links)),
      cross_min_distance_(cross_layer_min_distance),
      weight_(std::move(weight)),
      layer_of_(robot_ids_.size(), -1) {
  for (int l = 0; l < static_cast<int>(layers_.size()); ++l)
    for (int r : layers_[l].robots) layer_of_[r] = l;
  for (int k = 0; k < static_cast<int>(links_.size()); ++k)
    link_index_[{links_[k].i, links_[k].j}] = k;
}

int Model::FindRobot(const std::string& id) const {
  auto it = std::find(robot_ids_.begin(), robot_ids_.end(), id);
  return it == robot_ids_.end() ? -1 : static_cast<int>(it - robot_ids_.begin());
}

int Model::FindLayer(const std::string& name) const {
  for (int l = 0; l < static_cast<int>(layers_.size()); ++l)
    if (layers_[l].name == name) return l;
  return -1;
}

int Model::FindLink(int a, int b) const {
  auto it = link_index_.find({std::min(a, b), std::max(a, b)});
  return it == link_index_.end() ? -1 : it->second;
}

double Model::MinDistance(int a, int b) const {
  return layer_of_[a] == layer_of_[b] ? layers_[layer_of_[a]].min_distance : cross_min_distance_;
}

}  // namespace gig::mas
