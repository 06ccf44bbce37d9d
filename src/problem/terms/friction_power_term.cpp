#include "glissade/problem/terms/friction_power_term.hpp"

#include <cmath>
#include <stdexcept>

namespace glissade {

FrictionPowerTerm::FrictionPowerTerm(const Model& model, std::vector<int> contacts, double dt)
    : contacts_(std::move(contacts)), dt_(dt) {
  if (contacts_.empty()) throw std::invalid_argument("FrictionPowerTerm: no contact points");
  for (int c : contacts_)
    if (c < 0 || c >= model.ncontacts()) throw std::invalid_argument("FrictionPowerTerm: no such contact point");
  if (!(std::isfinite(dt) && dt > 0.0)) throw std::invalid_argument("FrictionPowerTerm: the time step must be > 0");
}

StageNeeds FrictionPowerTerm::needs() const {
  StageNeeds n;
  n.stepContactDerivatives = true;
  return n;
}

void FrictionPowerTerm::residual(const StagePoint& p, CostTermData& d) const {
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const int c = contacts_[i];
    d.r[static_cast<Eigen::Index>(i)] = p.step->f.segment<2>(3 * c).dot(p.step->y.segment<2>(3 * c)) / dt_;
  }
}

void FrictionPowerTerm::jacobians(const StagePoint& p, CostTermData& d) const {
  const StepperData& s = *p.step;
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const int c = contacts_[i];
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    const Eigen::Vector2d ft = s.f.segment<2>(3 * c) / dt_, yt = s.y.segment<2>(3 * c) / dt_;
    d.Rx.row(row).noalias() = yt.transpose() * s.dImpulse_dx.middleRows<2>(3 * c);
    d.Rx.row(row).noalias() += ft.transpose() * s.dSlipVelocity_dx.middleRows<2>(2 * c);
    d.Ru.row(row).noalias() = yt.transpose() * s.dImpulse_du.middleRows<2>(3 * c);
    d.Ru.row(row).noalias() += ft.transpose() * s.dSlipVelocity_du.middleRows<2>(2 * c);
  }
}

CostTermType frictionPowerCostType() {
  return {[](const CostParseContext& c, const YAML::Node& node, const std::string& key, std::vector<ParsedCostTerm>& out) {
            const bool list = node.IsSequence();
            int index = 0;
            c.forEachEntry(node, key, [&](const YAML::Node& e, const std::string& k) {
              c.yaml.checkKeys(e, k, {"name", "weight", "contacts", "windows"});
              // The residual is a force times a speed.
              const double weight = c.weight(c.yaml.nonNegative(c.yaml.required(e, k, "weight"), joinKey(k, "weight")),
                                             c.weightUnits.force * c.weightUnits.linearVelocity);
              const std::vector<int> contacts = c.contacts(e["contacts"], joinKey(k, "contacts"));
              const std::string name = c.name(e, k, list ? "friction_power " + std::to_string(index++) : "friction_power");
              const int nr = static_cast<int>(contacts.size());
              out.push_back({StagePlacement::Running, k,
                             CostEntry{name, std::make_shared<const FrictionPowerTerm>(c.model, contacts, c.dt),
                                       Activation::quadratic(Eigen::VectorXd::Constant(nr, weight)),
                                       c.windows(e["windows"], joinKey(k, "windows"))}});
            });
          },
          "{weight: 1e-4, contacts: [LF, RH]}"};
}

}  // namespace glissade
