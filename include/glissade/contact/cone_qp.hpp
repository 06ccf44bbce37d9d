#pragma once
// The contact problem of Algorithm 1: the cone-constrained QP (1) for all contacts at once, and
// (an option beyond the paper) the exact Coulomb friction problem on the same data.
//
//   minimize_f  1/2 f^T G f + f^T c    subject to  f_i in K_mu_i,  i = 0 .. nc-1
//
//   f  (3nc)        contact impulses over the time step [N s], contact i at rows [3i, 3i+3) in
//                   the order (t1, t2, n) = world (x, y, z) on flat ground
//   G  (3nc x 3nc)  symmetric positive definite: Delassus matrix J M^-1 J^T plus the
//                   complementarity correction (2) on the normal diagonal [1/kg]
//   c  (3nc)        contact-point velocity after the step without contact impulses, plus the
//                   drift compensation [m/s]
//   y = G f + c     contact-point velocity after the step [m/s]
//   mu  (nc)        Coulomb coefficient of each contact [-], mu_i = mu[i] finite and > 0 (a
//                   uniform coefficient is nc equal entries)
//   K_mu_i          { ||f_t|| <= mu_i f_n }, the cone of contact i (see cone_projection.hpp)
//
// Below K and K* of contact i are K_mu_i and K_mu_i*, and mu in a per-contact formula is mu_i.
//
// FrictionModel::Relaxed (the paper, the default). Optimality (what "solved" means): f_i in K_mu_i,
// y_i in K_mu_i* = { mu_i ||y_t|| <= y_n }, f_i^T y_i = 0 for every contact; equivalently
// f = Pi_K(f - rho y) for any rho > 0 (Pi_K the projection onto the product of the cones). Note
// the model, not a defect: a sliding contact gets a separating normal velocity
// y_n = mu_i ||y_t|| > 0 (the Anitescu relaxation of Coulomb friction), and a contact whose free
// velocity c_i is not in K* carries an impulse even when c_n > 0.
//
// FrictionModel::Coulomb (De Saxce's bipotential form of Coulomb's law at the velocity level):
// the same conditions with y_i replaced by the modified velocity y^_i = y_i + mu_i ||y_t,i|| e_n
// (de_saxce.hpp): f_i in K_mu_i, y^_i in K_mu_i*, f_i^T y^_i = 0. Per contact that is exactly
//   separated  f_i = 0, y_n >= 0 (any tangential velocity)
//   stick      y_i = 0, f_i in K_mu_i
//   slide      y_n = 0, y_t != 0, f_t = -mu_i f_n y_t / ||y_t||  (maximum dissipation)
// It is not a convex problem: for G > 0 a solution exists, but it need not be unique (large mu,
// strong tangential-normal coupling in G); the solver returns one solution, certified, or a status.
//
// Method (docs/contact_solver.md). Relaxed: a semismooth Newton method on the natural map
// F(f) = f - Pi_K(f - rho y), started from the initial guess if one is given and from f = 0
// otherwise (its first regime guess is then read off c); if it does not converge, a primal-dual
// interior-point method on the second-order cones (per-contact equilibration, Nesterov-Todd
// scaling, Mehrotra predictor-corrector) takes over and hands back to Newton once its iterate
// identifies each contact's regime. Coulomb: a semismooth Newton method on the De Saxce natural
// map f - Pi_K(f - rho y^(f)) from the guess or f = 0 (a certified guess wins over f = 0: with
// several solutions the caller's branch is kept); if it fails, the fixed point over the shifts
// s_i = mu_i ||y_t,i||, each step a warm-started relaxed solve with c_n,i + s_i, starting at s = 0
// (the relaxed solution), with Newton retried from its iterates. Convergence is always certified
// with coneQpResidual on the caller's G and c, for the friction model solved.
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "glissade/contact/cone_projection.hpp"
#include "glissade/contact/de_saxce.hpp"

namespace glissade {

/// Friction law of the contact problem (see the top of this file).
enum class FrictionModel {
  Relaxed,  ///< the convex cone program (1) of the paper (Anitescu relaxation): y_i in K*
  Coulomb,  ///< exact Coulomb friction (De Saxce): y^_i = y_i + mu_i ||y_t,i|| e_n in K*
};

const char* toString(FrictionModel model);
/// The model whose toString is `name` ("relaxed", "coulomb"), none for any other text.
std::optional<FrictionModel> frictionModelFromString(std::string_view name);

struct ConeQpOptions {
  /// Target of coneQpResidual(...).max() [-], in (0, 1). Converged means residual <= tolerance.
  double tolerance = 1e-11;
  /// Interior-point iterations (one factorization of a 3nc x 3nc matrix each), >= 1.
  int maxIterations = 50;
  /// Newton iterations per Newton attempt (one 3nc x 3nc Cholesky each), >= 0. 0 disables Newton
  /// altogether: no warm start, no polish, the interior-point method must reach the tolerance.
  int maxNewtonIterations = 8;
  /// Residual of an interior-point iterate at which Newton is tried again [-], in (0, 1). After
  /// a failed attempt the next one waits for a 100x smaller residual.
  double polishThreshold = 1e-4;
  /// If true, the f passed to solve() is Newton's initial guess (e.g. the previous time step's
  /// impulses, in N s); otherwise Newton starts from f = 0. A non-finite guess is ignored.
  /// Coulomb: tried before f = 0, so that a guess on one of several solutions is kept.
  bool useInitialGuess = false;
  /// Coulomb only: Newton iterations on the De Saxce natural map per attempt (one 3nc x 3nc LU
  /// each), >= 0. 0 disables that Newton method: the fixed point alone must converge.
  int maxCoulombIterations = 12;
  /// Coulomb only: fixed-point steps (one relaxed solve each) after Newton failed, >= 0.
  int maxFixedPointIterations = 40;
};

enum class ConeQpStatus {
  Converged,         ///< residual <= tolerance
  MaxIterations,     ///< iteration limits reached (Coulomb: Newton and the fixed point failed);
                     ///< f is the best certified iterate found
  NumericalFailure,  ///< factorization failed (G not positive definite?) or the iteration broke down
  NonFiniteInput,    ///< NaN or Inf in G or c; f = 0
  InvalidInput,      ///< inconsistent sizes (mu not nc entries), a mu_i not finite and > 0, too
                     ///< many contacts, bad options; f = 0
};

const char* toString(ConeQpStatus status);

struct ConeQpResult {
  ConeQpStatus status = ConeQpStatus::InvalidInput;
  int iterations = 0;            ///< interior-point iterations (Coulomb: within the fixed point)
  int newtonIterations = 0;      ///< Newton iterations on the relaxed natural map, all attempts
  int coulombIterations = 0;     ///< Newton iterations on the De Saxce natural map, all attempts
  int fixedPointIterations = 0;  ///< fixed-point steps (relaxed solves) of a Coulomb solve
  double residual = 0.0;         ///< coneQpResidual(G, c, mu, f, model).max() of the returned f
  bool converged() const { return status == ConeQpStatus::Converged; }
};

/// Optimality residual of f for the problem (G, c, mu), mu the nc coefficients, relative to the
/// problem's scales:
///   force scale    F = ||f||_inf                                    [N s]
///   velocity scale V = max(||c||_inf, max_k sum_l |G_kl| |f_l|)      [m/s]
/// (V bounds every term summed to form y = G f + c, so V eps is the rounding level of y).
///   primal          = max_i dist(f_i, K_mu_i) / F
///   dual            = max_i dist(y_i, K_mu_i*) / V
///   complementarity = max_i |f_i^T y_i| / (F V)
///   naturalMap      = max_i || f_i / F - Pi_K(f_i / F - y_i / V) ||
/// The first three are the optimality conditions as stated (cone membership of f and y,
/// complementarity). They are not enough to certify a solution: at a sliding contact with f_i and
/// y_i on their cone surfaces but f_t at an angle theta from -y_t, f_i^T y_i = f_n mu_i |y_t|
/// (1 - cos theta) is second order in theta, so theta = 1e-7 passes a 1e-14 tolerance. The
/// natural map (the fixed-point form f = Pi_K(f - rho y) with rho = F / V) vanishes exactly at
/// solutions and is first order in every deviation: for G > 0 it bounds the distance to the
/// solution from above and below up to constants set by G (an error bound). max() includes it, so
/// everything certified by max() <= tolerance is a solution to that accuracy in the caller's units.
/// For FrictionModel::Coulomb, y_i is replaced by y^_i = y_i + mu_i ||y_t,i|| e_n in dual,
/// complementarity and naturalMap (the scales stay those of y): zero exactly at the solutions of
/// the Coulomb problem and first order in every deviation (the problem is not monotone, so the
/// error bound holds near nondegenerate solutions only).
/// A ratio with a zero scale is 0 (its numerator is then 0 too; in naturalMap a zero scale counts
/// as 1). All four are invariant under f -> a f, c -> a c and under G -> b G, c -> b c; they are
/// +inf if anything is not finite, a mu_i is not > 0, the model is not a FrictionModel value or the
/// sizes are inconsistent (G 3nc x 3nc, c and f 3nc, mu nc).
struct ConeQpResidual {
  double primal = 0.0;
  double dual = 0.0;
  double complementarity = 0.0;
  double naturalMap = 0.0;
  double forceScale = 0.0;     ///< F [N s]
  double velocityScale = 0.0;  ///< V [m/s]
  double max() const;          ///< the largest of the four measures
};

ConeQpResidual coneQpResidual(const Eigen::Ref<const Eigen::MatrixXd>& G,
                              const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& mu,
                              const Eigen::Ref<const Eigen::VectorXd>& f,
                              FrictionModel model = FrictionModel::Relaxed);

/// Contact regimes at a solution.
///   Separated: f_i = 0, y_i strictly inside K*    (the foot leaves or stays off the ground)
///   Stick:     f_i strictly inside K, y_i = 0     (no slip)
///   Slide:     f_i on the boundary of K, f_i != 0; y_i on the boundary of K*, y_i != 0, opposed
///   Boundary:  within `tolerance` of two regimes (e.g. f_i = 0 and y_i = 0, or f_i at the edge of
///              the cone with y_i = 0); derivatives are not unique there
/// For FrictionModel::Coulomb read y^_i for y_i: separated is f_i = 0 with y_n > 0, slide is
/// y_n = 0 with f_t = -mu_i f_n y_t / ||y_t||.
/// The regime is read from the natural-map point z_i = f_i / F - y_i / V (F, V the scales of
/// coneQpResidual): at a solution z_i is in K_mu_i (stick), in the polar cone -K_mu_i* (separated)
/// or in between (slide), exactly the regions of cone_projection.hpp for mu_i, so the regime is
/// also the branch of D = dPi/dz used by the implicit derivative. `margin` [-] is the distance of
/// z_i to the nearest region boundary (mu = mu_i):
///   Stick: (mu f_n - ||f_t||) / (F sqrt(1+mu^2))      Separated: (y_n - mu ||y_t||) / (V sqrt(1+mu^2))
///   Slide: min(||f_i|| / F, ||y_i|| / V)
/// Boundary is reported when margin <= tolerance. Meaningful for solutions only (residual small).
enum class ContactRegime { Separated, Stick, Slide, Boundary };

const char* toString(ContactRegime regime);

struct ContactRegimeInfo {
  ContactRegime regime = ContactRegime::Boundary;
  double margin = 0.0;  ///< distance to the nearest regime boundary [-], see above
};

/// One contact, given its impulse f_i, velocity y_i, its coefficient mu = mu_i and the problem's
/// scales (zero scales count as 1). For the Coulomb problem pass y^_i = deSaxceVelocity(y_i, mu_i)
/// as y.
ContactRegimeInfo classifyContact(const Eigen::Vector3d& f, const Eigen::Vector3d& y, double mu,
                                  double forceScale, double velocityScale, double tolerance = 1e-6);

/// All contacts of (G, c, mu) at f into `out` (nc entries; min(out.size(), nc, mu.size()) are
/// written), contact i with its coefficient mu[i], for the problem of the given friction model.
void classifyContacts(const Eigen::Ref<const Eigen::MatrixXd>& G,
                      const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& mu,
                      const Eigen::Ref<const Eigen::VectorXd>& f, std::span<ContactRegimeInfo> out,
                      double tolerance = 1e-6, FrictionModel model = FrictionModel::Relaxed);

/// Solver for problems of up to maxContacts contacts. The workspace is sized at construction;
/// solve() never allocates. One solver per thread.
class ConeQpSolver {
 public:
  explicit ConeQpSolver(int maxContacts);

  int maxContacts() const { return maxContacts_; }

  /// Solves (1) (model Relaxed) or the Coulomb problem (model Coulomb) for nc = c.size() / 3 <=
  /// maxContacts() contacts. G must be symmetric positive definite (3nc x 3nc; y = G f + c uses G
  /// as given, the factorizations read its lower blocks, so an unsymmetric G shows up as
  /// non-convergence), mu of size nc with every mu_i finite and > 0, f of size 3nc.
  /// On return f holds the best iterate found (by the residual of `model`); insideCone(f_i, mu_i)
  /// holds for every contact, whatever the status, and f is never NaN. If
  /// options.useInitialGuess, f on entry is the initial guess.
  ConeQpResult solve(const Eigen::Ref<const Eigen::MatrixXd>& G,
                     const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& mu,
                     Eigen::Ref<Eigen::VectorXd> f, const ConeQpOptions& options = {},
                     FrictionModel model = FrictionModel::Relaxed);

 private:
  // A certified iterate in the caller's units and its residual max().
  struct Incumbent {
    Eigen::VectorXd f;
    double residual = 0.0;
  };
  struct Problem;  // the caller's G, c, mu, options and model for one solve (cone_qp.cpp)

  ConeQpStatus solveRelaxed(const Problem& pb, bool warm);
  ConeQpStatus solveCoulomb(const Problem& pb, bool warm);
  bool normalize(const Problem& pb);
  void normalizeGuess(const Eigen::VectorXd& f);
  double offerZero(const Problem& pb);
  double offer(const Problem& pb, const Eigen::VectorXd& f);
  double certify(const Problem& pb, const Eigen::VectorXd& u);
  bool newtonSolve(const Problem& pb, const Eigen::VectorXd& start);
  bool newtonStep(const Problem& pb);
  double naturalMap(const Problem& pb, const Eigen::VectorXd& u, Eigen::VectorXd& zarg,
                    Eigen::VectorXd& F) const;
  ConeQpStatus interiorPoint(const Problem& pb);
  bool initialPoint();
  bool computeScalings();

  int maxContacts_;
  int n_ = 0;           // 3 nc of the current solve
  int nc_ = 0;
  double alpha_ = 1.0;  // impulse scale of the normalization: f = alpha_ T u [N s]
  ConeQpResult result_;

  // Normalized problem in Lorentz-cone coordinates: P = T G T, q = T c / alpha_, T = diag(t_).
  Eigen::MatrixXd P_, H_, newtonMatrix_;
  Eigen::VectorXd t_, q_;
  // Interior-point iterate (x primal, z dual) and directions.
  Eigen::VectorXd x_, z_, rd_, dx_, dz_, dxAff_, dzAff_, lambda_, xi_, rhs_;
  // Per-cone Nesterov-Todd scaling W_i = beta_i (2 v_i v_i^T - J), W_i^2 = beta_i^2 (2 w_i w_i^T - J).
  Eigen::Matrix3Xd scaleV_, scaleW_;
  Eigen::VectorXd scaleBeta_;
  // Newton on the natural map: iterate, trial point, step; per contact the region of the
  // natural-map point, the eigenbasis of D (basis_, 3 x 3nc) and the row operator V^T dw^/dw
  // (rows_; Coulomb, where it is not V^T); the diagonal term of the reduced system, the fixed part
  // of the step, a product buffer and the row pivots of the LU (Coulomb).
  Eigen::VectorXd u_, uTrial_, zarg_, zargTrial_, F_, FTrial_, step_;
  std::vector<ConeRegion> regions_;
  std::vector<char> sheared_;  // Coulomb: dw^_i/dw_i != I (sliding velocity), rows_ holds V^T dw^/dw
  Eigen::Matrix3Xd basis_, rows_;
  Eigen::VectorXd diagonal_, fixedStep_, work_;
  Eigen::VectorXi pivots_;
  // Best certified iterate of the solve (best_), of the current inner relaxed solve of the
  // Coulomb fixed point (inner_), the candidate being certified, the guess in the caller's units,
  // the fixed-point iterate and the shifted free velocity c + s e_n.
  Incumbent best_, inner_;
  Eigen::VectorXd candidate_, guess_, iterate_, shifted_;
};

}  // namespace glissade
