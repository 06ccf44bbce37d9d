#pragma once
// Rows of a contact quantity brought into the contact's frame: dst rows 3c..3c+2 = R^T src rows
// 3c..3c+2, computed on the DoFs that support the contact's body only (the other columns are zero
// in src and stay zero in dst). For the contact Jacobian and d(J v)/dq of the step.
#include <vector>

#include <Eigen/Core>

#include "glissade/model/spatial.hpp"

namespace glissade::detail {

inline void rowsInContactFrame(const Mat3& R, const std::vector<int>& support, const Eigen::MatrixXd& src, int c,
                               Eigen::MatrixXd& dst) {
  for (const int k : support) dst.block<3, 1>(3 * c, k).noalias() = R.transpose() * src.block<3, 1>(3 * c, k);
}

}  // namespace glissade::detail
