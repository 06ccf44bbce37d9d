#include "glissade/problem/contact_coefficients.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "glissade/contact/flat_ground.hpp"
#include "glissade/dynamics/crba.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/model/data.hpp"
#include "glissade/numerics/rounding.hpp"
#include "glissade/problem/initial_guess.hpp"

namespace glissade {

ContactCoefficients robotContactCoefficients(const Model& model) {
  ContactCoefficients out;
  if (model.ncontacts() == 0) return out;
  Data data = model.createData();
  forwardKinematics(model, data, model.qNominal());
  contactKinematics(model, data);
  std::vector<ContactFrame> frames(model.ncontacts());
  contactFrames(model, data, FlatGround(0.0), frames);
  double lowest = frames[0].gap;
  for (const ContactFrame& f : frames) lowest = std::min(lowest, f.gap);
  const std::vector<int> support = supportingContacts(model, data, FlatGround(lowest));
  if (support.empty()) return out;
  crba(model, data);
  const Eigen::LLT<Eigen::MatrixXd> llt(data.M);
  if (llt.info() != Eigen::Success) return out;
  double mobility = 0.0;
  for (const int c : support) {
    const Eigen::VectorXd Jz = data.contactJacobian.row(3 * c + 2).transpose();
    mobility += Jz.dot(llt.solve(Jz));
  }
  mobility /= static_cast<double>(support.size());
  if (!(mobility > 0.0) || !std::isfinite(mobility)) return out;
  out.c3 = roundSignificant(kCorrectionRatio / mobility, 2);
  out.c2 = roundSignificant(kSharpnessLegLengths / model.legLength(), 2);
  return out;
}

}  // namespace glissade
