#pragma once
// Internal helpers of the dynamics kernels for matrices with the sparsity of the DoF tree
// (entry (j, k) can be non-zero only when j supports k or k supports j).
#include <Eigen/Core>

#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"

namespace glissade::detail {

/// First DoF, number of DoFs and number of DoFs in the subtree of body i (its own included).
struct BodyDofs {
  int first, count, subtree;
};
inline BodyDofs bodyDofs(const Model& model, int i) {
  return i == 0 ? BodyDofs{0, 6, model.nv()} : BodyDofs{Model::velocityIndex(i), 1, model.subtreeSize(i)};
}

}  // namespace glissade::detail
