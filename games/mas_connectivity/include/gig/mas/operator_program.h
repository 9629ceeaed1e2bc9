// The layer operator's robust best response as a neutral convex program: the
// paper's problem Q̄ᵧᵏ (eq. ap2), linearised around the current positions.
//
// Variables y = [α, t] (with a scenario objective, more after t: see
// ScenarioObjective): the robots the player controls move in (x, y) by
// δ = N t, where N is a basis of the moves the formulation allows:
//   - "linearized": every (x, y) move (N = I);
//   - "paper": the moves that keep the EDM constraint −C Z′ C ⪰ 0 feasible.
//     With Z′ affine in δ, −C Z′ C = 2(X̃X̃ᵀ + D̃X̃ᵀ + X̃D̃ᵀ) (X̃ = CX, D̃ = CΔ),
//     which is PSD only if (I − UUᵀ) D̃ W = 0 for the thin SVD X̃ = U S Wᵀ;
//     N spans that null space, and the LMI reduces exactly to the r×r block
//     I + S⁻¹K + KᵀS⁻¹ ⪰ 0 with K = Uᵀ D̃ W (facial reduction: the raw n×n
//     LMI has no interior, this one does).
// Constraints, all in y:
//   λ₂(Lᵉ(δ)) ≥ α for every anticipated attack e, as the sparse LMI
//     Lᵉ(δ) + γ 11ᵀ − α I ⪰ 0 over the robots still there, with γ > 0 a
//     constant large enough that γ·n exceeds every feasible α (the bound is
//     derived in docs/model.md, "The attack LMIs without a basis of 1⊥"), so
//     the term lifts the eigenvalue 0 of 1 out of the way and leaves λ₂ the
//     binding one: the same α as Vᵀ Lᵉ V − α I ⪰ 0 for an orthonormal V of 1⊥,
//     without V's fill-in. Lᵉ has the linearised weights
//     w′ = w + f′(Z)(Z′ − Z), Z′ᵢⱼ = Zᵢⱼ + 2(δᵢ − δⱼ)ᵀ(xᵢ − xⱼ);
//   Z′ᵢⱼ ≥ ρ² for every pair with a controlled robot (ρ_γ within a layer,
//     ρ₁₂ across layers); a pair already closer than ρ (a realised attack
//     pushed it there) gets Z′ᵢⱼ ≥ Zᵢⱼ instead, "no closer than now", so that
//     staying is always feasible; the usual bound returns once it holds. A
//     pair that the move limits alone keep apart (with 1 % to spare) gets no
//     row in a network of more than kKeepEveryRowUpTo robots: its constraint
//     is implied;
//   ‖δᵢ‖ ≤ dᵧ for every controlled robot (a second-order cone).
// The network is the state's (network.h): removed links (jammed, or of a lost
// robot) contribute nothing, and lost robots are left out of the LMIs (V spans
// 1⊥ over the robots still there), of the EDM constraint and of the distances.
#pragma once

#include <Eigen/Dense>
#include <initializer_list>
#include <vector>

#include "gig/convex_program.h"
#include "gig/mas/model.h"

namespace gig::mas {

enum class Formulation { kPaper, kLinearized };

// One attack the operator anticipates (a NetworkAttack's content): links cut
// and robots removed. A removed robot is gone in this attack's LMI only: the
// block is the attack LMI over the robots that remain (docs/model.md,
// "Anticipating robot attacks"); its move still enters every other block and
// its distances and move limit hold as ever.
struct AnticipatedAttack {
  std::vector<int> links;   // model link indices
  std::vector<int> robots;  // model robot indices
  AnticipatedAttack() = default;
  // A link cut (jamming): implicit, so that a list of cuts is a list of attacks.
  AnticipatedAttack(std::vector<int> cut_links) : links(std::move(cut_links)) {}  // NOLINT
  AnticipatedAttack(std::initializer_list<int> cut_links) : links(cut_links) {}    // NOLINT
  AnticipatedAttack(std::vector<int> cut_links, std::vector<int> removed_robots)
      : links(std::move(cut_links)), robots(std::move(removed_robots)) {}
  bool operator==(const AnticipatedAttack&) const = default;
};

// What the program maximises over its attacks. Without weights (the default)
// the robust program: one α, a lower bound on λ₂ under every attack. With
// weights (one per attack, positive, summing to 1) the sample-average program
// of a scenario set (docs/model.md §21): one α_s per attack s, each bounded by
// its own attack LMI, and the objective
//   tail = 1:  Σ_s w_s α_s                            (the expectation);
//   tail < 1:  η − (1/tail) Σ_s w_s z_s, z_s ≥ η − α_s, z_s ≥ 0   (CVaR_tail).
// Variables: y = [α₀, t, α₁ … α_{S−1}, then for CVaR η, z₀ … z_{S−1}]; with
// one scenario of weight 1 the program is the robust program of that attack.
struct ScenarioObjective {
  std::vector<double> weights;
  double tail = 1.0;
  bool operator==(const ScenarioObjective&) const = default;
};

struct OperatorProblem {
  const Model* model = nullptr;
  Eigen::MatrixXd positions;               // n×3, current
  std::vector<int> controlled;             // robots this player moves
  double max_move = 0.2;                   // dᵧ
  Formulation formulation = Formulation::kPaper;
  std::vector<AnticipatedAttack> attacks;  // attacks anticipated; {} = none
  std::vector<bool> removed_links;         // per model link; empty = none removed
  std::vector<int> alive;                  // robots in the network; empty = all
  ScenarioObjective scenarios;             // empty weights: the robust program
};

// The feasible move space of the paper formulation and its reduced EDM LMI.
struct EdmReduction {
  Eigen::MatrixXd basis;                 // 2m × p, columns orthonormal
  int rank = 0;                          // r = rank of the centred positions
  std::vector<Eigen::MatrixXd> lmi_terms;  // r×r coefficient of each t_k
};

// Computes the facial reduction of −C Z′ C ⪰ 0 at `positions` for moves of
// `controlled` in (x, y).
EdmReduction ReduceEdm(const Eigen::MatrixXd& positions, const std::vector<int>& controlled);

// The full n×n matrix −C Z′(δ) C for a given displacement (n×3), for checks.
Eigen::MatrixXd EdmMatrix(const Eigen::MatrixXd& positions, const Eigen::MatrixXd& displacement);

struct OperatorProgram {
  ConvexProgram program{1};
  Eigen::MatrixXd basis;  // 2m × p; δ (x, y per controlled robot) = basis · t
  int attack_blocks = 0;  // anticipated attacks: one LMI block each (a row α ≤ 0 for one that leaves no network)
  // The program's value at solver variables y: α, or the scenario objective.
  double ValueAt(const Eigen::VectorXd& y) const { return program.objective().dot(y); }
};

// Networks up to this many robots keep every minimum-distance row, implied or
// not: there the rows cost nothing measurable, and an interior-point solver
// then returns the move the full program gives. (The optimal move is often
// not unique; every row's barrier term shifts the point returned. Case 1's
// trajectories with CSDP and SDPA part by 1.8e-5 with the rows dropped and
// 1.7e-6 with them kept; docs/model.md §2a.)
inline constexpr int kKeepEveryRowUpTo = 30;

// The program for `problem` with every attack of problem.attacks ({} = one
// block for no attack); with a scenario objective, one weight per attack.
OperatorProgram BuildOperatorProgram(const OperatorProblem& problem);

// The minimum-distance rows the program keeps for `controlled` robots at
// `positions` (every robot in the network), in about linear time: the pairs
// the move limits do not imply. An upper bound: a row that no move can change
// is left out too.
double CountDistanceRows(const Model& model, const Eigen::MatrixXd& positions,
                         const std::vector<int>& controlled, double max_move);

// The same, built in two parts so that scenario generation can grow the set of
// attacks without rebuilding: what depends only on the state (links, weights
// and their gradients, the full Laplacian terms, distances, move limits) is
// computed once; AddAttack appends one attack LMI.
class OperatorProgramBuilder {
 public:
  // problem.attacks is ignored here: no attack block yet (with a scenario
  // objective, its weights fix how many attacks will be added).
  explicit OperatorProgramBuilder(const OperatorProblem& problem);

  // The next attack's block, bounding α (or the next scenario's α_s).
  void AddAttack(const AnticipatedAttack& attack);
  void AddAttack(const std::vector<int>& cut_links, const std::vector<int>& removed_robots) {
    AddAttack(AnticipatedAttack(cut_links, removed_robots));
  }
  // The program so far; one attack block at least must have been added.
  const OperatorProgram& built() const { return out_; }

  // The γ of γ 11ᵀ (docs/model.md): γ·n is above every feasible α.
  double gamma() const { return gamma_; }

 private:
  struct LinkTerm {
    int a = 0, b = 0;    // rows in the block (index among the robots still there)
    double weight = 0.0;  // w at the current positions
    std::vector<std::pair<int, double>> gradient;  // nonzero ∂w′/∂tₖ (k: index into t)
    double bound = 0.0;   // Wₖ ≥ |w′| over every move within the limits (γ's bound)
  };
  // The block of an attack that removes robots (`gone`: per row of the full
  // block): the attack LMI over the robots that remain, with its own γ.
  void AddRobotAttack(const std::vector<bool>& cut, const std::vector<bool>& gone, int alpha);
  // The variable the next attack block bounds: α, or α_s of scenario s.
  int NextAlpha() const;
  // The objective and rows of a scenario objective (its α_s come with the attacks).
  void SetScenarioObjective(const ScenarioObjective& objective);
  // Adds sign · (the link's rank-one Laplacian term) to the matrices.
  static void AddLinkTerm(const LinkTerm& term, double sign, Eigen::MatrixXd& constant,
                          std::vector<std::vector<Eigen::Triplet<double>>>& coefficient_entries);

  OperatorProgram out_;
  int block_size_ = 0;
  int num_variables_ = 0;
  int moves_ = 0;      // p: the move variables t, y(1) … y(p)
  int scenarios_ = 0;  // S of a scenario objective, 0 for the robust program
  double gamma_ = 0.0;
  std::vector<int> link_term_of_;  // per model link: index into terms_, -1 if it is not in the network
  std::vector<int> row_of_robot_;  // per model robot: its row in the full block, -1 if lost
  std::vector<LinkTerm> terms_;
  Eigen::MatrixXd full_constant_;                     // L(w) + γ 11ᵀ over all links
  std::vector<SparseMatrix> full_coefficients_;  // Σ over all links of ∂w′/∂tₖ (eₐ − e_b)(eₐ − e_b)ᵀ
};

// The m×3 displacement of the controlled robots for solver variables y.
Eigen::MatrixXd DisplacementFromSolution(const OperatorProgram& built, const Eigen::VectorXd& y);

// The linearised weights (w′) of every link for a displacement of the
// controlled robots (m×3), and the linearised squared distance of a pair.
Eigen::VectorXd LinearisedWeights(const Model& model, const Eigen::MatrixXd& positions,
                                  const Eigen::MatrixXd& full_displacement);

// Orthonormal basis of 1⊥ in ℝⁿ (n × n−1): the basis of the dense formulation,
// which the tests keep as the reference.
Eigen::MatrixXd OrthogonalComplementOfOnes(int n);

}  // namespace gig::mas
