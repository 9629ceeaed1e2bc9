// The multi-layer MAS model: layers of robots at fixed altitudes, their links,
// minimum distances and protected links (paper §2). Immutable during a run.
#pragma once

#include <Eigen/Dense>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gig/mas/weight_function.h"

namespace gig::mas {

// The largest coordinate |x|, |y|, |z| and length (minimum distance, move,
// offset) a config may give, in the model's units: beyond, squared distances
// lose the precision the weights and the SDPs need (docs/config.md, Limits).
inline constexpr double kMaxCoordinate = 1e6;

struct Layer {
  std::string name;
  double altitude = 0.0;
  double min_distance = 0.0;  // ρ_γ, between any two robots of the layer
  std::vector<int> robots;    // global robot indices
};

enum class LinkKind { kInLayer, kCrossLayer };

struct Link {
  int i = 0;  // global robot indices, i < j
  int j = 0;
  LinkKind kind = LinkKind::kInLayer;
  bool is_protected = false;  // no attacker may cut it
};

class Model {
 public:
  Model(std::vector<Layer> layers, std::vector<std::string> robot_ids,
        Eigen::MatrixXd initial_positions, std::vector<Link> links,
        double cross_layer_min_distance, std::shared_ptr<const WeightFunction> weight);

  int num_robots() const { return static_cast<int>(robot_ids_.size()); }
  const std::vector<Layer>& layers() const { return layers_; }
  const std::vector<std::string>& robot_ids() const { return robot_ids_; }
  const std::vector<Link>& links() const { return links_; }
  const Eigen::MatrixXd& initial_positions() const { return initial_positions_; }  // n×3
  double cross_layer_min_distance() const { return cross_min_distance_; }
  const WeightFunction& weight() const { return *weight_; }
  int layer_of(int robot) const { return layer_of_[robot]; }

  // Index of a robot id ("ugv.3"), -1 if none.
  int FindRobot(const std::string& id) const;
  // Index of a layer by name, -1 if none.
  int FindLayer(const std::string& name) const;
  // Index of the link between robots a and b (any order), -1 if none.
  int FindLink(int a, int b) const;

  // Minimum distance required between robots a and b (ρ_γ in a layer, ρ₁₂
  // across layers).
  double MinDistance(int a, int b) const;

 private:
  std::vector<Layer> layers_;
  std::vector<std::string> robot_ids_;
  Eigen::MatrixXd initial_positions_;
  std::vector<Link> links_;
  double cross_min_distance_;
  std::shared_ptr<const WeightFunction> weight_;
  std::vector<int> layer_of_;
  std::map<std::pair<int, int>, int> link_index_;
};

}  // namespace gig::mas
