#include "glissade/dynamics/rnea.hpp"

#include "contact_wrenches.hpp"

namespace glissade {

namespace {

// Twists and accelerations (minus gravity) in the world frame, and the body forces they need.
void forwardPass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
                 const Eigen::Ref<const Eigen::VectorXd>& a) {
  data.ov[0].noalias() = data.J.leftCols<6>() * v.head<6>();
  data.oa[0].noalias() = data.J.leftCols<6>() * a.head<6>();
  data.oa[0].head<3>() -= model.gravity();
  for (int i = 0; i < model.nbodies(); ++i) {
    if (i > 0) {
      const int k = Model::velocityIndex(i);
      const int p = model.body(i).parent;
      const Vec6 Sqd = data.J.col(k) * v[k];
      data.ov[i] = data.ov[p] + Sqd;
      data.oa[i] = data.oa[p] + data.J.col(k) * a[k] + crossMotion(data.ov[i], Sqd);
    }
    data.oh[i].noalias() = data.oI[i] * data.ov[i];
    data.of[i].noalias() = data.oI[i] * data.oa[i];
    data.of[i] += crossForce(data.ov[i], data.oh[i]);
  }
}

// Subtree forces accumulated towards the root and projected on the joint axes.
void backwardPass(const Model& model, Data& data) {
  for (int i = model.nbodies() - 1; i > 0; --i) {
    const int k = Model::velocityIndex(i);
    data.tau[k] = data.J.col(k).dot(data.of[i]);
    data.of[model.body(i).parent] += data.of[i];
  }
  data.tau.head<6>().noalias() = data.J.leftCols<6>().transpose() * data.of[0];
}

}  // namespace

void rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
          const Eigen::Ref<const Eigen::VectorXd>& a) {
  forwardPass(model, data, v, a);
  backwardPass(model, data);
}

void rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
          const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& contactForces) {
  forwardPass(model, data, v, a);
  detail::subtractFootWrenches(model, data, contactForces);  // tau -= J^T F without forming it
  backwardPass(model, data);
}

void nonlinearEffects(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
                      Eigen::Ref<Eigen::VectorXd> out) {
  data.scratch.setZero();
  rnea(model, data, v, data.scratch);
  out = data.tau;
}

}  // namespace glissade
