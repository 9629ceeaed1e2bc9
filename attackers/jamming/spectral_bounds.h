// Spectral facts about removing links from a weighted graph, used by the
// exact attacker to prune and by the greedy attackers to choose
// (derivations in docs/model.md §1a).
//
// Every Laplacian maps 1 to 0, so everything here lives on 1⊥: the spectrum
// of L on 1⊥ is μ₁ = λ₂ ≤ μ₂ = λ₃ ≤ … ≤ μₙ₋₁, with unit eigenvectors qᵢ ⊥ 1.
// Removing link (a, b) of weight w subtracts w bbᵀ, b = e_a − e_b ⊥ 1.
#pragma once

#include <Eigen/Dense>

namespace gig::mas {

struct ProjectedSpectrum {
  Eigen::VectorXd values;   // μ₁ ≤ … ≤ μₙ₋₁, the eigenvalues of L on 1⊥
  Eigen::MatrixXd vectors;  // n × (n−1), column i the unit eigenvector of values(i), ⊥ 1
  // vectorsᵀ, (n−1) × n: column a holds every qᵢ(a), so that cᵢ = qᵢᵀ(e_a − e_b)
  // is the difference of two contiguous columns.
  Eigen::MatrixXd by_robot;
  double lambda2() const { return values(0); }
  // u = q₁, a unit Fiedler vector.
  Eigen::VectorXd fiedler() const { return vectors.col(0); }
};

// The spectrum of a symmetric matrix L with L1 = 0, on 1⊥ (one dense
// eigen-solve of size n − 1, LAPACK dsyevd, of VᵀLV with V = the last n − 1
// columns of a Householder reflection H mapping e₁ to 1/√n; VᵀLV and VY are
// formed in O(n²) from H = I − τhhᵀ rather than by products with V; exact
// also when L is disconnected and 0 is repeated).
ProjectedSpectrum SpectrumOnOnesComplement(const Eigen::MatrixXd& laplacian);

// The `count` least eigenpairs on 1⊥ only (values μ₁ … μ_count, vectors
// n × count; LAPACK dsyevr of the same VᵀLV): the tridiagonalisation and
// `count` vectors instead of every one, a third of the time at 1,000 robots.
ProjectedSpectrum LowestOnOnesComplement(const Eigen::MatrixXd& laplacian, int count);

// cᵢ² = (qᵢ(a) − qᵢ(b))² for every i, into c2 (the weights of the secular
// function of link (a, b), shared by the two routines below).
void SecularWeights(const ProjectedSpectrum& s, int a, int b, Eigen::VectorXd& c2);

// The Rayleigh upper bound: λ₂(L − w bbᵀ) ≤ uᵀ(L − w bbᵀ)u = λ₂ − w(u_a − u_b)²
// (and additively for several links); the drop w(u_a − u_b)² is the greedy score.
inline double RayleighDrop(const ProjectedSpectrum& s, int a, int b, double w) {
  const double d = s.vectors(a, 0) - s.vectors(b, 0);
  return w * d * d;
}

// The least eigenvalue on 1⊥ of L − σ bbᵀ, b = e_a − e_b, σ ≥ 0, from L's
// spectrum (rank-one downdate, secular equation 1 = σ Σᵢ cᵢ²/(μᵢ − t),
// cᵢ = qᵢᵀb, solved in a bracket shrunk from below by chords and from above
// by Newton steps of 1/φ, docs/model.md §1a). Returns a value ≤ the exact one in exact
// arithmetic and within `resolution` of it; σ may exceed the link's weight (the
// multi-link bound uses σ = r w).
double DowndatedMinEigenvalue(const ProjectedSpectrum& s, int a, int b, double sigma,
                              double resolution);
// The same with the secular weights c2 = SecularWeights(s, a, b) given.
double DowndatedMinEigenvalue(const Eigen::VectorXd& mu, const Eigen::VectorXd& c2, double sigma,
                              double resolution);

// Whether the least eigenvalue on 1⊥ of L − σ bbᵀ is certainly above θ:
// θ < μ₁ and 1 > σ Σᵢ cᵢ²/(μᵢ − θ) (the secular function is increasing below μ₁).
bool DowndatedMinEigenvalueAbove(const ProjectedSpectrum& s, int a, int b, double sigma,
                                 double theta);
bool DowndatedMinEigenvalueAbove(const Eigen::VectorXd& mu, const Eigen::VectorXd& c2,
                                 double sigma, double theta);

// φ(t) = σ Σᵢ cᵢ²/(μᵢ − t) = σ bᵀ(L − t)⁺b on 1⊥, for t < μ₁. For a set Q of
// links, λ₂(L − Σ_{f∈Q} w_f b_f b_fᵀ) > t whenever Σ_{f∈Q} φ_f(t) < 1 with σ = w_f
// (the trace bound, docs/model.md §1a).
double SecularFunction(const Eigen::VectorXd& mu, const Eigen::VectorXd& c2, double sigma,
                       double t);

}  // namespace gig::mas
