#pragma once
// Contact model of Algorithm 1: the terms that turn the Delassus problem into the always-active
// contact problem (1) of the paper (section II-A).
//
// Every contact point is a contact, always (the QP keeps its size and the impulses stay continuous in the
// state). For contact i with signed gap d_i [m] (contact sphere to the ground, ground.hpp,
// negative = penetration) and time step dt [s]:
//
//   complementarity correction, eq. (2):  G~_nn,i = G_nn,i + exp(c1 tanh(c2 d_i)) / c3      [1/kg]
//   drift compensation (modified Theta method):  c~_n,i = c_n,i + d_i / dt  if d_i < 0     [m/s]
//
// Units: impulses f are N s, G = J M^-1 J^T is 1/kg, c and G f + c are contact velocities in m/s;
// c3 carries the unit kg, so the correction is 1/kg. With the paper's coefficients the correction
// is 0.1 /kg at d = 0, e^8/10 ~ 298 /kg for d >> 0 (the normal impulse vanishes: a foot in the
// air) and e^-8/10 ~ 3.4e-5 /kg under penetration (rigid contact).
// The normal of each contact is row 3i + 2 (order t1, t2, n of its contact frame, ground.hpp).
//
// Each term comes with its derivative with respect to d, for the exact step derivatives
// (NOTES-derivatives: C'(d) and d delta / dd). Drift compensation has a kink at d = 0; its
// derivative there is taken from the side d >= 0 (zero), the same side as the value.
#include <memory>

#include <Eigen/Core>

#include "glissade/contact/cone_qp.hpp"
#include "glissade/contact/flat_ground.hpp"
#include "glissade/contact/ground.hpp"

namespace glissade {

struct ContactOptions {
  double mu = 0.7;       ///< Coulomb friction coefficient [-], finite and > 0
  double c1 = 8.0;       ///< correction exponent amplitude [-], finite
  double c2 = 20.0;      ///< correction gap sharpness [1/m], finite and >= 0
  double c3 = 10.0;      ///< correction denominator [kg], finite and > 0
  bool driftCompensation = true;  ///< add d/dt to c_n of penetrating contacts (off in MPC, II-E)
  /// The ground every contact acts against (ground.hpp), never null; shared, immutable.
  std::shared_ptr<const Ground> ground = std::make_shared<const FlatGround>(0.0);
  /// Relaxed: the paper's convex problem (1) (a sliding foot gets y_n = mu ||y_t|| > 0).
  /// Coulomb: exact Coulomb friction (sliding with y_n = 0, maximum dissipation), cone_qp.hpp.
  FrictionModel friction = FrictionModel::Relaxed;
  ConeQpOptions qp;               ///< cone solver settings
};

/// nullptr when every field of `options` is in its documented range, else a static message
/// naming the first offending field (for the io module's error reports).
const char* invalidContactOption(const ContactOptions& options);
/// The same for the solver settings alone.
const char* invalidConeQpOption(const ConeQpOptions& options);

struct ValueAndDerivative {
  double value = 0.0;
  double derivative = 0.0;  ///< d value / d gap
};

/// exp(c1 tanh(c2 d)) / c3 [1/kg] and its derivative [1/(kg m)] at gap d [m].
ValueAndDerivative complementarityCorrection(double gap, const ContactOptions& options);

/// d / dt if drift compensation is on and d < 0, else 0 [m/s]; derivative [1/s]. dt > 0 [s].
ValueAndDerivative driftCompensation(double gap, double dt, const ContactOptions& options);

/// The gap d* <= 0 [m] at which a contact that carries normal impulse f >= 0 [N s] per step of dt
/// [s] rests: the step keeps it still when the correction's give equals the drift compensation's
/// push, d* = -dt f C(d*) with C = complementarityCorrection (unique: d + dt f C(d) increases in d
/// for c1 >= 0). 0 without drift compensation (the contact then creeps instead of resting), for
/// f = 0, for c1 < 0 and for non-finite input. A standing robot's contacts sit there, not at d = 0,
/// where the one-sided derivative of the drift compensation (above) misses its restoring push.
double restingGap(double impulse, double dt, const ContactOptions& options);

/// Adds the correction (2) to the normal diagonal entries of G (3nc x 3nc) and, if enabled, the
/// drift compensation to the normal rows of c (3nc), for gaps d (nc) and time step dt [s].
void addContactTerms(const Eigen::Ref<const Eigen::VectorXd>& gaps, double dt,
                     const ContactOptions& options, Eigen::Ref<Eigen::MatrixXd> G,
                     Eigen::Ref<Eigen::VectorXd> c);

}  // namespace glissade
