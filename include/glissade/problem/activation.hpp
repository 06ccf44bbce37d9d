#pragma once
// Activations: the scalar cost a(r) >= 0 of a cost term's residual r (nr), with its gradient and
// the diagonal of its (Gauss-Newton) Hessian. No factor 1/2: the costs are the paper's quadratic
// forms (eq. 5-6).
//
//   quadratic  a(r) = sum_i w_i r_i^2                    g_i = 2 w_i r_i   h_i = 2 w_i
//   bounds     a(r) = sum_i w_i e_i^2,                   g_i = 2 w_i e_i   h_i = 2 w_i if e_i != 0, else 0
//              e_i = max(0, r_i - upper_i) + min(0, r_i - lower_i)
//              (zero inside [lower, upper]: the smooth (C^1) penalty of limits; bounds may be
//              infinite, lower <= upper)
//
// Weights carry 1/unit^2 of their residual component; w_i >= 0, finite.
#include <Eigen/Core>

namespace glissade {

class Activation {
 public:
  enum class Kind { Quadratic, Bounds };

  /// Throws std::invalid_argument for negative or non-finite weights.
  static Activation quadratic(Eigen::VectorXd weights);
  /// Throws std::invalid_argument for bad weights, sizes that differ or lower > upper (or NaN).
  static Activation bounds(Eigen::VectorXd weights, Eigen::VectorXd lower, Eigen::VectorXd upper);

  Kind kind() const { return kind_; }
  int size() const { return static_cast<int>(weights_.size()); }
  const Eigen::VectorXd& weights() const { return weights_; }
  const Eigen::VectorXd& lower() const { return lower_; }  ///< bounds only
  const Eigen::VectorXd& upper() const { return upper_; }  ///< bounds only

  /// a(r) (r of size()), and into g and h (pre-sized, size()) when given. No allocation.
  double evaluate(const Eigen::VectorXd& r, Eigen::VectorXd* g = nullptr, Eigen::VectorXd* h = nullptr) const;

 private:
  Activation(Kind kind, Eigen::VectorXd weights, Eigen::VectorXd lower, Eigen::VectorXd upper);
  Kind kind_;
  Eigen::VectorXd weights_, lower_, upper_;
};

}  // namespace glissade
