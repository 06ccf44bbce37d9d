#include "glissade/model/model.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "glissade/model/data.hpp"

namespace glissade {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

void checkInertia(const BodySpec& b) {
  const Inertia& I = b.inertia;
  if (!(I.mass > 0.0) || !std::isfinite(I.mass)) {
    std::ostringstream os;
    os << "link '" << b.name << "': mass must be positive, got " << I.mass;
    fail(os.str());
  }
  if (!I.com.allFinite() || !I.inertiaCom.allFinite()) fail("link '" + b.name + "': inertia has non-finite entries");
  if ((I.inertiaCom - I.inertiaCom.transpose()).norm() > 1e-9 * (1.0 + I.inertiaCom.norm()))
    fail("link '" + b.name + "': rotational inertia must be symmetric");
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(I.inertiaCom);
  if (!(eig.eigenvalues().minCoeff() > 0.0)) {
    std::ostringstream os;
    os << "link '" << b.name << "': rotational inertia must be positive definite (smallest eigenvalue "
       << eig.eigenvalues().minCoeff() << ")";
    fail(os.str());
  }
}

}  // namespace

Model Model::build(ModelSpec spec) {
  const int nb = static_cast<int>(spec.bodies.size());
  if (nb == 0) fail("model '" + spec.name + "' has no bodies");
  if (spec.bodies[0].parent != -1) fail("body 0 ('" + spec.bodies[0].name + "') must be the floating base (parent -1)");
  for (int i = 1; i < nb; ++i) {
    const BodySpec& b = spec.bodies[i];
    if (b.parent < 0 || b.parent >= i)
      fail("body '" + b.name + "': parent index must refer to an earlier body");
    if (std::abs(b.axis.norm() - 1.0) > 1e-9) fail("joint '" + b.jointName + "': axis must be a unit vector");
    if ((b.placement.R.transpose() * b.placement.R - Mat3::Identity()).norm() > 1e-9 ||
        b.placement.R.determinant() < 0.0)
      fail("joint '" + b.jointName + "': placement rotation is not a rotation matrix");
  }
  for (const BodySpec& b : spec.bodies) checkInertia(b);

  // Depth-first pre-order, children in their given order.
  std::vector<std::vector<int>> children(nb);
  for (int i = 1; i < nb; ++i) children[spec.bodies[i].parent].push_back(i);
  std::vector<int> order;  // new index -> old index
  order.reserve(nb);
  std::function<void(int)> visit = [&](int i) {
    order.push_back(i);
    for (int c : children[i]) visit(c);
  };
  visit(0);
  std::vector<int> newIndex(nb);
  for (int k = 0; k < nb; ++k) newIndex[order[k]] = k;

  const int nu = nb - 1;
  Model m;
  m.name_ = spec.name;
  m.nv_ = 6 + nu;
  m.nq_ = 7 + nu;
  m.gravity_ = spec.gravity;
  m.locked_ = spec.locked;
  m.bodies_.resize(nb);
  for (int k = 0; k < nb; ++k) {
    m.bodies_[k] = spec.bodies[order[k]];
    if (k > 0) m.bodies_[k].parent = newIndex[m.bodies_[k].parent];
  }

  auto checkSize = [&](const Eigen::VectorXd& v, int n, const char* what) {
    if (v.size() != n) {
      std::ostringstream os;
      os << "model '" << spec.name << "': " << what << " has " << v.size() << " entries, expected " << n;
      fail(os.str());
    }
  };
  checkSize(spec.effortLimit, nu, "effort limit");
  checkSize(spec.velocityLimit, nu, "velocity limit");
  checkSize(spec.positionLower, nu, "lower position limit");
  checkSize(spec.positionUpper, nu, "upper position limit");
  checkSize(spec.qNominal, m.nq_, "nominal configuration");
  // Per-joint vectors follow the joints' v order; permute them with the bodies.
  auto permute = [&](const Eigen::VectorXd& v) {
    Eigen::VectorXd out(nu);
    for (int k = 1; k < nb; ++k) out[k - 1] = v[order[k] - 1];
    return out;
  };
  m.effortLimit_ = permute(spec.effortLimit);
  m.velocityLimit_ = permute(spec.velocityLimit);
  m.positionLower_ = permute(spec.positionLower);
  m.positionUpper_ = permute(spec.positionUpper);
  m.qNominal_ = spec.qNominal;
  m.qNominal_.tail(nu) = permute(spec.qNominal.tail(nu));
  if (std::abs(m.qNominal_.segment<4>(3).norm() - 1.0) > 1e-6)
    fail("model '" + spec.name + "': nominal base quaternion must have unit norm");
  for (int j = 0; j < nu; ++j) {
    const std::string& jn = m.bodies_[j + 1].jointName;
    if (!(m.effortLimit_[j] > 0.0)) fail("joint '" + jn + "': effort limit must be positive");
    if (!(m.velocityLimit_[j] > 0.0)) fail("joint '" + jn + "': velocity limit must be positive");
    if (!(m.positionLower_[j] <= m.positionUpper_[j])) fail("joint '" + jn + "': lower limit exceeds upper limit");
  }

  m.contacts_ = spec.contacts;
  for (std::size_t c = 0; c < m.contacts_.size(); ++c) {
    ContactPoint& f = m.contacts_[c];
    if (f.body < 0 || f.body >= nb) fail("contact point '" + f.name + "': body index out of range");
    if (!(f.radius >= 0.0)) fail("contact point '" + f.name + "': radius must be non-negative");
    if (!f.offset.allFinite()) fail("contact point '" + f.name + "': offset must be finite");
    for (std::size_t o = 0; o < c; ++o)
      if (m.contacts_[o].name == f.name) fail("contact point '" + f.name + "': name used twice");
    f.body = newIndex[f.body];
  }

  m.subtreeSize_.assign(nb, 1);
  for (int i = nb - 1; i > 0; --i) m.subtreeSize_[m.bodies_[i].parent] += m.subtreeSize_[i];
  m.dofParent_.resize(m.nv_);
  for (int k = 0; k < 6; ++k) m.dofParent_[k] = k - 1;
  for (int i = 1; i < nb; ++i) m.dofParent_[velocityIndex(i)] = i == 1 || m.bodies_[i].parent == 0 ? 5 : velocityIndex(m.bodies_[i].parent);
  m.supportDofs_.resize(nb);
  m.supportDofs_[0] = {0, 1, 2, 3, 4, 5};
  for (int i = 1; i < nb; ++i) {
    m.supportDofs_[i] = m.supportDofs_[m.bodies_[i].parent];
    m.supportDofs_[i].push_back(velocityIndex(i));
  }
  m.totalMass_ = 0.0;
  for (const BodySpec& b : m.bodies_) m.totalMass_ += b.inertia.mass;
  // Chain lengths from the base, parents first (depth-first order).
  std::vector<double> chain(nb, 0.0);
  for (int i = 1; i < nb; ++i) {
    const int j = i - 1;
    const double travel = m.bodies_[i].jointType == JointType::Prismatic
                              ? std::max(std::abs(m.positionLower_[j]), std::abs(m.positionUpper_[j]))
                              : 0.0;
    chain[i] = chain[m.bodies_[i].parent] + m.bodies_[i].placement.p.norm() + (std::isfinite(travel) ? travel : 0.0);
  }
  m.reach_ = *std::max_element(chain.begin(), chain.end());
  for (const ContactPoint& f : m.contacts_) m.reach_ = std::max(m.reach_, chain[f.body] + f.offset.norm());
  m.jointNames_.clear();
  for (int i = 1; i < nb; ++i) m.jointNames_.push_back(m.bodies_[i].jointName);
  return m;
}

int Model::jointIndex(const std::string& name) const {
  for (int j = 0; j < nu(); ++j)
    if (jointNames_[j] == name) return j;
  return -1;
}

int Model::contactIndex(const std::string& name) const {
  for (int c = 0; c < ncontacts(); ++c)
    if (contacts_[c].name == name) return c;
  return -1;
}

int Model::bodyIndex(const std::string& name) const {
  for (int i = 0; i < nbodies(); ++i)
    if (bodies_[i].name == name) return i;
  return -1;
}

Data Model::createData() const {
  const int nb = nbodies(), nf = ncontacts(), n = nv_;
  Data d;
  d.ancestorStart.assign(1, 0);
  for (int k = 0; k < 6; ++k) {
    for (int a = 0; a < k; ++a) d.ancestors.push_back(a);
    d.ancestorStart.push_back(static_cast<int>(d.ancestors.size()));
  }
  for (int i = 1; i < nb; ++i) {  // a joint's ancestors: the support of its body but itself
    d.ancestors.insert(d.ancestors.end(), supportDofs_[i].begin(), supportDofs_[i].end() - 1);
    d.ancestorStart.push_back(static_cast<int>(d.ancestors.size()));
  }
  d.liMi.assign(nb, SE3::Identity());
  d.oMi.assign(nb, SE3::Identity());
  d.J = Matrix6X::Zero(6, n);
  d.oI.assign(nb, Mat6::Zero());
  d.contactPosition = Matrix3X::Zero(3, nf);
  d.contactJacobian = Eigen::MatrixXd::Zero(3 * nf, n);
  d.M = Eigen::MatrixXd::Zero(n, n);
  d.tau = Eigen::VectorXd::Zero(n);
  d.L = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d.ancestors.size()));
  d.D = Eigen::VectorXd::Zero(n);
  d.ov.assign(nb, Vec6::Zero());
  d.oa.assign(nb, Vec6::Zero());
  d.oh.assign(nb, Vec6::Zero());
  d.of.assign(nb, Vec6::Zero());
  d.oIc.assign(nb, Mat6::Zero());
  for (Matrix6X* m : {&d.dVdq, &d.dAdq, &d.dAdv, &d.dFdq, &d.dFdv, &d.dFda}) *m = Matrix6X::Zero(6, n);
  d.dIcJ = Matrix3X::Zero(3, n);
  d.oBc.assign(nb, Eigen::Matrix<double, 6, 3>::Zero());
  d.oCc.assign(nb, Eigen::Matrix<double, 6, 3>::Zero());
  d.dCcJ = Matrix3X::Zero(3, n);
  d.dtau_dq = Eigen::MatrixXd::Zero(n, n);
  d.dtau_dv = Eigen::MatrixXd::Zero(n, n);
  d.dContactVelocity_dq = Eigen::MatrixXd::Zero(3 * nf, n);
  d.dContactForce_dq = Eigen::MatrixXd::Zero(n, n);
  d.scratch = Eigen::VectorXd::Zero(n);
  return d;
}

}  // namespace glissade
