#include "glissade/sim/check_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "glissade/dynamics/crba.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/dynamics/rnea.hpp"
#include "glissade/model/data.hpp"
#include "glissade/model/state.hpp"
#include "glissade/sim/mjcf.hpp"
#include "glissade/sim/mujoco_state.hpp"

namespace glissade {

namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void validate(const CheckModelOptions& o) {
  if (o.samples < 1) throw std::invalid_argument("CheckModelOptions: samples must be >= 1");
  if (!(o.tolerance >= 0.0)) throw std::invalid_argument("CheckModelOptions: tolerance must be >= 0");
}

[[noreturn]] void mismatch(const Model& model, const std::string& what) {
  throw std::invalid_argument("MuJoCo model does not have the structure of model '" + model.name() + "': " + what);
}

// Checks that MuJoCo's qpos / qvel follow glissade's q / v order and returns the site id of
// every contact point.
std::vector<int> contactSites(const Model& model, const mjModel* m) {
  if (m->nq != model.nq() || m->nv != model.nv())
    mismatch(model, "nq = " + std::to_string(m->nq) + ", nv = " + std::to_string(m->nv) + ", expected " +
                        std::to_string(model.nq()) + ", " + std::to_string(model.nv()));
  if (m->njnt < 1 || m->jnt_type[0] != mjJNT_FREE || m->jnt_dofadr[0] != 0)
    mismatch(model, "the first joint must be a free joint at dof address 0");
  for (int j = 0; j < model.nu(); ++j) {
    const std::string& name = model.jointNames()[j];
    const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (id < 0) mismatch(model, "no joint '" + name + "'");
    const int type = model.body(j + 1).jointType == JointType::Revolute ? mjJNT_HINGE : mjJNT_SLIDE;
    if (m->jnt_type[id] != type) mismatch(model, "joint '" + name + "' has another type");
    if (m->jnt_qposadr[id] != 7 + j || m->jnt_dofadr[id] != 6 + j)
      mismatch(model, "joint '" + name + "' is at qpos address " + std::to_string(m->jnt_qposadr[id]) +
                          " / dof address " + std::to_string(m->jnt_dofadr[id]) + ", expected " +
                          std::to_string(7 + j) + " / " + std::to_string(6 + j));
  }
  std::vector<int> sites;
  for (const ContactPoint& point : model.contacts()) {
    const int id = mj_name2id(m, mjOBJ_SITE, point.name.c_str());
    if (id < 0) mismatch(model, "no site '" + point.name + "'");
    sites.push_back(id);
  }
  return sites;
}

// max |A - B| / max(max |B|, 1); infinite when either has a non-finite entry.
double relativeError(const Eigen::Ref<const Eigen::MatrixXd>& ours, const Eigen::Ref<const Eigen::MatrixXd>& mujoco) {
  if (!ours.allFinite() || !mujoco.allFinite()) return std::numeric_limits<double>::infinity();
  if (ours.size() == 0) return 0.0;
  return (ours - mujoco).cwiseAbs().maxCoeff() / std::max(mujoco.cwiseAbs().maxCoeff(), 1.0);
}

void record(WorstError& worst, double error, int sample) {
  if (worst.sample < 0 || error > worst.relative) worst = {error, sample};
}

}  // namespace

std::string_view checkedQuantityKey(CheckedQuantity quantity) {
  switch (quantity) {
    case CheckedQuantity::MassMatrix: return "mass_matrix";
    case CheckedQuantity::BiasForces: return "bias_forces";
    case CheckedQuantity::ContactPositions: return "contact_positions";
    case CheckedQuantity::ContactJacobians: return "contact_jacobians";
  }
  return "";
}

std::string_view checkedQuantityLabel(CheckedQuantity quantity) {
  switch (quantity) {
    case CheckedQuantity::MassMatrix: return "mass matrix";
    case CheckedQuantity::BiasForces: return "bias forces";
    case CheckedQuantity::ContactPositions: return "contact positions";
    case CheckedQuantity::ContactJacobians: return "contact Jacobians";
  }
  return "";
}

bool CheckModelReport::passed() const {
  for (int k = 0; k < kCheckedQuantityCount; ++k)
    if (!passed(static_cast<CheckedQuantity>(k))) return false;
  return true;
}

CheckModelReport checkModel(const Model& model, const CheckModelOptions& options) {
  validate(options);
  MujocoModel mujoco = MujocoModel::fromXml(toMjcf(model), model.name() + ".xml");
  return compareWithMujoco(model, mujoco, options);
}

CheckModelReport compareWithMujoco(const Model& model, MujocoModel& mujoco, const CheckModelOptions& options) {
  validate(options);
  const mjModel* m = mujoco.model();
  mjData* d = mujoco.data();
  const std::vector<int> sites = contactSites(model, m);
  const int nv = model.nv(), nf = model.ncontacts();

  Data data = model.createData();
  RowMajorMatrix massMujoco(nv, nv), siteJacobian(3, nv);
  Eigen::MatrixXd mass(nv, nv), contactJacobian(3 * nf, nv);
  Matrix3X contactPosition(3, nf);
  Eigen::VectorXd bias(nv), biasOurs(nv), v(nv);
  Eigen::Map<Eigen::VectorXd> qpos(d->qpos, m->nq), qvel(d->qvel, nv);
  const Eigen::Map<const Eigen::VectorXd> biasMujoco(d->qfrc_bias, nv);

  CheckModelReport report{model.name(), options, {}};
  auto worst = [&](CheckedQuantity q) -> WorstError& { return report.worst[static_cast<int>(q)]; };
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int s = 0; s < options.samples; ++s) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    for (int k = 0; k < nv; ++k) v[k] = normal(rng);

    toMujocoConfiguration(model, q, qpos);
    toMujocoVelocity(model, q, v, qvel);
    mj_fwdPosition(m, d);
    mj_fwdVelocity(m, d);

    // Into glissade's coordinates, qvel = T v with T = blkdiag(R, I, I).
    const Mat3 R = baseRotation(q);
    mj_fullM(m, massMujoco.data(), d->qM);
    mass = massMujoco;                                  // M = T^T M_mj T
    mass.leftCols<3>() = mass.leftCols<3>() * R;
    mass.topRows<3>() = R.transpose() * mass.topRows<3>();
    const Vec3 frameRate = R * v.segment<3>(3).cross(v.head<3>());  // (dT/dt v)_lin = R [w_B]x v_B
    bias = biasMujoco + massMujoco.leftCols<3>() * frameRate;    // h = T^T (c_mj + M_mj dT/dt v)
    bias.head<3>() = R.transpose() * bias.head<3>();
    for (int f = 0; f < nf; ++f) {
      contactPosition.col(f) = Eigen::Map<const Vec3>(d->site_xpos + 3 * sites[f]);
      mj_jacSite(m, d, siteJacobian.data(), nullptr, sites[f]);
      contactJacobian.middleRows<3>(3 * f) = siteJacobian;  // J = J_mj T
      contactJacobian.block<3, 3>(3 * f, 0) = siteJacobian.leftCols<3>() * R;
    }

    forwardKinematics(model, data, q);
    contactKinematics(model, data);
    crba(model, data);
    nonlinearEffects(model, data, v, biasOurs);

    record(worst(CheckedQuantity::MassMatrix), relativeError(data.M, mass), s);
    record(worst(CheckedQuantity::BiasForces), relativeError(biasOurs, bias), s);
    record(worst(CheckedQuantity::ContactPositions), relativeError(data.contactPosition, contactPosition), s);
    record(worst(CheckedQuantity::ContactJacobians), relativeError(data.contactJacobian, contactJacobian), s);
  }
  return report;
}

std::string toJson(const CheckModelReport& report) {
  nlohmann::json quantities = nlohmann::json::object();
  for (int k = 0; k < kCheckedQuantityCount; ++k) {
    const auto q = static_cast<CheckedQuantity>(k);
    const WorstError& w = report[q];
    quantities[std::string(checkedQuantityKey(q))] = {
        {"worst_relative_error", std::isfinite(w.relative) ? nlohmann::json(w.relative) : nlohmann::json()},
        {"sample", w.sample},
        {"passed", report.passed(q)}};
  }
  const nlohmann::json j = {{"model", report.model},
                            {"samples", report.options.samples},
                            {"seed", report.options.seed},
                            {"tolerance", report.options.tolerance},
                            {"mujoco_version", mujocoVersion()},
                            {"passed", report.passed()},
                            {"relative_error", "max|A-B| / max(max|B|, 1), B = MuJoCo"},
                            {"quantities", quantities}};
  return j.dump(2) + "\n";
}

}  // namespace glissade
