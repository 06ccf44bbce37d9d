#pragma once
// Spatial algebra (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2), fixed to double.
//
// Conventions used everywhere in glissade:
//  - A motion vector (twist) is a 6-vector m = [v; w]: linear part first, angular second
//    (Pinocchio's order). A force vector (wrench) is f = [f; n], force first, moment second.
//  - Spatial vectors are expressed in some frame F and taken about F's origin. "World frame"
//    quantities are expressed in the inertial frame about its origin.
//  - SE3 {R, p} maps coordinates of a child frame C into its parent frame P:
//    x_P = R x_C + p. Its action on a motion expressed in C gives the same motion expressed in P.
//  - Cross products: m1 x m2 = [w1 x v2 + v1 x w2; w1 x w2]   (motion, "crm")
//                    m x* f  = [w x f + 0; w x n + v x f]     (force,  "crf")
//    so that d/dt of a vector rigidly attached to a frame moving with twist m is m x (.) / m x* (.).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace glissade {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// [w]x: the matrix with skew(w) * x = w.cross(x).
inline Mat3 skew(const Vec3& w) {
  Mat3 s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

// The cross products are written entry by entry (in the same order of operations as the 3-vector
// form): building a 6-vector from two 3-vector halves stores 8 + 16 bytes across its middle,
// and the 16-byte loads that read it back then stall on store forwarding.

/// Motion cross motion: m1 x m2.
inline Vec6 crossMotion(const Vec6& m1, const Vec6& m2) {
  const double v1x = m1[0], v1y = m1[1], v1z = m1[2], w1x = m1[3], w1y = m1[4], w1z = m1[5];
  const double v2x = m2[0], v2y = m2[1], v2z = m2[2], w2x = m2[3], w2y = m2[4], w2z = m2[5];
  Vec6 r;
  r.segment<2>(0) = Eigen::Vector2d((w1y * v2z - w1z * v2y) + (v1y * w2z - v1z * w2y),
                                    (w1z * v2x - w1x * v2z) + (v1z * w2x - v1x * w2z));
  r.segment<2>(2) = Eigen::Vector2d((w1x * v2y - w1y * v2x) + (v1x * w2y - v1y * w2x), w1y * w2z - w1z * w2y);
  r.segment<2>(4) = Eigen::Vector2d(w1z * w2x - w1x * w2z, w1x * w2y - w1y * w2x);
  return r;
}

/// Motion cross force: m x* f.
inline Vec6 crossForce(const Vec6& m, const Vec6& f) {
  const double vx = m[0], vy = m[1], vz = m[2], wx = m[3], wy = m[4], wz = m[5];
  const double fx = f[0], fy = f[1], fz = f[2], nx = f[3], ny = f[4], nz = f[5];
  Vec6 r;
  r.segment<2>(0) = Eigen::Vector2d(wy * fz - wz * fy, wz * fx - wx * fz);
  r.segment<2>(2) = Eigen::Vector2d(wx * fy - wy * fx, (wy * nz - wz * ny) + (vy * fz - vz * fy));
  r.segment<2>(4) = Eigen::Vector2d((wz * nx - wx * nz) + (vz * fx - vx * fz), (wx * ny - wy * nx) + (vx * fy - vy * fx));
  return r;
}

/// Rigid transform x_parent = R x_child + p.
struct SE3 {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  static SE3 Identity() { return {}; }
  SE3 operator*(const SE3& o) const { return {R * o.R, R * o.p + p}; }
  SE3 inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  Vec3 apply(const Vec3& x) const { return R * x + p; }

  /// Motion expressed in the child frame -> the same motion expressed in the parent frame.
  Vec6 actMotion(const Vec6& m) const {
    Vec6 r;
    r.tail<3>() = R * m.tail<3>();
    r.head<3>() = R * m.head<3>() + p.cross(r.tail<3>());
    return r;
  }
  /// Inverse of actMotion: parent-frame motion -> child frame.
  Vec6 actInvMotion(const Vec6& m) const {
    Vec6 r;
    r.tail<3>() = R.transpose() * m.tail<3>();
    r.head<3>() = R.transpose() * (m.head<3>() - p.cross(m.tail<3>()));
    return r;
  }
  /// Force expressed in the child frame -> the same force expressed in the parent frame.
  Vec6 actForce(const Vec6& f) const {
    Vec6 r;
    r.head<3>() = R * f.head<3>();
    r.tail<3>() = R * f.tail<3>() + p.cross(r.head<3>());
    return r;
  }
};

/// Rigid-body inertia: mass m [kg], centre of mass c [m] and rotational inertia Ic about the
/// centre of mass [kg m^2], all in the body frame.
struct Inertia {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  Mat3 inertiaCom = Mat3::Zero();

  /// Writes the 6x6 spatial inertia about the frame origin (motion [v; w] -> momentum [h; L])
  /// into `I`. (An output argument rather than a returned matrix: assigning a returned 6x6 built
  /// from 3x3 blocks re-reads it across the blocks' halves, which stalls on store forwarding.)
  void spatialMatrix(Mat6& I) const {
    const Mat3 C = skew(com);
    I.topLeftCorner<3, 3>() = mass * Mat3::Identity();
    I.topRightCorner<3, 3>() = -mass * C;
    I.bottomLeftCorner<3, 3>() = mass * C;
    I.bottomRightCorner<3, 3>() = inertiaCom - mass * C * C;
  }
  /// The same body's inertia expressed in the parent frame of `X`.
  Inertia transformed(const SE3& X) const {
    return {mass, X.apply(com), X.R * inertiaCom * X.R.transpose()};
  }
  /// Inertia of the rigid union of two bodies (both expressed in the same frame).
  Inertia merged(const Inertia& o) const {
    const double m = mass + o.mass;
    if (m <= 0.0) return {};
    const Vec3 c = (mass * com + o.mass * o.com) / m;
    auto shift = [](double mi, const Vec3& d) { return mi * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()); };
    return {m, c, inertiaCom + shift(mass, com - c) + o.inertiaCom + shift(o.mass, o.com - c)};
  }
};

}  // namespace glissade
