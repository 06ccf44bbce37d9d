#pragma once
// Cost terms: a residual r(x, u, t) (nr) with its Jacobians, which a cost stack (cost_stack.hpp)
// turns into a cost a(r) through an activation (activation.hpp), optionally only inside time
// windows. This is the extension point of the problem layer: a new term is a class derived from
// CostTerm plus a parser registered under a scenario key (cost_registry.hpp; docs/extending.md).
//
// What a term reads (StagePoint): the absolute time t [s], the state x = (q, v) (nx), the control
// u before saturation (nu; empty in the terminal stage), and what the stage computed once for all
// its terms:
//   step        the contact step from (x, u) (stepper/stepper.hpp StepperData: applied torques
//               and the saturation slope, contact frames, impulses and regimes at the half step,
//               and in jacobians() the contact derivatives if the term asks for them, StageNeeds);
//               null in the terminal stage
//   kinematics  at the knot's configuration q (StageKinematics), filled as far as the stage's
//               terms asked for it (CostTerm::needs): contact positions and world Jacobians,
//               contact velocities J v and d(J v)/dq, ground frames at the contact positions.
//
// Jacobians are in the tangent space of the state (model/state.hpp): Rx = d r / d dx (nr x ndx,
// ndx = 2 nv: configuration tangent, then velocity), Ru = d r / d u (nr x nu).
//
// The Gauss-Newton model of a(r(x, u)) with the activation's gradient g and diagonal Hessian h:
//   lx += Rx^T g,  lu += Ru^T g,  lxx += Rx^T H Rx,  luu += Ru^T H Ru,  lux += Ru^T H Rx.
// The default addGaussNewton() forms it from jacobians() over the non-zero columns of Rx and Ru;
// a term whose Jacobians have a known structure may override it, and must give the same result
// (checkCostTerm in cost_term_check.hpp compares both, for every registered term).
//
// Terms are immutable and shared between threads and stages; residual(), jacobians() and
// addGaussNewton() must not allocate or throw, and write only their CostTermData.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "glissade/contact/ground.hpp"
#include "glissade/model/data.hpp"
#include "glissade/model/model.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade {

/// Activation window [start, end) in absolute time [s]. A knot at time t lies in it when
/// start - 1e-9 <= t < end - 1e-9, so that knot times n dt that round to either side of a boundary
/// count as on it.
struct TimeWindow {
  double start = 0.0;
  double end = 0.0;
};

/// a[t]: true when `windows` is empty or t lies in one of them.
bool active(const std::vector<TimeWindow>& windows, double t);

/// What the stage computes at the knot's configuration for its terms (union over the terms).
struct StageNeeds {
  bool contactKinematics = false;  ///< contact positions and world Jacobians at q
  bool contactVelocities = false;  ///< + contact velocities J v and d(J v)/dq at (q, v)
  bool contactFrames = false;      ///< + ground frames (gap, normal, ...) at the contact positions
  /// The step's contact derivatives (StepperData dImpulse_*, dSlipVelocity_*: Stepper::
  /// contactDerivatives) when the stage linearizes; not kinematics of the knot.
  bool stepContactDerivatives = false;
  StageNeeds& operator|=(const StageNeeds& o);
  /// Whether any kinematics of the knot is needed.
  bool any() const { return contactKinematics || contactVelocities || contactFrames; }
};

/// Kinematics of the knot's configuration, computed once per stage evaluation for all terms.
struct StageKinematics {
  explicit StageKinematics(const Model& model);
  /// forwardKinematics + contactKinematics at q: data.contactPosition (3 x nc) [m],
  /// data.contactJacobian (3 nc x nv, world); with contactVelocities also data.dContactVelocity_dq.
  Data data;
  Eigen::VectorXd contactVelocity;   ///< 3 nc: J v [m/s], world (contactVelocities)
  std::vector<ContactFrame> frames;  ///< nc: ground frames at the contact positions (contactFrames)
};

/// The point at which a stage's costs are evaluated (see the top of this file).
struct StagePoint {
  double time;                                  ///< absolute [s]
  const Eigen::Ref<const Eigen::VectorXd>& x;   ///< nx
  const Eigen::Ref<const Eigen::VectorXd>& u;   ///< nu, or empty in the terminal stage
  const StepperData* step;                      ///< null in the terminal stage
  const StageKinematics& kinematics;
  const Model& model;
};

/// Views of the quadratic model a stage accumulates (terminal: lu, luu, lux are empty).
struct CostDerivatives {
  Eigen::Ref<Eigen::VectorXd> lx;   ///< ndx
  Eigen::Ref<Eigen::VectorXd> lu;   ///< nu
  Eigen::Ref<Eigen::MatrixXd> lxx;  ///< ndx x ndx
  Eigen::Ref<Eigen::MatrixXd> luu;  ///< nu x nu
  Eigen::Ref<Eigen::MatrixXd> lux;  ///< nu x ndx
};

/// Per-thread data of one term in one stage. Terms that need scratch memory derive from it.
class CostTermData {
 public:
  CostTermData(int nr, int ndx, int nu);
  virtual ~CostTermData() = default;
  Eigen::VectorXd r;    ///< nr
  Eigen::MatrixXd Rx;   ///< nr x ndx
  Eigen::MatrixXd Ru;   ///< nr x nu
  std::vector<int> columns;  ///< scratch of the default addGaussNewton (non-zero columns)
};

class CostTerm {
 public:
  virtual ~CostTerm() = default;

  /// nr >= 1.
  virtual int residualSize() const = 0;
  /// Whether r depends on u (terms that do cannot be terminal).
  virtual bool dependsOnControl() const = 0;
  /// What the term reads from StagePoint::kinematics.
  virtual StageNeeds needs() const { return {}; }
  /// Data sized for this term (the default: r, Rx, Ru only).
  virtual std::unique_ptr<CostTermData> createData(const Model& model) const;

  /// r at the point into data.r.
  virtual void residual(const StagePoint& point, CostTermData& data) const = 0;
  /// Rx and Ru at the point into data (after residual() at the same point).
  virtual void jacobians(const StagePoint& point, CostTermData& data) const = 0;
  /// Adds the Gauss-Newton model (top of this file) for activation gradient g and Hessian
  /// diagonal h (nr) at data.r, after residual() at the same point.
  virtual void addGaussNewton(const StagePoint& point, CostTermData& data, const Eigen::VectorXd& g,
                              const Eigen::VectorXd& h, CostDerivatives& out) const;
};

}  // namespace glissade
