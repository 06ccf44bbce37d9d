#pragma once
// Workspace for the rigid-body algorithms of one Model, sized once by Model::createData().
// One Data per thread; algorithms write their results here and never allocate.
//
// All spatial quantities named o* are expressed in the world frame about the world origin
// (see spatial.hpp for the vector conventions).
#include <vector>

#include <Eigen/Core>

#include "glissade/model/spatial.hpp"

namespace glissade {

struct Data {
  // --- tree structure of the DoFs (constant, set by createData) ----------------------------
  /// The ancestors of DoF k (the DoFs that support it, increasing) are
  /// ancestors[ancestorStart[k] .. ancestorStart[k + 1]). They form a path of the tree, so the
  /// ancestors of the m-th ancestor of k are the first m entries of k's list: row operations of
  /// the factorization touch contiguous entries.
  std::vector<int> ancestorStart;  ///< nv + 1
  std::vector<int> ancestors;

  // --- kinematics (forwardKinematics) ------------------------------------------------------
  std::vector<SE3> liMi;   ///< body i in its parent's frame
  std::vector<SE3> oMi;    ///< body i in the world
  Matrix6X J;              ///< 6 x nv world-frame motion subspace of every DoF
  std::vector<Mat6> oI;    ///< body spatial inertias

  // --- contact points (contactKinematics) --------------------------------------------------
  Matrix3X contactPosition;        ///< 3 x ncontacts sphere centres in the world [m]
  Eigen::MatrixXd contactJacobian; ///< 3 ncontacts x nv world-frame translational Jacobian of the centres

  // --- dynamics (crba, rnea, factorization) ------------------------------------------------
  Eigen::MatrixXd M;        ///< nv x nv joint-space inertia matrix (full, symmetric)
  Eigen::VectorXd tau;      ///< nv generalized forces from rnea
  /// Factorization M = L^T D L (L unit lower triangular with the tree's sparsity), L stored by
  /// rows along the ancestor lists: L(k, ancestors[o]) = L[o] for o in k's range.
  Eigen::VectorXd L;
  Eigen::VectorXd D;        ///< nv: diagonal of that factorization
  std::vector<Vec6> ov;     ///< body twists
  std::vector<Vec6> oa;     ///< body accelerations minus gravity (a - g)
  std::vector<Vec6> oh;     ///< body momenta
  std::vector<Vec6> of;     ///< body forces, accumulated over subtrees in the backward pass
  std::vector<Mat6> oIc;   ///< composite (subtree) spatial inertias

  // --- derivatives (rneaDerivatives, kinematics derivatives) -------------------------------
  Matrix6X dVdq, dAdq, dAdv, dFdq, dFdv, dFda;  ///< 6 x nv column workspaces
  Matrix3X dIcJ;           ///< 3 x nv angular parts of Bc^T S per joint DoF (base columns unused)
  /// Composite Coriolis-like inertia variation Bc: its last three columns (the first three are
  /// zero, see rnea_derivatives.cpp).
  std::vector<Eigen::Matrix<double, 6, 3>> oBc;
  /// Composite contact-force turning terms Cc (sums over the contact points of each subtree, see
  /// rnea_derivatives.cpp) and Cc^T S per joint DoF (3 x nv, base columns unused).
  std::vector<Eigen::Matrix<double, 6, 3>> oCc;
  Matrix3X dCcJ;
  Eigen::MatrixXd dtau_dq;  ///< nv x nv
  Eigen::MatrixXd dtau_dv;  ///< nv x nv
  Eigen::MatrixXd dContactVelocity_dq;  ///< 3 ncontacts x nv: d(J v)/dq at fixed v
  Eigen::MatrixXd dContactForce_dq;     ///< nv x nv: d(J^T f)/dq at fixed f
  Eigen::VectorXd scratch;           ///< nv
};

}  // namespace glissade
