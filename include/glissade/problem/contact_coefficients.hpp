#pragma once
// The coefficients of the complementarity correction (2) that carry units, derived from the robot.
//
// The correction C(d) = exp(c1 tanh(c2 d)) / c3 [1/kg] is added to the normal Delassus entry G_nn
// of each contact (contact/contact_model.hpp). What it does to a contact is its size relative to
// that entry and the length over which it changes, so a robot gets the paper's ANYmal contact in
// its own units:
//
//   c3 = kCorrectionRatio / G_nn   [kg]    C(d) / G_nn = exp(c1 tanh(c2 d)) / kCorrectionRatio
//   c2 = kSharpnessLegLengths / L  [1/m]   the same shape in leg lengths L (Model::legLength)
//
// G_nn [1/kg] is the mean over the contact points that support the robot at its nominal pose
// (supportingContacts, on a flat ground through the lowest contact point) of e_z^T J M^-1 J^T e_z,
// J the point's world Jacobian: the inverse of the effective mass the foot shows the ground. With
// c1 = 8 a resting foot (d = 0) gets 1/30 of its own entry (it settles a little into the ground,
// restingGap) and a foot in the air e^8 / 30 ~ 99 times it, so it keeps about 1% of a rigid
// contact's impulse whatever the robot's mass. Both are rounded to two significant digits
// (numerics/rounding.hpp).
//
// Calibrated on ANYmal, the robot of the paper's coefficients: G_nn = 2.96 /kg and L = 0.488 m
// give 10.1 -> 10 kg and 20.5 -> 20 /m, the paper's values, so its results are unchanged. Solo12
// (2.5 kg) gets c3 1.0 kg and c2 46 /m, Bolt (1.25 kg, point feet) 0.73 kg and 31 /m; with the
// paper's 10 kg a foot of Bolt in the air would keep 12% of a rigid contact's impulse.
// A robot without a supporting contact at its nominal pose gets the paper's values.
#include "glissade/model/model.hpp"

namespace glissade {

inline constexpr double kCorrectionRatio = 30.0;      ///< c3 G_nn [-]
inline constexpr double kSharpnessLegLengths = 10.0;  ///< c2 L [-]

struct ContactCoefficients {
  double c2 = 20.0;  ///< correction gap sharpness [1/m]
  double c3 = 10.0;  ///< correction denominator [kg]
};

/// c2 and c3 for `model` as described above.
ContactCoefficients robotContactCoefficients(const Model& model);

}  // namespace glissade
