// The restriction of a ConvexProgram's large LMI blocks to subspaces: each
// block F(y) = F0 + Σᵢ yᵢFᵢ of side n with a basis P (n × k, orthonormal
// columns) becomes PᵀF(y)P of side k; everything else is copied. F(y) ⪰ 0
// implies PᵀF(y)P ⪰ 0, so the restricted program is a relaxation: its
// optimum is at least the program's (docs/model.md, "The subspace solver").
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "gig/convex_program.h"
#include "sparse_block_check.h"

namespace gig::sdp {

// `bases[k]` restricts block k; an empty basis (0 columns) keeps it whole.
// bases.size() equals program.lmis().size(). A block with a split
// (`splits[k]`, when splits is not empty) has its PᵀF0P from the split,
// PᵀS0P + γ(Pᵀ1)(Pᵀ1)ᵀ, without the dense n × n product.
ConvexProgram RestrictedProgram(const ConvexProgram& program,
                                const std::vector<Eigen::MatrixXd>& bases,
                                const std::vector<std::optional<SparseRankOneBlock>>& splits = {});

// One block restricted: PᵀF0P (from the split when there is one) and PᵀFᵢP,
// labelled as restricted.
LmiBlock RestrictedBlock(const LmiBlock& block, const Eigen::MatrixXd& p,
                         const std::optional<SparseRankOneBlock>& split);

// The program with each block of a non-empty basis replaced by the next of
// `restricted` (in the blocks' order): RestrictedProgram with its
// restrictions made already.
ConvexProgram WithRestrictedBlocks(const ConvexProgram& program, const std::vector<Eigen::MatrixXd>& bases,
                                   std::vector<LmiBlock> restricted);

// F0 + Σᵢ yᵢFᵢ as a dense matrix.
Eigen::MatrixXd BlockAt(const LmiBlock& block, const Eigen::VectorXd& y);

// [basis, added] with the added columns orthonormalised against the basis
// and each other; a column (almost) in the span already is dropped.
Eigen::MatrixXd ExtendBasis(const Eigen::MatrixXd& basis, const Eigen::MatrixXd& added);

}  // namespace gig::sdp
