#include "dense_products.hpp"

#include <Eigen/Core>

namespace glissade::dense {

namespace {

using ConstMap = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
using Map = Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

ConstMap map(ConstView v) { return {v.data, v.rows, v.cols, Eigen::OuterStride<>(v.stride)}; }
Map map(View v) { return {v.data, v.rows, v.cols, Eigen::OuterStride<>(v.stride)}; }

template <class Lhs>
void addProduct(Map& c, const Lhs& lhs, const ConstMap& y, Triangle triangle) {
  if (triangle == Triangle::Lower)
    c.triangularView<Eigen::Lower>() += lhs * y;
  else
    c.noalias() += lhs * y;
}

// C = D + s sum_t op(X_t) Y_t with op the identity or the transpose.
template <bool Transposed>
void multiplyEigen(View C, ConstView D, double s, const ConstView* X, const ConstView* Y, int count,
                   Triangle triangle) {
  Map c = map(C);
  if (D.data)
    c = map(D);
  else
    c.setZero();
  for (int t = 0; t < count; ++t) {
    if constexpr (Transposed)
      addProduct(c, s * map(X[t]).transpose(), map(Y[t]), triangle);
    else
      addProduct(c, s * map(X[t]), map(Y[t]), triangle);
  }
}

}  // namespace

Kernel buildKernel() {
#if defined(GLISSADE_AVX512_KERNELS)
  return Kernel::Avx512;
#elif defined(GLISSADE_AVX2_KERNELS)
  return Kernel::Avx2;
#else
  return Kernel::Eigen;
#endif
}

bool kernelAvailable(Kernel kernel) {
  switch (kernel) {
    case Kernel::Eigen:
      return true;
    case Kernel::Avx2:
#if defined(GLISSADE_AVX2_KERNELS)
      return true;
#else
      return false;
#endif
    case Kernel::Avx512:
#if defined(GLISSADE_AVX512_KERNELS)
      return true;
#else
      return false;
#endif
  }
  return false;
}

void multiply(Kernel kernel, View C, ConstView D, double s, const ConstView* X, const ConstView* Y, int count,
              Triangle triangle) {
#if defined(GLISSADE_AVX512_KERNELS)
  if (kernel == Kernel::Avx512) return avx512::multiply(C, D, s, X, Y, count, triangle);
#endif
#if defined(GLISSADE_AVX2_KERNELS)
  if (kernel == Kernel::Avx2) return avx2::multiply(C, D, s, X, Y, count, triangle);
#endif
  multiplyEigen<false>(C, D, s, X, Y, count, triangle);
}

void multiplyTransposed(Kernel kernel, View C, ConstView D, double s, const ConstView* X, const ConstView* Y,
                        int count, Triangle triangle) {
#if defined(GLISSADE_AVX2_KERNELS)
  // Kernel::Avx512 too: its dot products sum their lanes as on a machine without AVX-512 (header).
  if (kernel != Kernel::Eigen) return avx2::multiplyTransposed(C, D, s, X, Y, count, triangle);
#endif
  multiplyEigen<true>(C, D, s, X, Y, count, triangle);
}

void transpose(Kernel kernel, View dst, ConstView src) {
#if defined(GLISSADE_AVX2_KERNELS)
  if (kernel != Kernel::Eigen) return avx2::transpose(dst, src);
#endif
  map(dst) = map(src).transpose();
}

void copyLowerToUpper(View C) {
  // Below each diagonal block of 4 columns, the block column's rows under it are transposed onto
  // the block row beside it; the diagonal blocks entry by entry.
  const int n = C.cols;
  const long ld = C.stride;
  for (int j0 = 0; j0 < n; j0 += 4) {
    const int width = n - j0 < 4 ? n - j0 : 4;
    for (int j = j0 + 1; j < j0 + width; ++j)
      for (int i = j0; i < j; ++i) C.data[i + j * ld] = C.data[j + i * ld];
    const int below = n - j0 - width;
    if (below > 0)
      transpose(buildKernel(), {C.data + j0 + (j0 + width) * ld, width, below, C.stride},
                {C.data + j0 + width + j0 * ld, below, width, C.stride});
  }
}

}  // namespace glissade::dense
