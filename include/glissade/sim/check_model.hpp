#pragma once
// Our rigid-body dynamics against MuJoCo's on random states of the same robot.
//
// For each sample s = 0 .. samples-1: q = randomConfiguration(model, rng) (model/state.hpp) and v
// with independent standard normal entries [m/s, rad/s], rng = std::mt19937(seed). MuJoCo gets
// qpos / qvel = T(q) v (sim/mujoco_state.hpp) and its results are brought to glissade's velocity
// coordinates before comparing (never by loosening the tolerance). With qvel = T v, T(q) =
// blkdiag(R, I, I), MuJoCo's equations M_mj qacc + c_mj = tau_mj become glissade's through
// qacc = T a + dT/dt v and tau = T^T tau_mj:
//   mass matrix        M  = T^T M_mj T                     vs crba (dynamics/crba.hpp), mj_fullM
//   bias forces        h  = T^T (c_mj + M_mj (dT/dt) v),    vs nonlinearEffects (dynamics/rnea.hpp),
//                      (dT/dt) v = (R [w_B]x v_B, 0, 0)        c_mj = qfrc_bias (gravity included)
//   contact positions  site_xpos of the contact sites       vs contactKinematics
//   contact Jacobians  J = J_mj T, J_mj from mj_jacSite     vs contactKinematics (3 nc x nv)
//
// Relative error of a result A against MuJoCo's converted B:
//   e = max_ij |A_ij - B_ij| / max(max_ij |B_ij|, 1)
// i.e. relative for entries above 1 in magnitude and absolute below (SI units). A NaN counts as
// an infinite error. The report keeps the worst e over the samples for each quantity.
#include <array>
#include <string>
#include <string_view>

#include "glissade/model/model.hpp"
#include "glissade/sim/mujoco_model.hpp"

namespace glissade {

struct CheckModelOptions {
  int samples = 200;         ///< number of random states, >= 1
  unsigned seed = 1;         ///< seed of the std::mt19937 that draws them
  double tolerance = 1e-9;   ///< largest accepted relative error (definition above), >= 0
};

enum class CheckedQuantity { MassMatrix, BiasForces, ContactPositions, ContactJacobians };
inline constexpr int kCheckedQuantityCount = 4;

/// Identifier of a quantity in reports: "mass_matrix", "bias_forces", "contact_positions",
/// "contact_jacobians".
std::string_view checkedQuantityKey(CheckedQuantity quantity);
/// Human-readable label: "mass matrix", "bias forces", "contact positions", "contact Jacobians".
std::string_view checkedQuantityLabel(CheckedQuantity quantity);

struct WorstError {
  double relative = 0.0;  ///< worst relative error over the samples
  int sample = -1;        ///< sample where it occurred (-1: no sample taken)
};

struct CheckModelReport {
  std::string model;                    ///< Model::name()
  CheckModelOptions options;            ///< the options the check ran with
  std::array<WorstError, kCheckedQuantityCount> worst;  ///< indexed by CheckedQuantity

  const WorstError& operator[](CheckedQuantity q) const { return worst[static_cast<int>(q)]; }
  bool passed(CheckedQuantity q) const { return (*this)[q].relative <= options.tolerance; }
  /// Every quantity within the tolerance.
  bool passed() const;
};

/// Compares `model` with MuJoCo running toMjcf(model) (no ground). Throws std::invalid_argument
/// for out-of-range options and MujocoLoadError when MuJoCo rejects the generated document.
CheckModelReport checkModel(const Model& model, const CheckModelOptions& options = {});

/// Compares `model` with an arbitrary MuJoCo model of the same structure: a free joint first,
/// then one hinge/slide joint named like each of `model`'s joints at qpos address 7 + j and dof
/// address 6 + j, and one site named like each contact point. Throws std::invalid_argument when the
/// structure differs (the message names the first mismatch) or an option is out of range.
/// Uses (and overwrites) mujoco.data().
CheckModelReport compareWithMujoco(const Model& model, MujocoModel& mujoco, const CheckModelOptions& options = {});

/// The report as a JSON document:
///   { "model", "samples", "seed", "tolerance", "mujoco_version", "passed",
///     "relative_error": "max|A-B| / max(max|B|, 1), B = MuJoCo",
///     "quantities": { "<key>": { "worst_relative_error", "sample", "passed" } x 4 } }
/// (a non-finite error is written as null).
std::string toJson(const CheckModelReport& report);


}  // namespace glissade
