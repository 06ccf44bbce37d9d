#include "glissade/contact/cone_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "block_cholesky.hpp"
#include "dense_lu.hpp"
#include "glissade/contact/cone_projection.hpp"
#include "glissade/contact/contact_model.hpp"
#include "glissade/contact/de_saxce.hpp"
#include "glissade/numerics/finite.hpp"
#include "lorentz_cone.hpp"

namespace glissade {

namespace {

using Eigen::Index;
using Vec3 = Eigen::Vector3d;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Interior-point iterates move this fraction of the way to the cone boundary.
constexpr double kStepFraction = 0.99;
// Below this step length the interior-point iteration has stalled.
constexpr double kMinStep = 1e-12;
// Armijo constant and number of halvings of the Newton line search on ||F||: few for the relaxed
// problem (more were measured and do not pay), more for the nonconvex Coulomb problem, where they
// remove most fallbacks to the fixed point.
constexpr double kArmijo = 1e-4;
constexpr int kLineSearchSteps = 4;
constexpr int kCoulombLineSearchSteps = 12;

Vec3 segment3(const Eigen::VectorXd& v, Index i) { return v.segment<3>(3 * i); }

struct RawResidual {
  double maxDistF = 0.0, maxDistY = 0.0, maxComp = 0.0, maxNatural = 0.0;
  double forceScale = 0.0, velocityScale = 0.0;
};

// The maxima of coneQpResidual before normalization (the natural map is already relative), in two
// passes over G by 3x3 blocks: the scales first (the natural map needs V), then y = G f + c
// contact by contact. Together the passes do the work of one: |G| |f| in the first, G f in the
// second.
RawResidual rawResidual(const Eigen::Ref<const Eigen::MatrixXd>& G,
                        const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& mu,
                        const Eigen::Ref<const Eigen::VectorXd>& f, FrictionModel model) {
  RawResidual r;
  const Index nc = c.size() / 3;
  if (nc == 0) return r;
  r.forceScale = f.cwiseAbs().maxCoeff();
  r.velocityScale = c.cwiseAbs().maxCoeff();
  for (Index i = 0; i < nc; ++i) {
    Vec3 magnitude = Vec3::Zero();  // sum_l |G_kl f_l| for the three rows of contact i
    for (Index j = 0; j < nc; ++j) {
      magnitude.noalias() += G.block<3, 3>(3 * i, 3 * j).cwiseAbs() * f.segment<3>(3 * j).cwiseAbs();
    }
    r.velocityScale = std::max(r.velocityScale, magnitude.maxCoeff());
  }
  // Zero scales count as 1: f = 0 (resp. y = 0) exactly then, so the ratio is 0 either way.
  const double invF = r.forceScale > 0.0 ? 1.0 / r.forceScale : 1.0;
  const double invV = r.velocityScale > 0.0 ? 1.0 / r.velocityScale : 1.0;
  for (Index i = 0; i < nc; ++i) {
    Vec3 y = c.segment<3>(3 * i);
    for (Index j = 0; j < nc; ++j) y.noalias() += G.block<3, 3>(3 * i, 3 * j) * f.segment<3>(3 * j);
    const double mui = mu[i];
    if (model == FrictionModel::Coulomb) y = deSaxceVelocity(y, mui);
    const Vec3 fi = f.segment<3>(3 * i);
    r.maxDistF = std::max(r.maxDistF, (fi - projectOntoCone(fi, mui)).norm());
    r.maxDistY = std::max(r.maxDistY, (y - projectOntoCone(y, 1.0 / mui)).norm());
    r.maxComp = std::max(r.maxComp, std::abs(fi.dot(y)));
    const Vec3 fr = invF * fi;
    r.maxNatural = std::max(r.maxNatural, (fr - projectOntoCone(fr - invV * y, mui)).norm());
  }
  return r;
}

ConeQpResidual normalizeResidual(const RawResidual& raw) {
  ConeQpResidual r;
  r.forceScale = raw.forceScale;
  r.velocityScale = raw.velocityScale;
  const double F = raw.forceScale, V = raw.velocityScale;
  r.primal = F > 0.0 ? raw.maxDistF / F : 0.0;
  r.dual = V > 0.0 ? raw.maxDistY / V : 0.0;
  r.complementarity = (F > 0.0 && V > 0.0) ? raw.maxComp / F / V : 0.0;
  r.naturalMap = raw.maxNatural;
  if (!(std::isfinite(r.max()) && std::isfinite(F) && std::isfinite(V))) {
    r.primal = r.dual = r.complementarity = r.naturalMap = kInf;
  }
  return r;
}

bool validModel(FrictionModel model) {
  return model == FrictionModel::Relaxed || model == FrictionModel::Coulomb;
}

// One coefficient per contact, each finite and > 0.
bool validMu(const Eigen::Ref<const Eigen::VectorXd>& mu, Index nc) {
  if (mu.size() != nc) return false;
  for (Index i = 0; i < nc; ++i)
    if (!(std::isfinite(mu[i]) && mu[i] > 0.0)) return false;
  return true;
}

}  // namespace

const char* toString(FrictionModel model) {
  switch (model) {
    case FrictionModel::Relaxed: return "relaxed";
    case FrictionModel::Coulomb: return "coulomb";
  }
  return "unknown";
}

std::optional<FrictionModel> frictionModelFromString(std::string_view name) {
  for (const FrictionModel model : {FrictionModel::Relaxed, FrictionModel::Coulomb})
    if (name == toString(model)) return model;
  return std::nullopt;
}

const char* toString(ConeQpStatus status) {
  switch (status) {
    case ConeQpStatus::Converged: return "converged";
    case ConeQpStatus::MaxIterations: return "max-iterations";
    case ConeQpStatus::NumericalFailure: return "numerical-failure";
    case ConeQpStatus::NonFiniteInput: return "non-finite-input";
    case ConeQpStatus::InvalidInput: return "invalid-input";
  }
  return "unknown";
}

const char* toString(ContactRegime regime) {
  switch (regime) {
    case ContactRegime::Separated: return "separated";
    case ContactRegime::Stick: return "stick";
    case ContactRegime::Slide: return "slide";
    case ContactRegime::Boundary: return "boundary";
  }
  return "unknown";
}

double ConeQpResidual::max() const { return std::max({primal, dual, complementarity, naturalMap}); }

ConeQpResidual coneQpResidual(const Eigen::Ref<const Eigen::MatrixXd>& G,
                              const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& mu,
                              const Eigen::Ref<const Eigen::VectorXd>& f, FrictionModel model) {
  const Index n = c.size();
  const bool sizesOk = n % 3 == 0 && G.rows() == n && G.cols() == n && f.size() == n;
  if (!(sizesOk && validModel(model) && allEntriesFinite(G) && allEntriesFinite(c) && allEntriesFinite(f) &&
        validMu(mu, n / 3))) {
    ConeQpResidual r;
    r.primal = r.dual = r.complementarity = r.naturalMap = kInf;
    return r;
  }
  return normalizeResidual(rawResidual(G, c, mu, f, model));
}

ContactRegimeInfo classifyContact(const Eigen::Vector3d& f, const Eigen::Vector3d& y, double mu,
                                  double forceScale, double velocityScale, double tolerance) {
  const double F = forceScale > 0.0 ? forceScale : 1.0;
  const double V = velocityScale > 0.0 ? velocityScale : 1.0;
  const Vec3 z = f / F - y / V;  // natural-map point: f = Pi(z), -y = Pi_polar(z) at a solution
  const double s = std::sqrt(z[0] * z[0] + z[1] * z[1]);
  const double root = std::sqrt(1.0 + mu * mu);
  ContactRegimeInfo info;
  switch (coneRegion(z, mu)) {
    case ConeRegion::Interior:
      info = {ContactRegime::Stick, (mu * z[2] - s) / root};
      break;
    case ConeRegion::Polar:
      info = {ContactRegime::Separated, (-z[2] - mu * s) / root};
      break;
    case ConeRegion::Boundary: {
      const Vec3 p = projectOntoCone(z, mu);
      info = {ContactRegime::Slide, std::min(p.norm(), (z - p).norm())};
      break;
    }
  }
  if (!(info.margin > tolerance)) info.regime = ContactRegime::Boundary;
  return info;
}

void classifyContacts(const Eigen::Ref<const Eigen::MatrixXd>& G,
                      const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& mu,
                      const Eigen::Ref<const Eigen::VectorXd>& f, std::span<ContactRegimeInfo> out,
                      double tolerance, FrictionModel model) {
  const ConeQpResidual scales = coneQpResidual(G, c, mu, f);
  const Index nc = std::min({static_cast<Index>(out.size()), c.size() / 3, mu.size()});
  for (Index i = 0; i < nc; ++i) {
    Vec3 y = G.middleRows<3>(3 * i) * f + c.segment<3>(3 * i);
    if (model == FrictionModel::Coulomb) y = deSaxceVelocity(y, mu[i]);
    out[i] = classifyContact(f.segment<3>(3 * i), y, mu[i], scales.forceScale, scales.velocityScale,
                             tolerance);
  }
}

// ---------------------------------------------------------------------------------------------
// Solver
//
// Normalization. With T = diag(t), t = sigma_i (1, 1, 1/mu_i) on contact i and f = alpha T u:
//   u_i in L (standard Lorentz cone)  <=>  f_i in K_mu_i,   T_i y_i / alpha in L  <=>  y_i in K_mu_i*,
//   u^T (T y / alpha) = f^T y / alpha^2,
// so (1) is equivalent to  min 1/2 u^T P u + q^T u, u in L^nc  with P = T G T, q = T c / alpha.
// sigma_i = sqrt(3 / trace(S G_ii S)), S = diag(1, 1, 1/mu_i), gives P's diagonal blocks trace 3
// (per-contact Jacobi equilibration: the 3e-5 .. 300 range of the normal entries disappears), and
// alpha = ||T c||_inf gives ||q||_inf = 1. For the Coulomb problem, w = T y / alpha = P u + q has
// the modified velocity T y^ / alpha = w + ||w_t|| e_n: De Saxce's map with mu = 1. Every
// coefficient mu_i is thus absorbed into T: the normalized problem has the same cone for every
// contact.

struct ConeQpSolver::Problem {
  const Eigen::Ref<const Eigen::MatrixXd>& G;
  const Eigen::Ref<const Eigen::VectorXd>& c;
  const Eigen::Ref<const Eigen::VectorXd>& mu;  // nc coefficients
  const ConeQpOptions& options;
  FrictionModel model;
  Incumbent& incumbent;  // where the certified iterates of this problem go
};

ConeQpSolver::ConeQpSolver(int maxContacts) : maxContacts_(std::max(0, maxContacts)) {
  const Index n = 3 * maxContacts_;
  for (Eigen::MatrixXd* m : {&P_, &H_, &newtonMatrix_}) m->setZero(n, n);
  for (Eigen::VectorXd* v : {&t_, &q_, &x_, &z_, &rd_, &dx_, &dz_, &dxAff_, &dzAff_, &lambda_,
                             &xi_, &rhs_, &u_, &uTrial_, &zarg_, &zargTrial_, &F_, &FTrial_,
                             &step_, &diagonal_, &fixedStep_, &work_, &best_.f, &inner_.f,
                             &candidate_, &guess_, &iterate_, &shifted_}) {
    v->setZero(n);
  }
  scaleV_.setZero(3, maxContacts_);
  scaleW_.setZero(3, maxContacts_);
  scaleBeta_.setOnes(maxContacts_);
  basis_.setZero(3, n);
  rows_.setZero(3, n);
  pivots_.setZero(n);
  regions_.assign(static_cast<std::size_t>(maxContacts_), ConeRegion::Interior);
  sheared_.assign(static_cast<std::size_t>(maxContacts_), 0);
}

ConeQpResult ConeQpSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                 const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& mu,
                                 Eigen::Ref<Eigen::VectorXd> f, const ConeQpOptions& options,
                                 FrictionModel model) {
  result_ = ConeQpResult{};
  result_.residual = kInf;
  const Index n = c.size();
  const bool sizesOk = n % 3 == 0 && n <= 3 * maxContacts_ && G.rows() == n && G.cols() == n &&
                       f.size() == n;
  if (!sizesOk || !validMu(mu, n / 3) || !validModel(model) ||
      invalidConeQpOption(options) != nullptr) {
    f.setZero();
    result_.status = ConeQpStatus::InvalidInput;
    return result_;
  }
  if (!(allEntriesFinite(G) && allEntriesFinite(c))) {
    f.setZero();
    result_.status = ConeQpStatus::NonFiniteInput;
    return result_;
  }
  n_ = static_cast<int>(n);
  nc_ = n_ / 3;
  const bool warm = options.useInitialGuess && allEntriesFinite(f);
  if (warm) guess_.head(n) = f;
  const Problem pb{G, c, mu, options, model, best_};
  result_.status = model == FrictionModel::Coulomb ? solveCoulomb(pb, warm) : solveRelaxed(pb, warm);
  f = best_.f.head(n);
  result_.residual = best_.residual;
  return result_;
}

// The relaxed problem (1): f = 0, then Newton from the guess (warm) or from f = 0, whose first
// regime guess is read off c: stick where -c_i is in K, separated where c_i is in K*, slide in
// between. The interior-point method takes over if Newton does not converge.
ConeQpStatus ConeQpSolver::solveRelaxed(const Problem& pb, bool warm) {
  // f = 0 is the first candidate: exact when every free velocity c_i is already in K*.
  pb.incumbent.residual = kInf;
  if (offerZero(pb) <= pb.options.tolerance) return ConeQpStatus::Converged;
  if (!normalize(pb)) return ConeQpStatus::NumericalFailure;
  if (pb.options.maxNewtonIterations > 0) {
    if (warm) {
      normalizeGuess(guess_);
    } else {
      u_.head(n_).setZero();
    }
    if (newtonSolve(pb, u_)) return ConeQpStatus::Converged;
  }
  return interiorPoint(pb);
}

// The Coulomb problem. Newton on the De Saxce natural map from the guess (warm: a certified guess
// is returned as it is, before f = 0, since several solutions may exist and the caller's branch is
// kept), then f = 0 (exact when every c_n >= 0: y^_i = c_i + mu_i |c_t,i| e_n is then in K*), then
// (cold) Newton from f = 0. If Newton fails, the fixed point over the shifts: s_i = mu_i ||y_t,i||
// at the current iterate, the relaxed problem with c_n,i + s_i solved warm from it; at a fixed
// point (s_i = mu_i ||y_t,i||) its solution solves the Coulomb problem. The fixed point converges
// linearly at best (it contracts at about mu^2 G_tt / (G_nn + mu^2 G_tt) for one decoupled
// contact) and need not converge, so Newton is retried from its iterates, as the interior point
// hands over to Newton in the relaxed solve. Every iterate is certified with the Coulomb residual;
// the best one is returned.
ConeQpStatus ConeQpSolver::solveCoulomb(const Problem& pb, bool warm) {
  const Index n = n_;
  const ConeQpOptions& o = pb.options;
  const bool newton = o.maxCoulombIterations > 0;
  pb.incumbent.residual = kInf;
  if (warm && newton && normalize(pb)) {
    normalizeGuess(guess_);
    if (newtonSolve(pb, u_)) return ConeQpStatus::Converged;
  }
  if (offerZero(pb) <= o.tolerance) return ConeQpStatus::Converged;
  if (!normalize(pb)) return ConeQpStatus::NumericalFailure;
  if (!warm && newton) {
    u_.head(n).setZero();
    if (newtonSolve(pb, u_)) return ConeQpStatus::Converged;
  }
  // s = 0 first: the relaxed solution of (1), then Newton from it at once; later attempts wait for
  // a 100x smaller residual than the last one.
  double polishAt = kInf;
  iterate_.head(n) = pb.incumbent.f.head(n);
  for (int k = 0; k < o.maxFixedPointIterations; ++k) {
    shifted_.head(n) = pb.c;
    if (k > 0) {
      for (Index i = 0; i < nc_; ++i) {
        const Vec3 y = pb.G.middleRows<3>(3 * i) * iterate_.head(n) + pb.c.segment<3>(3 * i);
        shifted_[3 * i + 2] += pb.mu[i] * std::sqrt(y[0] * y[0] + y[1] * y[1]);
      }
    }
    guess_.head(n) = iterate_.head(n);
    const Eigen::Ref<const Eigen::VectorXd> shifted(shifted_.head(n));
    solveRelaxed(Problem{pb.G, shifted, pb.mu, o, FrictionModel::Relaxed, inner_}, true);
    ++result_.fixedPointIterations;
    iterate_.head(n) = inner_.f.head(n);
    const double r = offer(pb, iterate_);
    if (r <= o.tolerance) return ConeQpStatus::Converged;
    if (newton && r <= polishAt) {
      if (!normalize(pb)) return ConeQpStatus::NumericalFailure;
      normalizeGuess(iterate_);
      if (newtonSolve(pb, u_)) return ConeQpStatus::Converged;
      polishAt = 1e-2 * r;
    }
  }
  return ConeQpStatus::MaxIterations;
}

bool ConeQpSolver::normalize(const Problem& pb) {
  const Index n = n_;
  for (Index i = 0; i < nc_; ++i) {
    const Index k = 3 * i;
    const double mu = pb.mu[i];
    const double trace = pb.G(k, k) + pb.G(k + 1, k + 1) + pb.G(k + 2, k + 2) / (mu * mu);
    if (!(trace > 0.0 && std::isfinite(trace))) return false;  // G is not positive definite
    const double sigma = std::sqrt(3.0 / trace);
    t_.segment<3>(k) << sigma, sigma, sigma / mu;
  }
  const auto t = t_.head(n);
  P_.topLeftCorner(n, n) = t.asDiagonal() * pb.G * t.asDiagonal();
  q_.head(n) = t.cwiseProduct(pb.c);
  alpha_ = q_.head(n).cwiseAbs().maxCoeff();
  if (!(alpha_ > 0.0 && std::isfinite(alpha_))) return false;
  q_.head(n) /= alpha_;
  return true;
}

// u_ = T^-1 f / alpha, f in the caller's units (finite).
void ConeQpSolver::normalizeGuess(const Eigen::VectorXd& f) {
  u_.head(n_) = f.head(n_).cwiseQuotient(t_.head(n_)) / alpha_;
}

// Offers f = 0 to pb's incumbent; returns its residual.
double ConeQpSolver::offerZero(const Problem& pb) {
  candidate_.head(n_).setZero();
  return offer(pb, candidate_);
}

// Certifies f (caller's units) for pb and keeps it if it beats pb's incumbent.
double ConeQpSolver::offer(const Problem& pb, const Eigen::VectorXd& f) {
  const auto fc = f.head(n_);
  const double r = normalizeResidual(rawResidual(pb.G, pb.c, pb.mu, fc, pb.model)).max();
  if (r < pb.incumbent.residual) {
    pb.incumbent.residual = r;
    pb.incumbent.f.head(n_) = fc;
  }
  return r;
}

double ConeQpSolver::certify(const Problem& pb, const Eigen::VectorXd& u) {
  for (Index i = 0; i < nc_; ++i) {
    // f_i = alpha T_i Pi_L(u_i), then made to pass the floating-point cone test exactly.
    Vec3 fi = alpha_ * t_.segment<3>(3 * i).cwiseProduct(projectOntoCone(segment3(u, i), 1.0));
    enforceInsideCone(fi, pb.mu[i]);
    candidate_.segment<3>(3 * i) = fi;
  }
  if (!allEntriesFinite(candidate_.head(n_))) return kInf;
  return offer(pb, candidate_);
}

double ConeQpSolver::naturalMap(const Problem& pb, const Eigen::VectorXd& u,
                                Eigen::VectorXd& zarg, Eigen::VectorXd& F) const {
  const Index n = n_;
  // zarg = u - w^, F = u - Pi_L(zarg)   (rho = 1 in normalized coordinates), w = P u + q and
  // w^ = w (relaxed) or w + ||w_t|| e_n (Coulomb).
  zarg.head(n).noalias() = -(P_.topLeftCorner(n, n) * u.head(n));
  zarg.head(n) += u.head(n) - q_.head(n);
  const bool coulomb = pb.model == FrictionModel::Coulomb;
  for (Index i = 0; i < nc_; ++i) {
    if (coulomb) zarg[3 * i + 2] -= lorentz::tangentNorm(segment3(u, i) - segment3(zarg, i));
    F.segment<3>(3 * i) = segment3(u, i) - projectOntoCone(segment3(zarg, i), 1.0);
  }
  const double norm = F.head(n).norm();
  return std::isfinite(norm) ? norm : kInf;
}

// Semismooth Newton on the natural map F(u) = u - Pi_L(u - w^(u)) from Pi_L(start), with a
// backtracking line search on ||F||. Relaxed (w^ = P u + q): locally quadratic, Pi_L is strongly
// semismooth and every generalized Jacobian is nonsingular (see newtonStep). Coulomb: locally
// quadratic at solutions where the generalized Jacobian is nonsingular (w^ is piecewise smooth);
// no global guarantee. Returns true once an iterate is certified; false after the iteration limit
// of the model, a failed line search or a failed factorization.
bool ConeQpSolver::newtonSolve(const Problem& pb, const Eigen::VectorXd& start) {
  const Index n = n_;
  const bool coulomb = pb.model == FrictionModel::Coulomb;
  const int maxIterations = coulomb ? pb.options.maxCoulombIterations : pb.options.maxNewtonIterations;
  const int lineSearchSteps = coulomb ? kCoulombLineSearchSteps : kLineSearchSteps;
  int& counter = coulomb ? result_.coulombIterations : result_.newtonIterations;
  for (Index i = 0; i < nc_; ++i) u_.segment<3>(3 * i) = projectOntoCone(segment3(start, i), 1.0);
  double normF = naturalMap(pb, u_, zarg_, F_);
  for (int iteration = 0;; ++iteration) {
    if (certify(pb, u_) <= pb.options.tolerance) return true;
    if (iteration == maxIterations || !std::isfinite(normF)) return false;
    if (!newtonStep(pb)) return false;
    double t = 1.0, normTrial = kInf;
    bool accepted = false;
    for (int k = 0; k < lineSearchSteps && !accepted; ++k, t *= 0.5) {
      uTrial_.head(n) = u_.head(n) + t * step_.head(n);
      normTrial = naturalMap(pb, uTrial_, zargTrial_, FTrial_);
      accepted = normTrial <= (1.0 - kArmijo * t) * normF;
    }
    if (!accepted) return false;
    u_.swap(uTrial_);
    zarg_.swap(zargTrial_);
    F_.swap(FTrial_);
    normF = normTrial;
    ++counter;
  }
}

// The Newton step (I - D + D R P) step = -F at the current zarg_, F_, with R = I (relaxed) or the
// block-diagonal R_i = dw^_i/dw_i = I + e_n u_i^T (Coulomb, de_saxce.hpp with mu = 1). D_i =
// dPi_L(zarg_i) is symmetric with eigenpairs (lambda, e), lambda in [0, 1] (cone_projection.hpp,
// mu = 1):
//   stick: D = I;   separated: D = 0;
//   slide: ray r = (u, 1)/sqrt2 (lambda 1), tangent e = (u_perp, 0) (lambda k), normal
//          n = (u, -1)/sqrt2 (lambda 0),  u = zarg_t / |zarg_t|,  k = (zarg_n + |zarg_t|)/(2 |zarg_t|).
// Along e, row i of the system reads (1 - lambda) e^T step_i + lambda e^T R_i (P step)_i = -e^T F_i:
// components with lambda = 0 are fixed (e^T step_i = -e^T F_i), the others give, in the
// coordinates a_i = V_i^T step_i (V_i = [eigenvectors]),
//   (V^T R P V + Sigma)_ff a_f = -(V^T F / lambda)_f - (V^T R P V)_fx a_x,  Sigma = diag((1 - lambda)/lambda).
// Relaxed: a symmetric positive definite system (a principal submatrix of V^T P V > 0 plus
// Sigma >= 0): the Jacobian is nonsingular and one block Cholesky of the lower blocks solves it.
// Coulomb: R makes it unsymmetric and possibly singular (e.g. a sliding contact whose normal row
// e_n^T P r vanishes, the Painleve-like degeneracy of docs/contact_solver.md): a full LU with
// partial pivoting, failure when a pivot vanishes. Fixed components keep identity rows, so the
// system stays in 3x3 blocks.
bool ConeQpSolver::newtonStep(const Problem& pb) {
  const Index n = n_;
  const bool coulomb = pb.model == FrictionModel::Coulomb;
  const double r2 = std::sqrt(0.5);
  for (Index i = 0; i < nc_; ++i) {
    const Vec3 z = segment3(zarg_, i);
    const ConeRegion region = coneRegion(z, 1.0);
    regions_[i] = region;
    Eigen::Matrix3d V = Eigen::Matrix3d::Identity();
    Vec3 lambda = Vec3::Ones();
    if (region == ConeRegion::Polar) {
      lambda.setZero();
    } else if (region == ConeRegion::Boundary) {
      const double s = lorentz::tangentNorm(z);
      const double ux = z[0] / s, uy = z[1] / s;
      V << r2 * ux, -uy, r2 * ux,  // columns: ray, tangent, normal
          r2 * uy, ux, r2 * uy,    //
          r2, 0.0, -r2;
      lambda << 1.0, (z[2] + s) / (2.0 * s), 0.0;
    }
    basis_.middleCols<3>(3 * i) = V;
    // Row operator V_i^T R_i; plain rows (V_i = R_i = I) skip it. w_t = (u - zarg)_t.
    const Vec3 w = segment3(u_, i) - z;
    sheared_[i] = coulomb && region != ConeRegion::Polar && lorentz::tangentNorm(w) > 0.0;
    if (sheared_[i]) {
      rows_.middleCols<3>(3 * i) = V.transpose() * deSaxceJacobian(w, 1.0);
    } else {
      rows_.middleCols<3>(3 * i) = V.transpose();
    }
    const Vec3 a = V.transpose() * segment3(F_, i);
    Vec3 fixed = Vec3::Zero();
    for (Index k = 0; k < 3; ++k) {
      if (lambda[k] > 0.0) {
        rhs_[3 * i + k] = -a[k] / lambda[k];
        diagonal_[3 * i + k] = (1.0 - lambda[k]) / lambda[k];  // Sigma
      } else {
        fixed[k] = rhs_[3 * i + k] = -a[k];
        diagonal_[3 * i + k] = 1.0;  // identity row of a fixed component
      }
    }
    fixedStep_.segment<3>(3 * i) = V * fixed;
  }
  const auto plain = [&](Index i) { return regions_[i] == ConeRegion::Interior && !sheared_[i]; };
  // Fixed components to the right-hand side of the free ones: rhs_f -= (V^T R P fixedStep)_f.
  const auto P = P_.topLeftCorner(n, n);
  work_.head(n).noalias() = P * fixedStep_.head(n);
  for (Index i = 0; i < nc_; ++i) {
    if (regions_[i] == ConeRegion::Polar) continue;
    const Vec3 w = plain(i) ? segment3(work_, i) : Vec3(rows_.middleCols<3>(3 * i) * segment3(work_, i));
    rhs_.segment<2>(3 * i) -= w.head<2>();
    if (regions_[i] == ConeRegion::Interior) rhs_[3 * i + 2] -= w[2];
  }
  // Reduced matrix: V_i^T R_i P_ij V_j restricted to free components (V = I for stick; a
  // separated contact and the normal component of a sliding one are fixed), plus diagonal_.
  // Relaxed: lower blocks only (symmetric); Coulomb: all blocks.
  auto A = newtonMatrix_.topLeftCorner(n, n);
  for (Index j = 0; j < nc_; ++j) {
    for (Index i = coulomb ? 0 : j; i < nc_; ++i) {
      auto Aij = A.block<3, 3>(3 * i, 3 * j);
      if (regions_[i] == ConeRegion::Polar || regions_[j] == ConeRegion::Polar) {
        Aij.setZero();
        continue;
      }
      Eigen::Matrix3d B = P.block<3, 3>(3 * i, 3 * j);
      if (!plain(i)) {
        B = rows_.middleCols<3>(3 * i) * B;
        if (regions_[i] == ConeRegion::Boundary) B.row(2).setZero();
      }
      if (regions_[j] == ConeRegion::Boundary) {
        B = B * basis_.middleCols<3>(3 * j);
        B.col(2).setZero();
      }
      Aij = B;
    }
    A.diagonal().segment<3>(3 * j) += diagonal_.segment<3>(3 * j);
  }
  if (coulomb) {
    if (!denselu::luInPlace(A, pivots_.head(n))) return false;
    denselu::luSolveInPlace(A, pivots_.head(n), rhs_.head(n));
  } else {
    if (!blockchol::blockCholeskyInPlace(A)) return false;
    blockchol::blockCholeskySolveInPlace(A, rhs_.head(n));
  }
  for (Index i = 0; i < nc_; ++i) {
    step_.segment<3>(3 * i) = basis_.middleCols<3>(3 * i) * segment3(rhs_, i);
  }
  return allEntriesFinite(step_.head(n));
}

// Starting point (the default of CVXOPT's coneqp): x0 = -(P + I)^-1 q, z0 = P x0 + q = -x0, each
// shifted along e to be strictly inside the cones (by 1 + the largest violation, if any).
bool ConeQpSolver::initialPoint() {
  const Index n = n_;
  auto H = H_.topLeftCorner(n, n);
  H = P_.topLeftCorner(n, n);
  H.diagonal().array() += 1.0;
  if (!blockchol::blockCholeskyInPlace(H)) return false;
  x_.head(n) = -q_.head(n);
  blockchol::blockCholeskySolveInPlace(H, x_.head(n));
  z_.head(n) = -x_.head(n);
  for (Eigen::VectorXd* v : {&x_, &z_}) {
    double violation = -kInf;
    for (Index i = 0; i < nc_; ++i) {
      const Vec3 vi = segment3(*v, i);
      violation = std::max(violation, lorentz::tangentNorm(vi) - vi[2]);
    }
    if (violation >= 0.0) {
      for (Index i = 0; i < nc_; ++i) (*v)[3 * i + 2] += 1.0 + violation;
    }
  }
  return true;
}

bool ConeQpSolver::computeScalings() {
  for (Index i = 0; i < nc_; ++i) {
    Vec3 v, w;
    double beta = 1.0;
    const Vec3 xi = segment3(x_, i);
    if (!lorentz::ntScaling(xi, segment3(z_, i), v, w, beta)) return false;
    scaleV_.col(i) = v;
    scaleW_.col(i) = w;
    scaleBeta_[i] = beta;
    lambda_.segment<3>(3 * i) = lorentz::applyW(v, beta, xi);
  }
  return true;
}

// Primal-dual interior-point method for  min 1/2 u^T P u + q^T u, u in L^nc  (x primal, z dual
// multiplier; KKT: P x + q - z = 0, x, z in L^nc, x o z = 0), Mehrotra predictor-corrector with
// Nesterov-Todd scaling and a common primal-dual step. With lambda = W x = W^-1 z, each direction
// solves
//   P dx - dz = -rd,   lambda o (W dx + W^-1 dz) = rc
// => (P + W^2) dx = -rd + W xi,  dz = W (xi - W dx),  xi = lambda o^-1 rc,
// with rc = -lambda o lambda (predictor) and rc = -lambda o lambda - (W dxa) o (W^-1 dza)
// + sigma mu e (corrector). P + W^2 is symmetric positive definite: one Cholesky per iteration.
// Each iterate is certified; once its residual is below the polish threshold the Newton polish
// takes over, and the interior-point iteration resumes if the polish fails.
ConeQpStatus ConeQpSolver::interiorPoint(const Problem& pb) {
  const Index n = n_;
  const ConeQpOptions& o = pb.options;
  const bool polish = o.maxNewtonIterations > 0;
  if (!initialPoint()) return ConeQpStatus::NumericalFailure;
  double polishAt = o.polishThreshold;
  auto P = P_.topLeftCorner(n, n);
  auto H = H_.topLeftCorner(n, n);

  // Last chance when the iteration stops without convergence: polish from the current iterate.
  const auto stop = [&](ConeQpStatus status, bool polishedHere) {
    return (polish && !polishedHere && newtonSolve(pb, x_)) ? ConeQpStatus::Converged : status;
  };

  for (;;) {
    const double r = certify(pb, x_);
    if (r <= o.tolerance) return ConeQpStatus::Converged;
    bool polishedHere = false;
    if (polish && r <= polishAt) {
      if (newtonSolve(pb, x_)) return ConeQpStatus::Converged;
      polishAt = 1e-2 * r;
      polishedHere = true;
    }
    if (result_.iterations == o.maxIterations) return stop(ConeQpStatus::MaxIterations, polishedHere);
    if (!computeScalings()) return stop(ConeQpStatus::NumericalFailure, polishedHere);

    rd_.head(n).noalias() = P * x_.head(n);
    rd_.head(n) += q_.head(n) - z_.head(n);
    const double gap = x_.head(n).dot(z_.head(n));
    const double muGap = gap / nc_;

    H = P;
    for (Index i = 0; i < nc_; ++i) {
      lorentz::addWSquared(scaleW_.col(i), scaleBeta_[i], H.block<3, 3>(3 * i, 3 * i));
    }
    if (!blockchol::blockCholeskyInPlace(H)) return stop(ConeQpStatus::NumericalFailure, polishedHere);

    // Predictor (affine scaling): xi = -lambda, W xi = -z.
    dxAff_.head(n) = -rd_.head(n) - z_.head(n);
    blockchol::blockCholeskySolveInPlace(H, dxAff_.head(n));
    double stepAff = 1.0;
    for (Index i = 0; i < nc_; ++i) {
      const Vec3 dxi = segment3(dxAff_, i);
      const Vec3 dzi = -segment3(z_, i) - lorentz::applyWSquared(scaleW_.col(i), scaleBeta_[i], dxi);
      dzAff_.segment<3>(3 * i) = dzi;
      stepAff = std::min({stepAff, lorentz::maxStep(segment3(x_, i), dxi),
                          lorentz::maxStep(segment3(z_, i), dzi)});
    }
    const double gapAff = (x_.head(n) + stepAff * dxAff_.head(n))
                              .dot(z_.head(n) + stepAff * dzAff_.head(n));
    const double sigma = std::clamp(std::pow(gapAff / gap, 3), 0.0, 1.0);

    // Corrector.
    for (Index i = 0; i < nc_; ++i) {
      const Vec3 v = scaleV_.col(i);
      const double beta = scaleBeta_[i];
      const Vec3 lam = segment3(lambda_, i);
      Vec3 rc = -lorentz::jordanProduct(lam, lam) -
                lorentz::jordanProduct(lorentz::applyW(v, beta, segment3(dxAff_, i)),
                                       lorentz::applyWInverse(v, beta, segment3(dzAff_, i)));
      rc[2] += sigma * muGap;
      const Vec3 xi = lorentz::jordanSolve(lam, rc);
      xi_.segment<3>(3 * i) = xi;
      rhs_.segment<3>(3 * i) = lorentz::applyW(v, beta, xi);
    }
    dx_.head(n) = -rd_.head(n) + rhs_.head(n);
    blockchol::blockCholeskySolveInPlace(H, dx_.head(n));
    double step = kInf;
    for (Index i = 0; i < nc_; ++i) {
      const Vec3 v = scaleV_.col(i);
      const double beta = scaleBeta_[i];
      const Vec3 dxi = segment3(dx_, i);
      const Vec3 dzi =
          lorentz::applyW(v, beta, segment3(xi_, i) - lorentz::applyW(v, beta, dxi));
      dz_.segment<3>(3 * i) = dzi;
      step = std::min({step, lorentz::maxStep(segment3(x_, i), dxi),
                       lorentz::maxStep(segment3(z_, i), dzi)});
    }
    step = std::min(1.0, kStepFraction * step);
    if (!(step > kMinStep && allEntriesFinite(dx_.head(n)) && allEntriesFinite(dz_.head(n)))) {
      return stop(ConeQpStatus::NumericalFailure, polishedHere);
    }
    x_.head(n) += step * dx_.head(n);
    z_.head(n) += step * dz_.head(n);
    ++result_.iterations;
  }
}

}  // namespace glissade
