#include "glissade/dynamics/mass_matrix_factorization.hpp"

#include <cmath>

namespace glissade {

namespace {

// y -= a x over n entries of two distinct columns.
void subtractScaled(Eigen::Index n, double a, const double* __restrict x, double* __restrict y) {
  for (Eigen::Index r = 0; r < n; ++r) y[r] -= a * x[r];
}

}  // namespace

bool factorizeMassMatrix(const Model& model, Data& data) {
  const int nv = model.nv();
  const int* ancestors = data.ancestors.data();
  double* L = data.L.data();
  double* D = data.D.data();
  // Work on the tree entries of M in place of L and D.
  for (int k = 0; k < nv; ++k) {
    D[k] = data.M(k, k);
    for (int o = data.ancestorStart[k]; o < data.ancestorStart[k + 1]; ++o) L[o] = data.M(k, ancestors[o]);
  }
  for (int k = nv - 1; k >= 0; --k) {
    const double pivot = D[k];
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    double* Lk = L + data.ancestorStart[k];
    // Ancestors from the parent up; the m-th ancestor's own row is k's first m entries.
    for (int m = data.ancestorStart[k + 1] - data.ancestorStart[k] - 1; m >= 0; --m) {
      const int i = ancestors[data.ancestorStart[k] + m];
      const double a = Lk[m] / pivot;
      double* Li = L + data.ancestorStart[i];
      for (int t = 0; t < m; ++t) Li[t] -= a * Lk[t];
      D[i] -= a * Lk[m];
      Lk[m] = a;
    }
  }
  return true;
}

void solveLTranspose(const Model& model, const Data& data, Eigen::Ref<Eigen::VectorXd> b) {
  for (int k = model.nv() - 1; k > 0; --k) {
    const double bk = b[k];
    for (int o = data.ancestorStart[k]; o < data.ancestorStart[k + 1]; ++o) b[data.ancestors[o]] -= data.L[o] * bk;
  }
}

void solveL(const Model& model, const Data& data, Eigen::Ref<Eigen::VectorXd> b) {
  for (int k = 1; k < model.nv(); ++k) {
    double bk = b[k];
    for (int o = data.ancestorStart[k]; o < data.ancestorStart[k + 1]; ++o) bk -= data.L[o] * b[data.ancestors[o]];
    b[k] = bk;
  }
}

void solveMassMatrix(const Model& model, const Data& data, Eigen::Ref<Eigen::VectorXd> b) {
  solveLTranspose(model, data, b);
  b.array() /= data.D.array();
  solveL(model, data, b);
}

void solveMassMatrixColumns(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> B) {
  for (int c = 0; c < B.cols(); ++c) solveMassMatrix(model, data, B.col(c));
}

void solveLTransposeRows(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> B) {
  for (int k = model.nv() - 1; k > 0; --k)
    for (int o = data.ancestorStart[k]; o < data.ancestorStart[k + 1]; ++o)
      subtractScaled(B.rows(), data.L[o], B.col(k).data(), B.col(data.ancestors[o]).data());
}

void solveLRows(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> B) {
  for (int k = 1; k < model.nv(); ++k)
    for (int o = data.ancestorStart[k]; o < data.ancestorStart[k + 1]; ++o)
      subtractScaled(B.rows(), data.L[o], B.col(data.ancestors[o]).data(), B.col(k).data());
}

void delassusMatrix(const Model& model, const Data& data, const Eigen::Ref<const Eigen::MatrixXd>& J,
                    Eigen::Ref<Eigen::MatrixXd> JL, Eigen::Ref<Eigen::MatrixXd> G) {
  JL = J;
  const int nf = model.ncontacts();
  // JL = J L^-1 contact by contact on the support S of the contact's body: DoF S[d] has the ancestors S[0..d).
  for (int f = 0; f < nf; ++f) {
    const std::vector<int>& S = model.supportDofs(model.contacts()[f].body);
    for (int d = static_cast<int>(S.size()) - 1; d > 0; --d) {
      const Vec3 column = JL.block<3, 1>(3 * f, S[d]);
      const double* Lk = data.L.data() + data.ancestorStart[S[d]];
      for (int t = 0; t < d; ++t) JL.block<3, 1>(3 * f, S[t]) -= Lk[t] * column;
    }
  }
  // G_fg = sum over the DoFs j supporting both contacts (a common prefix of the supports) of JL_fj JL_gj^T / D_j.
  for (int f = 0; f < nf; ++f) {
    const std::vector<int>& Sf = model.supportDofs(model.contacts()[f].body);
    for (int g = 0; g <= f; ++g) {
      const std::vector<int>& Sg = model.supportDofs(model.contacts()[g].body);
      Mat3 Gfg = Mat3::Zero();
      for (std::size_t t = 0; t < Sf.size() && t < Sg.size() && Sf[t] == Sg[t]; ++t) {
        const int j = Sf[t];
        Gfg.noalias() += (JL.block<3, 1>(3 * f, j) / data.D[j]) * JL.block<3, 1>(3 * g, j).transpose();
      }
      if (g == f) Gfg = 0.5 * (Gfg + Gfg.transpose()).eval();  // exact symmetry
      G.block<3, 3>(3 * f, 3 * g) = Gfg;
      G.block<3, 3>(3 * g, 3 * f) = Gfg.transpose();
    }
  }
}

}  // namespace glissade
