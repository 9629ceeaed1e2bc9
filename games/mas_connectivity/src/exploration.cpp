// MasGame's Exploration: perturbed starts and distances modulo the rigid
// motions of the plane, for `gig explore`.
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "gig/error.h"
#include "gig/mas/mas_game.h"
#include "gig/mas/state.h"

namespace gig::mas {

namespace {

// A uniform double in [0, 1) from the generator's raw bits (the standard's
// distributions are implementation-defined; these must be the same everywhere).
double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Eigen::MatrixX2d PlanePositions(const Json& step, const std::string& which) {
  if (!step.contains("positions") || !step["positions"].is_array())
    throw Error(which + " has no positions");
  const Json& p = step["positions"];
  Eigen::MatrixX2d xy(static_cast<Eigen::Index>(p.size()), 2);
  for (Eigen::Index i = 0; i < xy.rows(); ++i)
    for (int c = 0; c < 2; ++c) xy(i, c) = p[static_cast<size_t>(i)].at(static_cast<size_t>(c)).get<double>();
  return xy;
}

constexpr int kAttempts = 1000;

// Moves robot i of `x` to a random point within `scale` of its place in
// `start`, in the plane, keeping every minimum distance `start` kept to the
// robots not `absent` (a start may violate one). False when no draw does.
bool PlaceNear(const Model& m, const Eigen::MatrixXd& start, Eigen::MatrixXd& x, int i, double scale,
               std::mt19937_64& rng, const std::set<int>& absent = {}) {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const double r = scale * std::sqrt(Uniform(rng));
    const double angle = 2 * M_PI * Uniform(rng);
    Eigen::RowVector3d candidate = start.row(i);
    candidate(0) += r * std::cos(angle);
    candidate(1) += r * std::sin(angle);
    bool placed = true;
    for (int j = 0; j < m.num_robots() && placed; ++j) {
      if (j == i || absent.count(j)) continue;
      const double rho = m.MinDistance(i, j);
      const bool kept = (start.row(i) - start.row(j)).norm() >= rho;
      if (kept && (candidate - x.row(j)).norm() < rho) placed = false;
    }
    if (placed) {
      x.row(i) = candidate;
      return true;
    }
  }
  return false;
}

}  // namespace

Json MasGame::PerturbedModel(const Json& model, std::uint64_t seed, double scale) const {
  if (!(std::isfinite(scale) && scale >= 0))
    throw ConfigError("scale", "expected a finite number ≥ 0, got " + std::to_string(scale));
  const Model& m = *model_;
  Eigen::MatrixXd x = m.initial_positions();
  const Eigen::MatrixXd start = x;
  std::mt19937_64 rng(seed);
  for (int i = 0; i < m.num_robots(); ++i)
    if (!PlaceNear(m, start, x, i, scale, rng))
      throw ConfigError("scale", "no start within " + std::to_string(scale) + " of the given one keeps " +
                                     m.robot_ids()[i] + "'s minimum distances after " +
                                     std::to_string(kAttempts) + " draws; give a smaller scale");
  Json out = model;
  for (size_t l = 0; l < m.layers().size(); ++l) {
    const Layer& layer = m.layers()[l];
    for (size_t k = 0; k < layer.robots.size(); ++k) {
      const int i = layer.robots[k];
      out["layers"][l]["robots"][k] = Json::array({x(i, 0), x(i, 1)});
    }
  }
  return out;
}

std::unique_ptr<State> MasGame::PerturbedState(const State& state, const std::vector<std::string>& parts,
                                               std::uint64_t seed, double scale) const {
  if (!(std::isfinite(scale) && scale >= 0))
    throw Error("a perturbation's scale must be a finite number >= 0, got " + std::to_string(scale));
  const Model& m = *model_;
  auto out = std::make_unique<MasState>(AsMas(state));
  Eigen::MatrixXd& x = out->positions();
  const Eigen::MatrixXd start = x;
  std::mt19937_64 rng(seed);
  for (const std::string& id : parts) {
    const auto it = std::find(m.robot_ids().begin(), m.robot_ids().end(), id);
    if (it == m.robot_ids().end()) continue;  // not a robot (e.g. protected-links)
    const int i = static_cast<int>(it - m.robot_ids().begin());
    if (!out->Movable(i)) continue;
    if (!PlaceNear(m, start, x, i, scale, rng, out->failed()))
      throw Error("no perturbation within " + std::to_string(scale) + " keeps " + id +
                  "'s minimum distances after " + std::to_string(kAttempts) + " draws; give a smaller scale");
  }
  return out;
}

double MasGame::DistanceModuloSymmetry(const Json& step_a, const Json& step_b) const {
  Eigen::MatrixX2d a = PlanePositions(step_a, "the first state");
  Eigen::MatrixX2d b = PlanePositions(step_b, "the second state");
  if (a.rows() != b.rows()) throw Error("the two states have different numbers of robots");
  a.rowwise() -= a.colwise().mean();
  b.rowwise() -= b.colwise().mean();
  // Orthogonal Procrustes (Kabsch without the determinant correction, so
  // reflections count as symmetries too): R = U Vᵀ minimises ‖a R − b‖.
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(a.transpose() * b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix2d rotation = svd.matrixU() * svd.matrixV().transpose();
  return (a * rotation - b).rowwise().norm().maxCoeff();
}

std::string MasGame::Symmetries() const {
  return "rigid motions of the plane (translation, rotation, reflection), robots matched by id; "
         "distance: the largest distance of a robot from its match after the best alignment";
}

}  // namespace gig::mas
