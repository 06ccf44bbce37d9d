#include "glissade/problem/terms/foot_clearance_term.hpp"

#include <cmath>
#include <stdexcept>

namespace glissade {

FootClearanceTerm::FootClearanceTerm(const Model& model, std::vector<int> contacts, double clearance)
    : contacts_(std::move(contacts)), clearance_(clearance), nv_(model.nv()) {
  if (contacts_.empty()) throw std::invalid_argument("FootClearanceTerm: no contact points");
  for (int c : contacts_)
    if (c < 0 || c >= model.ncontacts()) throw std::invalid_argument("FootClearanceTerm: no such contact point");
  if (!(std::isfinite(clearance) && clearance > 0.0)) throw std::invalid_argument("FootClearanceTerm: the clearance must be > 0");
}

void FootClearanceTerm::residual(const StagePoint& p, CostTermData& d) const {
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const int c = contacts_[i];
    const double deficit = std::max(0.0, clearance_ - p.kinematics.frames[c].gap);
    d.r.segment<2>(2 * i) = deficit * p.kinematics.contactVelocity.segment<2>(3 * c);
  }
}

void FootClearanceTerm::jacobians(const StagePoint& p, CostTermData& d) const {
  const Data& k = p.kinematics.data;
  d.Rx.setZero();
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const int c = contacts_[i];
    const ContactFrame& frame = p.kinematics.frames[c];
    const double deficit = std::max(0.0, clearance_ - frame.gap);
    if (deficit <= 0.0) continue;
    const auto J = k.contactJacobian.middleRows<3>(3 * c);
    const Eigen::Vector2d vxy = p.kinematics.contactVelocity.segment<2>(3 * c);
    auto rows = d.Rx.middleRows<2>(2 * static_cast<int>(i));
    rows.leftCols(nv_) = deficit * k.dContactVelocity_dq.middleRows<2>(3 * c);
    for (int j = 0; j < nv_; ++j) rows.col(j) -= vxy * frame.gapGradient.dot(J.col(j));
    rows.rightCols(nv_) = deficit * J.topRows<2>();
  }
}

CostTermType footClearanceCostType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            const bool list = node.IsSequence();
            int index = 0;
            c.forEachEntry(node, key, [&](const YAML::Node& e, const std::string& k) {
              c.yaml.checkKeys(e, k, {"name", "clearance", "weight", "contacts", "windows"});
              const double clearance = c.lengthUnit * c.yaml.positive(c.yaml.required(e, k, "clearance"), joinKey(k, "clearance"));
              // The residual is a gap times a speed.
              const double weight = c.weight(c.yaml.nonNegative(c.yaml.required(e, k, "weight"), joinKey(k, "weight")),
                                             c.weightUnits.length * c.weightUnits.linearVelocity);
              const std::vector<int> contacts = c.contacts(e["contacts"], joinKey(k, "contacts"));
              const std::string name = c.name(e, k, list ? "foot_clearance " + std::to_string(index++) : "foot_clearance");
              const int nr = 2 * static_cast<int>(contacts.size());
              out.push_back({StagePlacement::Running, k,
                             CostEntry{name, std::make_shared<const FootClearanceTerm>(c.model, contacts, clearance),
                                       Activation::quadratic(Eigen::VectorXd::Constant(nr, weight)),
                                       c.windows(e["windows"], joinKey(k, "windows"))}});
            });
          },
          "{clearance: 0.8, weight: 100, contacts: [LF, RH]}"};
}

}  // namespace glissade
