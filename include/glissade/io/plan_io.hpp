#pragma once
// plan.json and trajectory.json: a Plan with what a reader needs to interpret it.
//
// Layout (format "glissade-plan-2"; every array is indexed by time step first; nc contact points):
//   format, scenario, robot {name, file, mass, joints[nu], effort_limits[nu] [N m],
//   contacts[{name, radius, body}], bodies[{name, parent}]},
//   dt [s], mu, knots N, time[N+1] [s],
//   contact_model {c1, c2, c3 [kg], drift_compensation, friction "relaxed" | "coulomb"}
//                                     the stepper's contact options (contact/contact_model.hpp)
//   ground {type, planes[{point[3] [m], normal[3]}]}   the ground and its geometry (contact/ground.hpp)
//   q[N+1][nq], v[N+1][nv]            (model/state.hpp conventions: quaternion x y z w, base twist in base frame)
//   u[N][nu]                          applied joint torques after saturation [N m]
//   control[N][nu]                    optimizer controls before saturation
//   body_positions[N+1][nbodies][3]   body frame origins, world [m] (for drawing)
//   contact_positions[N+1][nc][3]     sphere centres, world [m]
//   com_positions[N+1][3]             centre of mass of the robot, world [m]
//   contact_forces[N][nc][3]          ground force on the contact over the step, world [N]
//   contact_velocities[N][nc][3]      contact-point velocity after the step, world [m/s]
//   contact_normals[N][nc][3]         ground normal at the step's midpoint, world (normal and
//                                     tangential parts of forces and velocities are taken with it)
//   gaps[N][nc]                       sphere-to-ground gap at the step's midpoint [m]
//   friction[N][nc]                   each contact's Coulomb coefficient over the step (a friction
//                                     patch's, else mu); absent in earlier files: mu, which the
//                                     reader refuses for a ground with friction patches
//   contact[N][nc]                    "open" | "stick" | "slip"
//   feedback[N][nu][2 nv]             optional: the gains of the optimizer's policy on the applied
//                                     torque (Plan::feedback) [N m per unit of x (-) x_ref]
// Written atomically. The reader also takes "glissade-plan-1" files of earlier versions (feet
// instead of contacts: robot.feet, foot_positions, foot_forces, foot_velocities, a flat ground at
// contact_model.ground_height).
#include <string>

#include "glissade/model/model.hpp"
#include "glissade/problem/plan.hpp"

namespace glissade {

struct PlanInfo {
  std::string scenario;   ///< scenario name
  std::string robotFile;  ///< robot YAML the plan was made for
};

/// The plan as JSON text.
std::string planToJson(const Model& model, const Plan& plan, const PlanInfo& info);

struct LoadedPlan {
  PlanInfo info;
  Plan plan;
};

/// Reads q, v, u, control, dt, the contact model (the defaults but mu when contact_model is absent)
/// and the per-step contact data back. InputError on a malformed file, naming the key: a missing
/// key or a wrong type, dt or mu outside a scenario's ranges, knots not in [1, kMaxKnots], a row
/// count that is not knots (+ 1), rows of different widths (q 7 + nu, v 6 + nu, u and control nu,
/// every contact row the same nc >= 1), a number that is not finite or past kMaxInputMagnitude,
/// a contact mode other than open, stick or slip, a feedback that is not knots matrices of nu rows
/// of 2 nv numbers. (Whether the plan fits a robot is the
/// reader's check, e.g. sim/tracking.hpp checkPlanFits.)
LoadedPlan readPlanJson(const std::string& path);

}  // namespace glissade
