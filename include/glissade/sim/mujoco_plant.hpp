#pragma once
// The tracking plant: MuJoCo simulating a glissade Model on the planner's ground (sim/plant.hpp).
//
// The MuJoCo model is compileMjcf(model) (sim/mjcf.hpp: the same inertias, contact spheres, elliptic
// cones) with the ground's geometry (every plane, box and heightfield; the friction mu of `contact`
// and, inside the ground's friction patches, the patch's) and the contact settings below, which
// approach hard contact; the choices and their measured effect are in docs/tracking.md. MuJoCo's timestep is
// controlPeriod / substeps: one advance() holds the torques for `substeps` mj_step calls.
//
// Contact forces: the force of every contact between a contact sphere and the ground (mj_contactForce,
// brought from the contact frame to the world), averaged over the substeps of the period.
// Breakdown: MuJoCo resets its state when an acceleration, velocity or position becomes huge or
// non-finite and counts a warning; advance() returns false from the first such warning on.
#include <string>
#include <vector>

#include "glissade/contact/contact_model.hpp"
#include "glissade/model/model.hpp"
#include "glissade/sim/mjcf.hpp"
#include "glissade/sim/mujoco_model.hpp"
#include "glissade/sim/plant.hpp"

namespace glissade {

/// MuJoCo settings of the tracking plant that do not come from the plan (docs/tracking.md).
struct MujocoPlantSettings {
  int substeps = 10;              ///< MuJoCo steps per control period, >= 1 (400 Hz: timestep 0.25 ms)
  /// solref / solimp of the contact-ground contacts. timeConstant 0.5 ms: the smallest MuJoCo keeps at
  /// the default 0.25 ms step (it raises any value below 2 timesteps to 2 timesteps).
  ContactSoftness contact{0.0005, 1.0, 0.99, 0.99, 0.001, 0.5, 2.0};
  int solverIterations = 100;     ///< >= 1
  double solverTolerance = 1e-10; ///< >= 0
  int noslipIterations = 0;       ///< >= 0; 0: off
};

/// The MJCF options of the plant: `settings` plus the friction mu and the ground geometry of
/// `contact` (its primitives and friction patches) and timestep controlPeriod / substeps. Throws
/// std::invalid_argument for out-of-range values.
MjcfOptions plantMjcfOptions(const ContactOptions& contact, double controlPeriod, const MujocoPlantSettings& settings);

class MujocoPlant final : public Plant {
 public:
  /// A plant of `model` (which must outlive it) on the ground of `contact` with its friction
  /// coefficient mu, torques held for `controlPeriod` [s]. Starts at the model's nominal pose at
  /// rest. Throws std::invalid_argument for out-of-range settings and MujocoLoadError if MuJoCo
  /// rejects the model.
  MujocoPlant(const Model& model, const ContactOptions& contact, double controlPeriod,
              const MujocoPlantSettings& settings = {});

  double controlPeriod() const override { return controlPeriod_; }
  void reset(const Eigen::Ref<const Eigen::VectorXd>& x) override;
  void setBaseForce(const Vec3& force) override;
  bool advance(const Eigen::Ref<const Eigen::VectorXd>& tau) override;
  const Eigen::VectorXd& state() const override { return x_; }
  const Matrix3X& contactForces() const override { return contactForces_; }

  /// MuJoCo's time step [s].
  double timestep() const;
  /// Simulated time since the last reset [s].
  double time() const;
  /// Deepest penetration of a contact sphere into the ground [m] (>= 0), as of MuJoCo's last collision
  /// detection (the start of the last MuJoCo step).
  double maxPenetration() const;
  /// The underlying MuJoCo model and data (for inspection).
  const MujocoModel& mujoco() const { return mujoco_; }

 private:
  void readState();
  void accumulateContactForces();

  const Model& model_;
  double controlPeriod_;
  int substeps_;
  MujocoModel mujoco_;
  std::vector<int> contactGeoms_;  ///< MuJoCo geom id of every contact sphere
  int baseBody_ = 1;            ///< MuJoCo body id of the base
  int warnings_ = 0;            ///< MuJoCo's breakdown warnings at the last reset
  Eigen::VectorXd x_;
  Matrix3X contactForces_;
};

}  // namespace glissade
