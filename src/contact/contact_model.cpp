#include "glissade/contact/contact_model.hpp"

#include <cmath>

namespace glissade {

const char* invalidConeQpOption(const ConeQpOptions& o) {
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0)) return "qp.tolerance must be in (0, 1)";
  if (o.maxIterations < 1) return "qp.maxIterations must be >= 1";
  if (o.maxNewtonIterations < 0) return "qp.maxNewtonIterations must be >= 0";
  if (!(o.polishThreshold > 0.0 && o.polishThreshold < 1.0)) {
    return "qp.polishThreshold must be in (0, 1)";
  }
  if (o.maxCoulombIterations < 0) return "qp.maxCoulombIterations must be >= 0";
  if (o.maxFixedPointIterations < 0) return "qp.maxFixedPointIterations must be >= 0";
  return nullptr;
}

const char* invalidContactOption(const ContactOptions& o) {
  if (!(std::isfinite(o.mu) && o.mu > 0.0)) return "mu must be finite and > 0";
  if (!std::isfinite(o.c1)) return "c1 must be finite";
  if (!(std::isfinite(o.c2) && o.c2 >= 0.0)) return "c2 must be finite and >= 0";
  if (!(std::isfinite(o.c3) && o.c3 > 0.0)) return "c3 must be finite and > 0";
  if (!o.ground) return "ground must be set";
  if (o.friction != FrictionModel::Relaxed && o.friction != FrictionModel::Coulomb) {
    return "friction must be Relaxed or Coulomb";
  }
  return invalidConeQpOption(o.qp);
}

ValueAndDerivative complementarityCorrection(double gap, const ContactOptions& o) {
  const double th = std::tanh(o.c2 * gap);
  const double value = std::exp(o.c1 * th) / o.c3;
  // d/dd exp(c1 tanh(c2 d)) = exp(...) c1 c2 (1 - tanh^2)
  return {value, value * o.c1 * o.c2 * (1.0 - th * th)};
}

ValueAndDerivative driftCompensation(double gap, double dt, const ContactOptions& o) {
  if (!o.driftCompensation || !(gap < 0.0)) return {0.0, 0.0};
  return {gap / dt, 1.0 / dt};
}

double restingGap(double impulse, double dt, const ContactOptions& o) {
  if (!o.driftCompensation || !(impulse > 0.0) || !(dt > 0.0) || !(o.c1 >= 0.0) || !std::isfinite(impulse) ||
      !std::isfinite(dt))
    return 0.0;
  // h(d) = d + dt f C(d) is increasing; h(0) > 0 and, as C(d) <= C(0) for d <= 0, h(-dt f C(0)) <= 0.
  const auto h = [&](double d) { return d + dt * impulse * complementarityCorrection(d, o).value; };
  double lo = -dt * impulse * complementarityCorrection(0.0, o).value, hi = 0.0;
  for (int i = 0; i < 200; ++i) {  // bisection to the last bit (about 60 halvings)
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    (h(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

void addContactTerms(const Eigen::Ref<const Eigen::VectorXd>& gaps, double dt,
                     const ContactOptions& o, Eigen::Ref<Eigen::MatrixXd> G,
                     Eigen::Ref<Eigen::VectorXd> c) {
  for (Eigen::Index i = 0; i < gaps.size(); ++i) {
    const Eigen::Index k = 3 * i + 2;  // normal row
    G(k, k) += complementarityCorrection(gaps[i], o).value;
    c[k] += driftCompensation(gaps[i], dt, o).value;
  }
}

}  // namespace glissade
