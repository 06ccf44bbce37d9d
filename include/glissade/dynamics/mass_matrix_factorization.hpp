#pragma once
// Sparse L^T D L factorization of the joint-space inertia matrix (Featherstone RBDA, Table 6.3).
//
//   M = L^T D L,  L unit lower triangular with the tree's sparsity (L_ij != 0 only when DoF j
//   supports DoF i), D diagonal and positive. The base's six DoFs form a chain.
//   Cost O(nv d^2) with d the tree depth, no fill-in. L is stored by rows along the ancestor
//   lists of Data (data.L, data.ancestors): every row operation runs over contiguous entries.
//
// factorizeMassMatrix requires data.M (crba; only its entries within the tree's sparsity are
// read). Returns false when a pivot is not positive (M not positive definite; only possible for
// a corrupt model or non-finite input).
// solveMassMatrix solves M x = b in place; solveMassMatrixColumns does so for every column of a matrix.
#include <Eigen/Core>

#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"

namespace glissade {

bool factorizeMassMatrix(const Model& model, Data& data);

void solveMassMatrix(const Model& model, const Data& data, Eigen::Ref<Eigen::VectorXd> b);
void solveMassMatrixColumns(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> B);

/// In place b <- L^-T b and b <- L^-1 b, the two halves of the solve (Delassus products use them).
void solveLTranspose(const Model& model, const Data& data, Eigen::Ref<Eigen::VectorXd> b);
void solveL(const Model& model, const Data& data, Eigen::Ref<Eigen::VectorXd> b);

/// The same halves applied to every row of B (nv columns), in place: B <- B L^-1 (each row r
/// becomes (L^-T r^T)^T) and B <- B L^-T. Column operations: contiguous for column-major B.
/// With B = J (contact Jacobian): J M^-1 J^T = (J L^-1) D^-1 (J L^-1)^T.
void solveLTransposeRows(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> B);
void solveLRows(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> B);

/// The Delassus matrix of the contact points G = J M^-1 J^T (3 nc x 3 nc, exactly symmetric)
/// [1/kg] and JL = J L^-1 (3 nc x nv), for a contact Jacobian J whose rows 3c..3c+2 are non-zero
/// only on the support of contact c's body (the world Jacobian of contactKinematics, or its rows
/// rotated into contact frames) and the factorization. L^-1 keeps that sparsity: each block G_fg
/// costs 9 multiply-adds per DoF supporting both contacts.
void delassusMatrix(const Model& model, const Data& data, const Eigen::Ref<const Eigen::MatrixXd>& J,
                    Eigen::Ref<Eigen::MatrixXd> JL, Eigen::Ref<Eigen::MatrixXd> G);

}  // namespace glissade
