#include "glissade/problem/cost_term.hpp"

namespace glissade {

bool active(const std::vector<TimeWindow>& windows, double t) {
  constexpr double eps = 1e-9;  // [s]
  if (windows.empty()) return true;
  for (const TimeWindow& w : windows)
    if (t >= w.start - eps && t < w.end - eps) return true;
  return false;
}

StageNeeds& StageNeeds::operator|=(const StageNeeds& o) {
  contactKinematics = contactKinematics || o.contactKinematics;
  contactVelocities = contactVelocities || o.contactVelocities;
  contactFrames = contactFrames || o.contactFrames;
  stepContactDerivatives = stepContactDerivatives || o.stepContactDerivatives;
  return *this;
}

StageKinematics::StageKinematics(const Model& model)
    : data(model.createData()),
      contactVelocity(Eigen::VectorXd::Zero(3 * model.ncontacts())),
      frames(model.ncontacts()) {}

CostTermData::CostTermData(int nr, int ndx, int nu)
    : r(Eigen::VectorXd::Zero(nr)), Rx(Eigen::MatrixXd::Zero(nr, ndx)), Ru(Eigen::MatrixXd::Zero(nr, nu)) {
  columns.reserve(ndx + nu);
}

std::unique_ptr<CostTermData> CostTerm::createData(const Model& model) const {
  return std::make_unique<CostTermData>(residualSize(), 2 * model.nv(), model.nu());
}

void CostTerm::addGaussNewton(const StagePoint& point, CostTermData& d, const Eigen::VectorXd& g,
                              const Eigen::VectorXd& h, CostDerivatives& out) const {
  jacobians(point, d);
  const int nr = static_cast<int>(d.r.size()), ndx = static_cast<int>(d.Rx.cols());
  const int nu = dependsOnControl() ? static_cast<int>(d.Ru.cols()) : 0;
  // Columns of [Rx Ru] with a non-zero entry: index c < ndx is a state column, ndx + j control j.
  d.columns.clear();
  for (int c = 0; c < ndx; ++c)
    if (!d.Rx.col(c).isZero(0.0)) d.columns.push_back(c);
  for (int j = 0; j < nu; ++j)
    if (!d.Ru.col(j).isZero(0.0)) d.columns.push_back(ndx + j);
  auto column = [&](int c) { return c < ndx ? d.Rx.col(c) : d.Ru.col(c - ndx); };
  const int k = static_cast<int>(d.columns.size());
  for (int a = 0; a < k; ++a) {
    const int ca = d.columns[a];
    const auto Ja = column(ca);
    const double gradient = Ja.dot(g);
    if (ca < ndx)
      out.lx[ca] += gradient;
    else
      out.lu[ca - ndx] += gradient;
    for (int b = 0; b <= a; ++b) {
      const int cb = d.columns[b];
      double hessian = 0.0;
      for (int r = 0; r < nr; ++r) hessian += Ja[r] * h[r] * column(cb)[r];
      // ca >= cb: (state, state), (control, state) or (control, control).
      if (ca < ndx) {
        out.lxx(ca, cb) += hessian;
        if (ca != cb) out.lxx(cb, ca) += hessian;
      } else if (cb < ndx) {
        out.lux(ca - ndx, cb) += hessian;
      } else {
        out.luu(ca - ndx, cb - ndx) += hessian;
        if (ca != cb) out.luu(cb - ndx, ca - ndx) += hessian;
      }
    }
  }
}

}  // namespace glissade
