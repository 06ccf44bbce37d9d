#include "glissade/sim/mujoco_plant.hpp"

#include <algorithm>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "glissade/sim/mujoco_state.hpp"

namespace glissade {

namespace {

int breakdownWarnings(const mjData* d) {
  return d->warning[mjWARN_BADQACC].number + d->warning[mjWARN_BADQVEL].number + d->warning[mjWARN_BADQPOS].number;
}

}  // namespace

MjcfOptions plantMjcfOptions(const ContactOptions& contact, double controlPeriod, const MujocoPlantSettings& settings) {
  if (!(controlPeriod > 0.0)) throw std::invalid_argument("MujocoPlant: the control period must be > 0 s");
  if (settings.substeps < 1) throw std::invalid_argument("MujocoPlantSettings: substeps must be >= 1");
  MjcfOptions o;
  o.timestep = controlPeriod / settings.substeps;
  if (!contact.ground) throw std::invalid_argument("MujocoPlant: no ground");
  o.friction = contact.mu;
  o.ground = contact.ground->geometry();
  o.ellipticCones = true;
  o.contact = settings.contact;
  o.solverIterations = settings.solverIterations;
  o.solverTolerance = settings.solverTolerance;
  o.noslipIterations = settings.noslipIterations;
  return o;
}

MujocoPlant::MujocoPlant(const Model& model, const ContactOptions& contact, double controlPeriod,
                         const MujocoPlantSettings& settings)
    : model_(model),
      controlPeriod_(controlPeriod),
      substeps_(settings.substeps),
      mujoco_(compileMjcf(model, plantMjcfOptions(contact, controlPeriod, settings), model.name() + "_plant.xml")),
      x_(model.nq() + model.nv()),
      contactForces_(Matrix3X::Zero(3, model.ncontacts())) {
  for (const ContactPoint& point : model.contacts()) {
    const int id = mj_name2id(mujoco_.model(), mjOBJ_GEOM, point.name.c_str());
    if (id < 0) throw std::logic_error("MujocoPlant: the generated MJCF has no geom '" + point.name + "'");
    contactGeoms_.push_back(id);
  }
  baseBody_ = mj_name2id(mujoco_.model(), mjOBJ_BODY, model.body(0).name.c_str());
  if (baseBody_ < 1) throw std::logic_error("MujocoPlant: the generated MJCF has no body '" + model.body(0).name + "'");
  Eigen::VectorXd x0(model.nq() + model.nv());
  x0 << model.qNominal(), Eigen::VectorXd::Zero(model.nv());
  reset(x0);
}

double MujocoPlant::timestep() const { return mujoco_.model()->opt.timestep; }
double MujocoPlant::time() const { return mujoco_.data()->time; }

void MujocoPlant::reset(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != model_.nq() + model_.nv()) throw std::invalid_argument("MujocoPlant::reset: x has the wrong size");
  const mjModel* m = mujoco_.model();
  mjData* d = mujoco_.data();
  mj_resetData(m, d);
  const int nq = model_.nq(), nv = model_.nv();
  Eigen::Map<Eigen::VectorXd> qpos(d->qpos, nq), qvel(d->qvel, nv);
  toMujocoConfiguration(model_, x.head(nq), qpos);
  toMujocoVelocity(model_, x.head(nq), x.tail(nv), qvel);
  mj_forward(m, d);  // mj_resetData also cleared xfrc_applied
  warnings_ = breakdownWarnings(d);
  contactForces_.setZero();
  readState();
}

void MujocoPlant::setBaseForce(const Vec3& force) {
  // Row b of xfrc_applied: force (3) then torque (3), world frame, at the COM of body b.
  Eigen::Map<Eigen::Matrix<double, 6, 1>> wrench(mujoco_.data()->xfrc_applied + 6 * baseBody_);
  wrench << force, Vec3::Zero();
}

bool MujocoPlant::advance(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  const mjModel* m = mujoco_.model();
  mjData* d = mujoco_.data();
  Eigen::Map<Eigen::VectorXd>(d->ctrl, model_.nu()) = tau;
  contactForces_.setZero();
  for (int s = 0; s < substeps_; ++s) {
    mj_step(m, d);  // the contacts of d are those of the state the step started from
    if (breakdownWarnings(d) != warnings_) return false;
    accumulateContactForces();
  }
  contactForces_ /= substeps_;
  readState();
  return x_.allFinite();
}

void MujocoPlant::readState() {
  const mjData* d = mujoco_.data();
  const int nq = model_.nq(), nv = model_.nv();
  fromMujocoConfiguration(model_, Eigen::Map<const Eigen::VectorXd>(d->qpos, nq), x_.head(nq));
  fromMujocoVelocity(model_, x_.head(nq), Eigen::Map<const Eigen::VectorXd>(d->qvel, nv), x_.tail(nv));
}

void MujocoPlant::accumulateContactForces() {
  const mjModel* m = mujoco_.model();
  const mjData* d = mujoco_.data();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    // The contact frame's first row is the normal from geom1 to geom2; the force is geom1's on geom2.
    double sign = 1.0;
    auto hit = std::find(contactGeoms_.begin(), contactGeoms_.end(), c.geom2);
    if (hit == contactGeoms_.end()) {
      hit = std::find(contactGeoms_.begin(), contactGeoms_.end(), c.geom1);
      sign = -1.0;
    }
    if (hit == contactGeoms_.end()) continue;
    mjtNum local[6];
    mj_contactForce(m, d, i, local);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(c.frame);
    contactForces_.col(hit - contactGeoms_.begin()) += sign * (frame.transpose() * Vec3(local[0], local[1], local[2]));
  }
}

double MujocoPlant::maxPenetration() const {
  const mjData* d = mujoco_.data();
  double depth = 0.0;
  for (int i = 0; i < d->ncon; ++i) depth = std::max(depth, -d->contact[i].dist);
  return depth;
}

}  // namespace glissade
