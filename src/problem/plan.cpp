#include "glissade/problem/plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "glissade/contact/ground.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/model/data.hpp"
#include "glissade/model/state.hpp"

namespace glissade {

const char* toString(ContactMode mode) {
  switch (mode) {
    case ContactMode::Open: return "open";
    case ContactMode::Stick: return "stick";
    case ContactMode::Slip: return "slip";
  }
  return "unknown";
}

namespace {

Matrix3X contactCentres(const Model& model, Data& data, const Eigen::VectorXd& q) {
  forwardKinematics(model, data, q);
  contactKinematics(model, data);
  return data.contactPosition;
}

double heading(const Eigen::VectorXd& q) {
  const Mat3 R = baseRotation(q);
  return std::atan2(R(1, 0), R(0, 0));
}

/// Normal and tangential parts of a world vector for the unit normal n.
double normalPart(const Vec3& a, const Vec3& n) { return a.dot(n); }
Vec3 tangentialPart(const Vec3& a, const Vec3& n) { return a - a.dot(n) * n; }

}  // namespace

ContactMode contactMode(const Vec3& force, const Vec3& velocity, const Vec3& normal, std::optional<ContactRegime> regime,
                        double openForce, const ContactClassification& classification) {
  if (normalPart(force, normal) < openForce) return ContactMode::Open;
  const double speed = tangentialPart(velocity, normal).norm();
  if (!regime) return speed >= classification.slipSpeed ? ContactMode::Slip : ContactMode::Stick;
  if (*regime == ContactRegime::Slide || (*regime == ContactRegime::Boundary && speed >= classification.slipSpeed))
    return ContactMode::Slip;
  return ContactMode::Stick;
}

int firstNonFiniteStep(const Plan& plan) {
  const auto bad = [](const auto& values, std::size_t n) { return n < values.size() && !values[n].allFinite(); };
  const std::size_t knots = plan.q.size();
  for (std::size_t n = 0; n < knots; ++n)
    if (bad(plan.q, n) || bad(plan.v, n) || bad(plan.u, n) || bad(plan.control, n) || bad(plan.contactPositions, n) ||
        bad(plan.contactForces, n) || bad(plan.contactVelocities, n) || bad(plan.contactNormals, n) || bad(plan.gaps, n) ||
        bad(plan.friction, n) || bad(plan.feedback, n))
      return static_cast<int>(n);
  return -1;
}

Plan rolloutPlan(const Stepper& stepper, const Eigen::VectorXd& x0, const std::vector<Eigen::VectorXd>& controls,
                 const ContactClassification& classification, std::span<const Eigen::MatrixXd> gains) {
  if (!gains.empty() && gains.size() != controls.size())
    throw std::invalid_argument("rolloutPlan: one gain per control, or none");
  const Model& model = stepper.model();
  const int nq = model.nq(), nv = model.nv(), nf = model.ncontacts();
  const double dt = stepper.options().dt;
  const double openForce = classification.openForceFraction * model.totalMass() * model.gravity().norm();
  StepperData data = stepper.createData();
  Data kinematics = model.createData();
  Plan plan;
  plan.dt = dt;
  plan.contact = stepper.options().contact;
  Eigen::VectorXd x = x0, next(x0.size());
  plan.q.push_back(x.head(nq));
  plan.v.push_back(x.tail(nv));
  plan.contactPositions.push_back(contactCentres(model, kinematics, x.head(nq)));
  for (std::size_t n = 0; n < controls.size(); ++n) {
    const Eigen::VectorXd& u = controls[n];
    plan.status.push_back(stepper.step(data, x, u, next));
    if (!gains.empty()) plan.feedback.push_back(data.saturationSlope.asDiagonal() * gains[n]);
    x = next;
    plan.q.push_back(x.head(nq));
    plan.v.push_back(x.tail(nv));
    plan.contactPositions.push_back(contactCentres(model, kinematics, x.head(nq)));
    plan.u.push_back(data.appliedTorque);
    plan.control.push_back(u);
    Matrix3X forces(3, nf), velocities(3, nf), normals(3, nf);
    std::vector<ContactMode> modes(nf);
    for (int i = 0; i < nf; ++i) {
      const ContactState& c = data.contacts[i];
      forces.col(i) = c.impulse / dt;
      velocities.col(i) = c.velocity;
      normals.col(i) = c.normal;
      modes[i] = contactMode(forces.col(i), c.velocity, c.normal, c.regime.regime, openForce, classification);
    }
    plan.contactForces.push_back(forces);
    plan.contactVelocities.push_back(velocities);
    plan.contactNormals.push_back(normals);
    plan.gaps.push_back(data.gaps);
    plan.friction.push_back(data.mu);
    plan.modes.push_back(std::move(modes));
  }
  return plan;
}

PlanMetrics computeMetrics(const Model& model, const Plan& plan, const ContactClassification& classification) {
  const int nf = model.ncontacts(), N = plan.knots();
  const double weight = model.totalMass() * model.gravity().norm();
  PlanMetrics m;
  m.liftOffCount.assign(nf, 0);
  m.maxClearance.assign(nf, 0.0);
  m.slipDistance.assign(nf, 0.0);
  m.baseDisplacement = plan.q.back().head<3>() - plan.q.front().head<3>();
  double yaw = heading(plan.q.back()) - heading(plan.q.front());
  yaw = std::remainder(yaw, 2.0 * std::numbers::pi);
  m.baseYaw = yaw * 180.0 / std::numbers::pi;

  Data data = model.createData();
  std::vector<int> openSince(nf, -1);
  std::vector<double> openClearance(nf, 0.0);
  int flight = 0;
  for (int n = 0; n < N; ++n) {
    bool allOpen = true;
    double normalSum = 0.0;
    Eigen::Vector2d cop = Eigen::Vector2d::Zero();
    for (int i = 0; i < nf; ++i) {
      const Vec3 F = plan.contactForces[n].col(i), normal = plan.contactNormals[n].col(i);
      const double Fn = normalPart(F, normal);
      const double gap = plan.gaps[n][i];
      const double speed = tangentialPart(plan.contactVelocities[n].col(i), normal).norm();
      m.maxClearance[i] = std::max(m.maxClearance[i], gap);
      m.maxPenetration = std::max(m.maxPenetration, -gap);
      m.maxConeViolation = std::max(m.maxConeViolation, tangentialPart(F, normal).norm() - plan.friction[n][i] * Fn);
      const bool open = plan.modes[n][i] == ContactMode::Open;
      if (open) {
        if (openSince[i] < 0) {
          openSince[i] = n;
          openClearance[i] = gap;
        }
        openClearance[i] = std::max(openClearance[i], gap);
      }
      if ((!open || n == N - 1) && openSince[i] >= 0) {  // an open interval ends
        if (openClearance[i] > classification.liftOffGap) {
          m.liftOffs.push_back({i, openSince[i] * plan.dt, (open ? n + 1 : n) * plan.dt, openClearance[i]});
          ++m.liftOffCount[i];
        }
        openSince[i] = -1;
      }
      if (!open) {
        allOpen = false;
        ++m.loadedFootSteps;
        m.slidingFootSteps += plan.modes[n][i] == ContactMode::Slip;
        m.slipDistance[i] += speed * plan.dt;
        if (Fn > 0.1 * weight && speed > 0.01) m.loadedSlipDistance += speed * plan.dt;
        normalSum += Fn;
        cop += Fn * plan.contactPositions[n + 1].col(i).head<2>();
      }
    }
    flight = allOpen ? flight + 1 : 0;
    m.longestFlight = std::max(m.longestFlight, flight);
    if (normalSum > 0.0) {
      forwardKinematics(model, data, plan.q[n + 1]);
      Vec3 com = Vec3::Zero();
      for (int b = 0; b < model.nbodies(); ++b) com += model.body(b).inertia.mass * data.oMi[b].apply(model.body(b).inertia.com);
      com /= model.totalMass();
      m.comCopDeviation += (com.head<2>() - cop / normalSum).norm() * plan.dt;
    }
  }
  m.maxConeViolation = std::max(m.maxConeViolation, 0.0);
  for (double s : m.slipDistance) m.totalSlipDistance += s;
  return m;
}

}  // namespace glissade
