#include "glissade/contact/ground.hpp"

#include <cmath>
#include <stdexcept>

#include "glissade/contact/flat_ground.hpp"

namespace glissade {

void contactFrame(const GroundQuery& q, ContactFrame& out) {
  const Vec3& n = q.normal;
  const Vec3 e = std::abs(n.x()) > 0.9 ? Vec3::UnitY() : Vec3::UnitX();
  const double en = e.dot(n);
  const Vec3 a = e - en * n;  // reference axis projected onto the tangent plane
  const double length = a.norm();
  const Vec3 t1 = a / length;
  const Vec3 t2 = n.cross(t1);
  out.gap = q.gap;
  out.gapGradient = q.gapGradient;
  out.rotation.col(0) = t1;
  out.rotation.col(1) = t2;
  out.rotation.col(2) = n;
  out.constant = q.constantNormal;
  out.friction = q.friction;
  if (out.constant) {
    for (Mat3& D : out.rotationDerivative) D.setZero();
    return;
  }
  // With N = dn/dp: da = -(e . dn) n - (e . n) dn, dt1 = (I - t1 t1^T) da / |a|,
  // dt2 = dn x t1 + n x dt1.
  const Mat3& N = q.normalJacobian;
  const Mat3 dA = -n * (e.transpose() * N) - en * N;
  const Mat3 dT1 = (Mat3::Identity() - t1 * t1.transpose()) * dA / length;
  const Mat3 dT2 = -skew(t1) * N + skew(n) * dT1;
  for (int k = 0; k < 3; ++k) {
    out.rotationDerivative[k].col(0) = dT1.col(k);
    out.rotationDerivative[k].col(1) = dT2.col(k);
    out.rotationDerivative[k].col(2) = N.col(k);
  }
}

void contactFrames(const Model& model, const Data& data, const Ground& ground, std::vector<ContactFrame>& frames) {
  GroundQuery query;
  for (int c = 0; c < model.ncontacts(); ++c) {
    ground.query(data.contactPosition.col(c), model.contact(c).radius, query);
    contactFrame(query, frames[c]);
  }
}

FlatGround::FlatGround(double height) : height_(height) {
  if (!std::isfinite(height)) throw std::invalid_argument("FlatGround: the height must be finite");
}

void FlatGround::query(const Vec3& centre, double radius, GroundQuery& out) const {
  out.gap = centre.z() - radius - height_;
  out.gapGradient = Vec3::UnitZ();
  out.normal = Vec3::UnitZ();
  out.normalJacobian.setZero();
  out.constantNormal = true;
  out.friction = 0.0;
}

GroundGeometry FlatGround::geometry() const {
  GroundGeometry g;
  g.planes.push_back({Vec3(0.0, 0.0, height_), Vec3::UnitZ()});
  return g;
}

}  // namespace glissade
