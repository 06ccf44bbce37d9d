#include "glissade/contact/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace glissade {

namespace {

[[noreturn]] void reject(const std::string& where, const std::string& what) {
  throw std::invalid_argument("terrain: " + where + ": " + what);
}

std::string indexed(const char* list, std::size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

void validatePlane(GroundPlane& p, const std::string& where) {
  if (!finite(p.point)) reject(where + ".point", "finite coordinates");
  if (!finite(p.normal)) reject(where + ".normal", "a finite unit vector");
  const double length = p.normal.norm();
  if (!(std::abs(length - 1.0) <= 1e-6)) reject(where + ".normal", "a unit vector (length 1 within 1e-6)");
  p.normal /= length;
}

void validateBox(const GroundBox& b, const std::string& where) {
  if (!finite(b.centre)) reject(where + ".centre", "finite coordinates");
  if (!(finite(b.halfExtents) && b.halfExtents.minCoeff() > 0.0)) reject(where + ".half_extents", "three finite numbers > 0");
  if (!std::isfinite(b.yaw)) reject(where + ".yaw", "a finite angle");
}

void validateHeightfield(const GroundHeightfield& f, const std::string& where) {
  if (!f.origin.allFinite()) reject(where + ".origin", "finite coordinates");
  if (!(std::isfinite(f.sizeX) && f.sizeX > 0.0 && std::isfinite(f.sizeY) && f.sizeY > 0.0))
    reject(where + ".size", "two finite numbers > 0");
  if (f.rows < 2 || f.cols < 2) reject(where + ".rows", "rows and cols >= 2");
  if (static_cast<long long>(f.heights.size()) != static_cast<long long>(f.rows) * f.cols)
    reject(where + ".heights", "rows * cols = " + std::to_string(static_cast<long long>(f.rows) * f.cols) + " heights (got " +
                                   std::to_string(f.heights.size()) + ")");
  for (std::size_t i = 0; i < f.heights.size(); ++i)
    if (!std::isfinite(f.heights[i])) reject(where + ".heights[" + std::to_string(i) + "]", "a finite height");
  const double lowest = *std::min_element(f.heights.begin(), f.heights.end());
  if (!(std::isfinite(f.base) && f.base < lowest)) reject(where + ".base", "a finite height below every height of the field");
}

void validatePatch(const FrictionPatch& p, const std::string& where) {
  if (!(p.min.allFinite() && p.max.allFinite() && (p.min.array() <= p.max.array()).all()))
    reject(where, "finite corners min <= max");
  if (!(std::isfinite(p.mu) && p.mu > 0.0)) reject(where + ".mu", "a finite coefficient > 0");
}

Mat3 yawRotation(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Mat3 R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

// Signed distance from p to a box, with gradient (= normal) and normal Jacobian (terrain.hpp).
void boxDistance(const GroundBox& box, const Mat3& R, const Vec3& p, GroundQuery& out, double& distance) {
  const Vec3 q = R.transpose() * (p - box.centre);
  const Vec3& h = box.halfExtents;
  const Vec3 e = q - q.cwiseMax(-h).cwiseMin(h);
  int outside = 0;
  for (int i = 0; i < 3; ++i) outside += e[i] != 0.0;
  if (outside > 0) {
    distance = e.norm();
    const Vec3 m = e / distance;
    out.normal = R * m;
    out.gapGradient = out.normal;
    out.constantNormal = outside == 1;
    if (out.constantNormal) {
      out.normalJacobian.setZero();
    } else {
      Mat3 S = Mat3::Zero();
      for (int i = 0; i < 3; ++i) S(i, i) = e[i] != 0.0 ? 1.0 : 0.0;
      out.normalJacobian = R * ((Mat3::Identity() - m * m.transpose()) * S) * R.transpose() / distance;
    }
    return;
  }
  const Vec3 depth = q.cwiseAbs() - h;  // all <= 0
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (depth[i] > depth[axis]) axis = i;
  distance = depth[axis];
  Vec3 m = Vec3::Zero();
  m[axis] = q[axis] < 0.0 ? -1.0 : 1.0;
  out.normal = R * m;
  out.gapGradient = out.normal;
  out.normalJacobian.setZero();
  out.constantNormal = true;
}

// Catmull-Rom weights of the samples at -1, 0, 1, 2 for the parameter t in [0, 1], with their
// first and second derivatives in t.
struct CubicWeights {
  double w[4], d[4], dd[4];
};
CubicWeights catmullRom(double t) {
  const double t2 = t * t, t3 = t2 * t;
  return {{0.5 * (-t + 2.0 * t2 - t3), 0.5 * (2.0 - 5.0 * t2 + 3.0 * t3), 0.5 * (t + 4.0 * t2 - 3.0 * t3), 0.5 * (t3 - t2)},
          {0.5 * (-1.0 + 4.0 * t - 3.0 * t2), 0.5 * (-10.0 * t + 9.0 * t2), 0.5 * (1.0 + 8.0 * t - 9.0 * t2), 0.5 * (3.0 * t2 - 2.0 * t)},
          {2.0 - 3.0 * t, -5.0 + 9.0 * t, 4.0 - 9.0 * t, -1.0 + 3.0 * t}};
}

// Cell index and parameter of coordinate u (in samples) on an axis of n samples.
void cell(double u, int n, int& index, double& t) {
  u = std::clamp(u, 0.0, static_cast<double>(n - 1));
  index = std::min(static_cast<int>(u), n - 2);
  t = u - index;
}

bool insideRectangle(const GroundHeightfield& f, double x, double y) {
  return x >= f.origin.x() && x <= f.origin.x() + f.sizeX && y >= f.origin.y() && y <= f.origin.y() + f.sizeY;
}

HeightfieldSample sample(const detail::PaddedHeightfield& g, double x, double y) {
  const GroundHeightfield& f = *g.field;
  int c, r;
  double t, s;
  cell((x - f.origin.x()) * g.invDx, f.cols, c, t);
  cell((y - f.origin.y()) * g.invDy, f.rows, r, s);
  const CubicWeights wx = catmullRom(t), wy = catmullRom(s);
  double z = 0.0, zx = 0.0, zy = 0.0, zxx = 0.0, zxy = 0.0, zyy = 0.0;
  const double* row = g.z.data() + static_cast<std::size_t>(r) * g.stride + c;  // padded (r - 1, c - 1)
  for (int b = 0; b < 4; ++b, row += g.stride) {
    double along = 0.0, alongD = 0.0, alongDD = 0.0;  // along x, at row r - 1 + b
    for (int a = 0; a < 4; ++a) {
      along += wx.w[a] * row[a];
      alongD += wx.d[a] * row[a];
      alongDD += wx.dd[a] * row[a];
    }
    z += wy.w[b] * along;
    zx += wy.w[b] * alongD;
    zxx += wy.w[b] * alongDD;
    zy += wy.d[b] * along;
    zxy += wy.d[b] * alongD;
    zyy += wy.dd[b] * along;
  }
  HeightfieldSample out;
  out.height = z;
  out.gradient << zx * g.invDx, zy * g.invDy;
  const double cross = zxy * g.invDx * g.invDy;
  out.hessian << zxx * g.invDx * g.invDx, cross, cross, zyy * g.invDy * g.invDy;
  return out;
}

// Distance to a heightfield's surface (terrain.hpp) at p inside its rectangle.
void heightfieldDistance(const detail::PaddedHeightfield& field, const Vec3& p, GroundQuery& out, double& distance) {
  const HeightfieldSample h = sample(field, p.x(), p.y());
  const Eigen::Vector2d& g = h.gradient;
  const double s = std::sqrt(1.0 + g.squaredNorm()), inv = 1.0 / s, inv3 = inv * inv * inv;
  const double rise = p.z() - h.height;
  distance = rise * inv;
  const Eigen::Vector2d Hg = h.hessian * g;
  out.normal << -g.x() * inv, -g.y() * inv, inv;
  out.gapGradient << -g.x() * inv - rise * inv3 * Hg.x(), -g.y() * inv - rise * inv3 * Hg.y(), inv;
  // N(:, 0:2) = [-H; 0] / s - [-g; 1] (H g)^T / s^3, N(:, 2) = 0.
  out.normalJacobian.setZero();
  out.normalJacobian.topLeftCorner<2, 2>() = -h.hessian * inv + g * Hg.transpose() * inv3;
  out.normalJacobian.block<1, 2>(2, 0) = -Hg.transpose() * inv3;
  out.constantNormal = false;
}

// The highest surface point of a plane above (x, y), if the plane is not vertical.
bool planeHeight(const GroundPlane& p, double x, double y, double& z) {
  if (std::abs(p.normal.z()) < 1e-12) return false;
  z = p.point.z() - (p.normal.x() * (x - p.point.x()) + p.normal.y() * (y - p.point.y())) / p.normal.z();
  return true;
}

}  // namespace

detail::PaddedHeightfield::PaddedHeightfield(const GroundHeightfield& f)
    : field(&f),
      stride(f.cols + 2),
      z(static_cast<std::size_t>(f.rows + 2) * (f.cols + 2)),
      dx(f.sizeX / (f.cols - 1)),
      dy(f.sizeY / (f.rows - 1)),
      invDx(1.0 / dx),
      invDy(1.0 / dy) {
  auto at = [&](int r, int c) { return f.heights[static_cast<std::size_t>(r) * f.cols + c]; };
  // Along each row first (columns -1 and cols), then whole padded rows -1 and rows.
  for (int r = 0; r < f.rows; ++r) {
    double* row = z.data() + static_cast<std::size_t>(r + 1) * stride;
    for (int c = 0; c < f.cols; ++c) row[c + 1] = at(r, c);
    row[0] = 2.0 * at(r, 0) - at(r, 1);
    row[f.cols + 1] = 2.0 * at(r, f.cols - 1) - at(r, f.cols - 2);
  }
  for (int c = 0; c < stride; ++c) {
    z[c] = 2.0 * z[stride + c] - z[2 * stride + c];
    z[(f.rows + 1) * stride + c] = 2.0 * z[f.rows * stride + c] - z[(f.rows - 1) * stride + c];
  }
}

Terrain::Terrain(GroundGeometry geometry) : geometry_(std::move(geometry)) {
  GroundGeometry& g = geometry_;
  if (g.planes.empty() && g.boxes.empty() && g.heightfields.empty())
    reject("geometry", "at least one plane, box or heightfield");
  for (std::size_t i = 0; i < g.planes.size(); ++i) validatePlane(g.planes[i], indexed("planes", i));
  for (std::size_t i = 0; i < g.boxes.size(); ++i) validateBox(g.boxes[i], indexed("boxes", i));
  for (std::size_t i = 0; i < g.heightfields.size(); ++i) validateHeightfield(g.heightfields[i], indexed("heightfields", i));
  for (std::size_t i = 0; i < g.patches.size(); ++i) validatePatch(g.patches[i], indexed("patches", i));
  for (const GroundBox& b : g.boxes) boxFrames_.push_back({yawRotation(b.yaw)});
  fields_.reserve(g.heightfields.size());
  for (const GroundHeightfield& f : g.heightfields) fields_.emplace_back(f);
  lowest_ = std::numeric_limits<double>::infinity();
  for (const GroundBox& b : g.boxes) lowest_ = std::min(lowest_, b.centre.z() - b.halfExtents.z());
  for (const GroundHeightfield& f : g.heightfields) lowest_ = std::min(lowest_, f.base);
  for (const GroundPlane& p : g.planes) lowest_ = std::min(lowest_, p.point.z());
}

void Terrain::query(const Vec3& centre, double radius, GroundQuery& out) const {
  double best = std::numeric_limits<double>::infinity();
  GroundQuery candidate;
  for (const GroundPlane& p : geometry_.planes) {
    const double d = p.normal.dot(centre - p.point);
    if (d < best) {
      best = d;
      out.gapGradient = p.normal;
      out.normal = p.normal;
      out.normalJacobian.setZero();
      out.constantNormal = true;
    }
  }
  for (std::size_t i = 0; i < geometry_.boxes.size(); ++i) {
    double d;
    boxDistance(geometry_.boxes[i], boxFrames_[i].rotation, centre, candidate, d);
    if (d < best) {
      best = d;
      out = candidate;
    }
  }
  for (const detail::PaddedHeightfield& f : fields_) {
    if (!insideRectangle(*f.field, centre.x(), centre.y())) continue;
    double d;
    heightfieldDistance(f, centre, candidate, d);
    if (d < best) {
      best = d;
      out = candidate;
    }
  }
  if (best == std::numeric_limits<double>::infinity()) {  // no primitive here (beside a heightfield)
    best = kNoGroundGap;
    out.gapGradient = Vec3::UnitZ();
    out.normal = Vec3::UnitZ();
    out.normalJacobian.setZero();
    out.constantNormal = true;
  }
  out.gap = best - radius;
  out.friction = patchFriction(geometry_.patches, centre.x(), centre.y());
}

double patchFriction(const std::vector<FrictionPatch>& patches, double x, double y) {
  for (auto p = patches.rbegin(); p != patches.rend(); ++p)
    if (x >= p->min.x() && x <= p->max.x() && y >= p->min.y() && y <= p->max.y()) return p->mu;
  return 0.0;
}

double Terrain::height(double x, double y) const {
  double best = -std::numeric_limits<double>::infinity();
  for (const GroundPlane& p : geometry_.planes) {
    double z;
    if (planeHeight(p, x, y, z)) best = std::max(best, z);
  }
  for (std::size_t i = 0; i < geometry_.boxes.size(); ++i) {
    const GroundBox& b = geometry_.boxes[i];
    const Vec3 q = boxFrames_[i].rotation.transpose() * (Vec3(x, y, b.centre.z()) - b.centre);
    if (std::abs(q.x()) <= b.halfExtents.x() && std::abs(q.y()) <= b.halfExtents.y())
      best = std::max(best, b.centre.z() + b.halfExtents.z());
  }
  for (const detail::PaddedHeightfield& f : fields_)
    if (insideRectangle(*f.field, x, y)) best = std::max(best, sample(f, x, y).height);
  return best == -std::numeric_limits<double>::infinity() ? lowest_ : best;
}

HeightfieldSample sampleHeightfield(const GroundHeightfield& f, double x, double y) {
  return sample(detail::PaddedHeightfield(f), x, y);
}

double heightfieldMismatch(const GroundHeightfield& f) {
  const detail::PaddedHeightfield padded(f);
  // The curvature bound M: the largest |eigenvalue| of the interpolant's Hessian on a 5 x 5
  // sampling of each cell (the Hessian's entries are polynomials of degree <= 4 in the cell
  // parameters), with a 25% margin. A triangle of the grid lies in a disc of radius l / 2 (l the
  // cell diagonal), where linear interpolation is off by at most M (l / 2)^2 / 2.
  const double dx = f.sizeX / (f.cols - 1), dy = f.sizeY / (f.rows - 1);
  const double radius2 = 0.25 * (dx * dx + dy * dy);
  double worst = 0.0;
  for (int r = 0; r + 1 < f.rows; ++r)
    for (int c = 0; c + 1 < f.cols; ++c)
      for (int i = 0; i <= 4; ++i)
        for (int j = 0; j <= 4; ++j) {
          const HeightfieldSample h = sample(padded, f.origin.x() + (c + 0.25 * j) * dx, f.origin.y() + (r + 0.25 * i) * dy);
          const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(h.hessian, Eigen::EigenvaluesOnly);
          worst = std::max(worst, eig.eigenvalues().cwiseAbs().maxCoeff());
        }
  return 0.5 * 1.25 * worst * radius2;
}

}  // namespace glissade
