#pragma once
// Time stepping with hard unilateral contacts and exact Coulomb cones: Algorithm 1 of the paper,
// x[n+1] = f(x[n], u[n]), and its exact derivatives A = df/dx, B = df/du.
//
// State x = (q, v) (nq + nv, see model/state.hpp), control u (nu) [N m], time step dt [s].
// Every contact point of the model is a contact, always (fixed problem size, continuous forces).
//
// Contact frames (contact/ground.hpp): at the half step each contact sphere gets from the ground
// its gap d_i and frame R_i = [t1 t2 n] (world); J_i = R_i^T J_w,i is its translational Jacobian
// in that frame (J_w,i the world one of contactKinematics), so impulses, velocities and the cone
// live in the contact frame, the normal on row 3i + 2. On flat ground R_i = I. The frame also
// gives the contact's Coulomb coefficient mu_i = frictionCoefficient(frame_i.friction, options mu): the
// ground's where it sets one (a friction patch), else the scenario's. Every use of the friction
// coefficient below (the cones K_mu_i, De Saxce's map, the regimes, D and R of the derivatives)
// is per contact with mu_i. mu_i is piecewise constant in the contact position, so the
// derivatives have no term from it (at a patch edge the step is discontinuous in q).
//
// step (Algorithm 1)
//   1. half step          q_m = q0 (+) (dt/2) v0
//   2. at q_m             d_i = contact gap (sphere to ground, < 0 penetrating), mu_i, J = stacked contact
//                         Jacobians in the contact frames (3nc x nv), M, h(q_m, v0), G = J M^-1 J^T [1/kg],
//                         c = J (v0 + dt M^-1 (S^T u_hat - h)) [m/s]   (S^T u_hat: torques on the joints)
//                         G~ = G + diag over normals of exp(c1 tanh(c2 d_i))/c3        eq. (2)
//                         c~ = c + d_i/dt on the normal of every penetrating contact   (drift compensation)
//   3. contact impulses   f = argmin_{f_i in K_mu_i} 1/2 f^T G~ f + f^T c~   [N s]        eq. (1)
//                         (friction Relaxed, the paper), or with friction Coulomb the exact Coulomb
//                         problem on the same G~, c~ (cone_qp.hpp): f_i in K, y^_i in K*, f_i^T y^_i = 0
//                         with De Saxce's y^_i = y_i + mu_i ||y_t,i|| e_n (de_saxce.hpp)
//   4. velocity           v+ = v0 + M^-1 (dt (S^T u_hat - h) + J^T f)
//   5. positions          q+ = q0 (+) (dt/2) (v0 + v+)                   (trapezoidal rule)
//   u_hat = saturated u, eq. (7) (input_saturation.hpp), unless saturation is off.
//   External generalized force (optional, zero by default): tau_ext (nv) [N, N m] is added to the
//   torques wherever S^T u_hat appears (steps 2 and 4), i.e. S^T u_hat - h becomes
//   S^T u_hat + tau_ext - h, held constant over the step. A disturbance for simulation (the MPC
//   plant, sim/stepper_plant.hpp); stepDerivatives does not take it and its derivatives never
//   include it (the planner's dynamics have no external force).
//
// stepDerivatives (exact, by implicit differentiation; NOTES-derivatives)
//   (v+, f) solve  F1 = M (v+ - v0) - dt (S^T u_hat - h) - J^T f = dt (RNEA(q_m, v0, (v+ - v0)/dt, f/dt) - S^T u_hat) = 0
//                  F2 = f - Pi_K(f - rho y) = 0,  y = J v+ + C(d) f + delta(d) = G~ f + c~
//   Differentiating at the solution with D = dPi/dz (per contact: I stick, 0 separated, rank 2 slide)
//   and rho = diag(rho_i) > 0, and eliminating dv+ = M^-1 (J^T df - dF1/dp dp):
//     (I - D + D rho G~) df = D rho (J M^-1 dF1/dp - dy/dp|_(v+,f)) dp
//   for the parameters p = (q_m, v0, u_hat). dF1/dq_m = dt dRNEA/dq (rnea_derivatives.hpp),
//   dF1/dv0 = dt dRNEA/dv - M, dF1/du_hat = -dt S^T, dy/dq_m = d(J v+)/dq + (C'(d) f_n + delta'(d)) dd/dq.
//   Redundant contacts: more than three sticking points on one rigid body (the four corners of a
//   flat sole) leave internal tangential impulses that change no velocity, so G~ (whose correction
//   (2) is on the normals only) is singular and so is the system above, which stays consistent:
//   null(G~) lies in null(J^T), so every solution df gives the same dv+ = M^-1 (J^T df - ...).
//   When the LU's smallest pivot is below kRedundantPivotRatio of its largest, the system is solved
//   with kRedundantRegularization * (largest pivot) added to its diagonal: the solution's part that
//   changes dv+ moves by that relative amount, and the part in null(J^T) stays bounded. Contact
//   sets without redundancy never get there (their factorizations are unchanged).
//   With contact frames: the RNEA takes the world forces R_i f_i / dt, and a frame that depends on
//   the contact position p_i (d R_i / d q = sum_k d R_i / d p_k (J_w,i)_k) adds
//     dF1/dq_m  -= sum_i J_w,i^T T_i J_w,i,   T_i = [d R_i/d p_k f_i]_k       (3 x 3)
//     dy_i/dq_m += U_i J_w,i,                 U_i = [(d R_i/d p_k)^T J_w,i v+]_k
//   and d d_i / d q_m = g_i^T J_w,i with the ground's gap gradient g_i (the normal, for a plane).
//   Both terms vanish on a ground with a constant frame (a plane), where the step skips them.
//   The Lie-group Jacobians of q_m = q0 (+) (dt/2) v0 and q+ = q0 (+) (dt/2)(v0 + v+), and the
//   saturation's derivative, chain them into A (2nv x 2nv, tangent space) and B (2nv x nu).
//   At a regime boundary D is one element of the generalized Jacobian (cone_projection.hpp).
//   Coulomb: F2 = f - Pi_K(f - rho y^(y)). Its differential is df - D (df - rho R dy) with
//   R = dy^/dy (deSaxceJacobian, block diagonal, I + mu_i e_n y_t^T / ||y_t|| on a sliding contact,
//   I at y_t = 0), D now taken at z = f - rho y^, and dy = G~ df - (J M^-1 dF1/dp - dy/dp) dp as
//   above, so R multiplies both dy terms and every rho D becomes rho D R:
//     (I - D + rho D R G~) df = rho D R (J M^-1 dF1/dp - dy/dp|_(v+,f)) dp
//   (R = I gives the relaxed system; away from regime boundaries the choice of R at y_t = 0 does
//   not matter: stick has D = I and R invertible, separated has D = 0).
//
// Evaluation, with the tree-sparse factorization M = L^T D L and JL = J L^-1 (which keeps the
// sparsity of each contact's support): G = JL D^-1 JL^T, c = J v0 + JL D^-1 w with
// w = L^-T dt (S^T u_hat - h), v+ = v0 + L^-1 D^-1 (w + JL^T f); and for the derivatives, with
// P = L^-T dF1/dp, J M^-1 dF1/dp = JL D^-1 P and dv+/dp = L^-1 D^-1 (JL^T df/dp - P): no
// solve with M beyond the two triangular halves (applied to all 2nv + nu columns at once).
//
// Units: SI; impulses N s, forces reported as f/dt in N. Nothing allocates in step or
// stepDerivatives once StepperData exists. Numerical trouble is a status, never an exception.
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "glissade/contact/contact_model.hpp"
#include "glissade/contact/cone_qp.hpp"
#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"

namespace glissade {

/// Pivot ratio below which the derivative system is treated as singular (redundant contacts).
inline constexpr double kRedundantPivotRatio = 1e-12;
/// Diagonal added then, relative to the largest pivot.
inline constexpr double kRedundantRegularization = 1e-10;

struct StepperOptions {
  double dt = 0.01;               ///< time step [s], > 0
  ContactOptions contact;         ///< mu, coefficients of (2), drift compensation, ground, solver
  bool saturateInputs = true;     ///< apply eq. (7) with the model's effort limits
  /// Warm-start the cone solver with the previous step's impulses held in StepperData.
  bool warmStartContacts = false;
};

enum class StepStatus {
  Ok,                    ///< converged contact solve, finite result
  ContactInexact,        ///< the cone solver stopped before its tolerance; result finite and in the cones
  MassMatrixFailure,     ///< M not positive definite (non-finite state?)
  NonFinite,             ///< NaN/Inf in the input or the result; outputs are not meaningful
};

const char* toString(StepStatus status);
/// A step whose result may be used (finite, forces in their cones).
inline bool usable(StepStatus s) { return s == StepStatus::Ok || s == StepStatus::ContactInexact; }

/// Per-contact outcome of the last step in world coordinates (also what plans report).
struct ContactState {
  double gap = 0.0;                      ///< d_i at the half step [m]
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();   ///< R_i f_i [N s], world frame
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< R_i y_i, y_i = (G~ f + c~)_i [m/s], world frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< ground normal n_i at the half step, world
  ContactRegimeInfo regime;              ///< separated / stick / slide / boundary (of the friction model solved)
};

class Stepper;

/// Data of one Stepper (one per thread): the outputs of the last step, which costs and plans read
/// (the first block, named and documented), then the step's workspace.
struct StepperData {
  StepperData(const Model& model);
  // --- outputs of the last step / stepDerivatives ------------------------------------------
  Eigen::VectorXd appliedTorque;     ///< u_hat (nu) [N m]: the saturated control (7), or u without saturation
  Eigen::VectorXd saturationSlope;   ///< d u_hat / d u (nu; the Jacobian is diagonal); ones without saturation
  Data dynamics;                     ///< kinematics and dynamics at the half step q_m (contactPosition: sphere centres)
  std::vector<ContactFrame> frames;  ///< per contact at q_m: gap, frame R_i, derivatives (ground.hpp)
  Eigen::VectorXd mu;                ///< nc: mu_i = frictionCoefficient(frames[i].friction, options mu) [-]
  Eigen::MatrixXd contactJacobian;   ///< 3nc x nv: rows 3i..3i+2 = R_i^T J_w,i, contact i in its frame
  Eigen::VectorXd gaps;              ///< nc: d_i at q_m [m]
  Eigen::VectorXd f;                 ///< 3nc: impulses in the contact frames [N s]
  Eigen::VectorXd y;                 ///< 3nc: contact velocities after the step, contact frames [m/s]
  std::vector<ContactRegimeInfo> regimes;  ///< nc
  std::vector<ContactState> contacts;      ///< nc: the same in world coordinates
  ConeQpResult qpResult;
  /// After contactDerivatives(): the impulses' derivatives d f / d x (3nc x ndx, tangent space of
  /// x) and d f / d u (3nc x nu) [N s per unit], and those of the tangential contact velocities
  /// after the step, y_t = rows t1, t2 of y (row 2i + k = y_3i+k; 2nc x ndx, 2nc x nu) [m/s per
  /// unit]. In the contact frames, which move with the contact on a curved ground (their
  /// rotation's derivative is included).
  Eigen::MatrixXd dImpulse_dx, dImpulse_du, dSlipVelocity_dx, dSlipVelocity_du;
  // --- workspace; with M = L^T D L (mass_matrix_factorization.hpp) ---------------------------
  ConeQpSolver qp;
  Eigen::VectorXd qm;
  Eigen::VectorXd w;           ///< L^-T dt (S^T u_hat - h)
  Eigen::VectorXd dInv;        ///< D^-1 (the diagonal)
  Eigen::VectorXd vNext, vMean, c;
  Eigen::MatrixXd JL;          ///< J L^-1 (3nc x nv): G = JL D^-1 JL^T
  Eigen::MatrixXd JLD;         ///< J L^-1 D^-1
  Eigen::MatrixXd G;
  // derivatives (np = 2nv + nu parameters p = (q_m, v0, u_hat))
  Eigen::VectorXd worldForces; ///< 3nc: R_i f_i / dt [N], the RNEA's contact forces
  Eigen::MatrixXd frameTerm;   ///< 3 x nv: T_i^T J_w,i of a moving contact frame
  Eigen::MatrixXd Pt;          ///< np x nv: (L^-T dF1/dp)^T, then (dv+/dp)^T
  Eigen::MatrixXd E, rhs, Z;   ///< 3nc x nv, 3nc x np, 3nc x np
  Eigen::MatrixXd W, Dproj, intQm, intVm, intQn, intVn;
  Eigen::MatrixXd slipRows, dSlip_dp;  ///< 2nc x nv: tangential rows of contactJacobian; 2nc x np
  Eigen::VectorXd zarg;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
};

class Stepper {
 public:
  Stepper(const Model& model, StepperOptions options);

  const Model& model() const { return model_; }
  const StepperOptions& options() const { return options_; }
  int nx() const { return model_.nq() + model_.nv(); }
  int ndx() const { return 2 * model_.nv(); }
  int nu() const { return model_.nu(); }

  StepperData createData() const { return StepperData(model_); }

  /// xNext = f(x, u). `data.contacts` and `data.qpResult` describe the contact solve.
  /// `externalForce`: the optional tau_ext above (nv entries; null: zero).
  StepStatus step(StepperData& data, const Eigen::Ref<const Eigen::VectorXd>& x,
                  const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> xNext,
                  const Eigen::VectorXd* externalForce = nullptr) const;

  /// The step and its exact derivatives A = d xNext / d x (2nv x 2nv), B = d xNext / d u (2nv x nu),
  /// both in the tangent spaces (d xNext = xNext' (-) xNext, d x = x' (-) x).
  StepStatus stepDerivatives(StepperData& data, const Eigen::Ref<const Eigen::VectorXd>& x,
                             const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> xNext,
                             Eigen::Ref<Eigen::MatrixXd> A, Eigen::Ref<Eigen::MatrixXd> B) const;

  /// The derivatives of the contact outcome of the step that the last stepDerivatives() on `data`
  /// computed (its status usable), into data.dImpulse_* and data.dSlipVelocity_*: for costs on
  /// impulses and slip. Not part of stepDerivatives, which the solver calls at every knot, as most
  /// problems do not need them. No allocation.
  void contactDerivatives(StepperData& data) const;

 private:
  const Model& model_;
  StepperOptions options_;
};

/// Steps 1-2 of the step up to the contact frames: q_m = q (+) halfStep (halfStep = (dt/2) v0),
/// the kinematics of `data` at q_m (forwardKinematics, contactKinematics) and the frames of every
/// contact there (gap, normal, friction: what the step solves with). The step calls it, and so does
/// code that re-derives from a trajectory what its steps saw (plan metrics, tracking). No
/// allocation; qm has nq entries and frames ncontacts.
void halfStepContactFrames(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& halfStep, const Ground& ground, Eigen::VectorXd& qm,
                           std::vector<ContactFrame>& frames);

}  // namespace glissade
