#include "glissade/problem/terms/contact_height_term.hpp"

#include <cmath>
#include <stdexcept>

namespace glissade {

ContactHeightTerm::ContactHeightTerm(const Model& model, int contact, double height)
    : contact_(contact), nv_(model.nv()), height_(height) {
  if (contact < 0 || contact >= model.ncontacts()) throw std::invalid_argument("ContactHeightTerm: no such contact point");
  if (!std::isfinite(height)) throw std::invalid_argument("ContactHeightTerm: the height must be finite");
}

void ContactHeightTerm::residual(const StagePoint& p, CostTermData& d) const {
  d.r[0] = p.kinematics.data.contactPosition(2, contact_) - height_;
}

void ContactHeightTerm::jacobians(const StagePoint& p, CostTermData& d) const {
  d.Rx.setZero();
  d.Rx.leftCols(nv_) = p.kinematics.data.contactJacobian.row(3 * contact_ + 2);
}

void ContactHeightTerm::addGaussNewton(const StagePoint& p, CostTermData&, const Eigen::VectorXd& g,
                                       const Eigen::VectorXd& h, CostDerivatives& out) const {
  const auto Jz = p.kinematics.data.contactJacobian.row(3 * contact_ + 2);
  out.lx.head(nv_) += g[0] * Jz.transpose();
  out.lxx.topLeftCorner(nv_, nv_).noalias() += h[0] * Jz.transpose() * Jz;
}

CostTermType footHeightsCostType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            if (!node.IsSequence()) c.yaml.fail(key, "a list of foot height terms" + YamlReader::found(node));
            c.forEachEntry(node, key, [&](const YAML::Node& f, const std::string& k) {
              c.yaml.checkKeys(f, k, {"name", "foot", "contact", "height", "weight", "windows"});
              if (f["foot"] && f["contact"]) c.yaml.fail(joinKey(k, "contact"), "either 'contact' or 'foot', not both");
              const char* which = f["contact"] ? "contact" : "foot";
              const std::string contact = c.yaml.string(c.yaml.required(f, k, which), joinKey(k, which));
              const int index = c.contact(contact, joinKey(k, which));
              const double height = c.lengthUnit * c.yaml.number(c.yaml.required(f, k, "height"), joinKey(k, "height"));
              const double weight = c.weight(c.yaml.nonNegative(c.yaml.required(f, k, "weight"), joinKey(k, "weight")),
                                             c.weightUnits.length);
              out.push_back({StagePlacement::Running, k,
                             CostEntry{c.name(f, k, contact + " height"),
                                       std::make_shared<const ContactHeightTerm>(c.model, index, height),
                                       Activation::quadratic(Eigen::VectorXd::Constant(1, weight)),
                                       c.windows(f["windows"], joinKey(k, "windows"))}});
            });
          },
          "[{foot: LF, height: 0.1, weight: 1000, windows: [[0.0, 0.05]]}, {contact: RH, height: 0.05, weight: 300}]"};
}

}  // namespace glissade
