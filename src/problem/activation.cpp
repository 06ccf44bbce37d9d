#include "glissade/problem/activation.hpp"

#include <algorithm>
#include <stdexcept>

namespace glissade {

Activation::Activation(Kind kind, Eigen::VectorXd weights, Eigen::VectorXd lower, Eigen::VectorXd upper)
    : kind_(kind), weights_(std::move(weights)), lower_(std::move(lower)), upper_(std::move(upper)) {
  if (!weights_.allFinite() || (weights_.array() < 0.0).any())
    throw std::invalid_argument("Activation: weights must be finite and >= 0");
}

Activation Activation::quadratic(Eigen::VectorXd weights) {
  return Activation(Kind::Quadratic, std::move(weights), Eigen::VectorXd(), Eigen::VectorXd());
}

Activation Activation::bounds(Eigen::VectorXd weights, Eigen::VectorXd lower, Eigen::VectorXd upper) {
  if (lower.size() != weights.size() || upper.size() != weights.size())
    throw std::invalid_argument("Activation: bounds and weights must have the same size");
  if (!(lower.array() <= upper.array()).all()) throw std::invalid_argument("Activation: lower bounds must be <= upper bounds");
  return Activation(Kind::Bounds, std::move(weights), std::move(lower), std::move(upper));
}

double Activation::evaluate(const Eigen::VectorXd& r, Eigen::VectorXd* g, Eigen::VectorXd* h) const {
  if (kind_ == Kind::Quadratic) {
    if (g) *g = 2.0 * weights_.cwiseProduct(r);
    if (h) *h = 2.0 * weights_;
    return (weights_.array() * r.array().square()).sum();
  }
  double value = 0.0;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double e = std::max(0.0, r[i] - upper_[i]) + std::min(0.0, r[i] - lower_[i]);
    const double w = weights_[i];
    value += w * e * e;
    if (g) (*g)[i] = 2.0 * w * e;
    if (h) (*h)[i] = e != 0.0 ? 2.0 * w : 0.0;
  }
  return value;
}

}  // namespace glissade
