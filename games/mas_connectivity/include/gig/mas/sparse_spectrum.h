// λ₂ and the Fiedler space of a large sparse Laplacian by Lanczos (Spectra's
// implicitly restarted Lanczos on the deflated inverse P (L + εI)⁻¹ P, P the
// projection onto 1⊥, from a sparse LDLᵀ factorisation), and the choice
// between it and the dense solver (network.h).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "gig/mas/model.h"
#include "gig/mas/network.h"

namespace gig::mas {

// From this many robots on, and when at most kLanczosMaxDensity of all pairs
// are linked, λ₂ comes from Lanczos; otherwise from the dense solver. The
// crossover measured by bench/bench_spectral.cpp (docs/performance.md,
// "Eigenvalues at scale"): equal at 60 robots, Lanczos 1.4× faster at 120
// (21 % of pairs linked) and 23× at 960.
inline constexpr int kLanczosMinRobots = 120;
inline constexpr double kLanczosMaxDensity = 0.25;

// The spectrum (λ₂, one Fiedler vector, the Fiedler space and its dimension)
// of the Laplacian of n robots with these links and weights (links flagged in
// `removed` left out), by Lanczos. Exact for disconnected networks (λ₂ = 0)
// and repeated λ₂; the same contract as FiedlerSpectrum. Throws Error when
// Lanczos does not converge.
Spectrum LanczosFiedlerSpectrum(int n, const std::vector<Link>& links,
                                const Eigen::VectorXd& weights,
                                const std::vector<bool>& removed = {});

// Whether a network of n robots and this many links (weight > 0) is given to
// Lanczos rather than to the dense solver.
bool UseLanczos(int n, long links);

}  // namespace gig::mas
