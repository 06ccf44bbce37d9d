// The Riccati pass's dense kernels (src/solver/dense_products.hpp) against plain triple loops, for
// every kernel this build has, over shapes that exercise every register block and remainder
// (rows, columns and depths 1 .. 3 blocks, not multiples of the vector width), with strides
// larger than the rows (blocks inside bigger matrices, whose other entries must stay untouched).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "solver/dense_products.hpp"

namespace glissade::dense {
namespace {

// A column-major matrix inside a larger buffer: `pad` spare rows below each column and a guard
// value everywhere outside the block.
struct Padded {
  Padded(int rows, int cols, int pad, std::mt19937& rng) : rows(rows), cols(cols), stride(rows + pad) {
    buffer.assign(static_cast<std::size_t>(stride) * cols + 8, kGuard);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) (*this)(i, j) = u(rng);
  }
  double& operator()(int i, int j) { return buffer[i + static_cast<std::size_t>(j) * stride]; }
  double operator()(int i, int j) const { return buffer[i + static_cast<std::size_t>(j) * stride]; }
  View view() { return {buffer.data(), rows, cols, stride}; }
  ConstView constView() const { return {buffer.data(), rows, cols, stride}; }
  // Whether every entry outside the block still holds the guard.
  bool guardIntact() const {
    for (std::size_t k = 0; k < buffer.size(); ++k) {
      const std::size_t j = k / stride, i = k % stride;
      if ((j >= static_cast<std::size_t>(cols) || i >= static_cast<std::size_t>(rows)) && buffer[k] != kGuard)
        return false;
    }
    return true;
  }
  static constexpr double kGuard = 1234.5;
  int rows, cols, stride;
  std::vector<double> buffer;
};

std::vector<Kernel> kernels() {
  std::vector<Kernel> all;
  for (Kernel k : {Kernel::Eigen, Kernel::Avx2, Kernel::Avx512})
    if (kernelAvailable(k)) all.push_back(k);
  return all;
}

std::string name(Kernel k) { return k == Kernel::Eigen ? "eigen" : k == Kernel::Avx2 ? "avx2" : "avx512"; }

// Shapes: around the block sizes (4, 8, 12, 24) and the Riccati's (12, 36).
const std::vector<int> kSizes = {1, 2, 3, 4, 5, 7, 8, 9, 12, 13, 23, 25, 36, 49};

TEST(DenseProducts, BuildKernelIsAvailable) { EXPECT_TRUE(kernelAvailable(buildKernel())); }

TEST(DenseProducts, MultiplyMatchesTripleLoop) {
  std::mt19937 rng(7);
  int cases = 0;
  for (Kernel kernel : kernels())
    for (int m : kSizes)
      for (int n : kSizes)
        for (int terms : {1, 2}) {
          const int k1 = (m * 5 + n * 3) % 41, k2 = terms == 2 ? (m + n) % 13 + 1 : 0;
          const bool withD = (m + n + k1) % 2 == 0;
          const double s = (m + n) % 3 == 0 ? -1.0 : (m % 2 ? 1.0 : 0.5);
          const Padded X1(m, k1, m % 3, rng), Y1(k1, n, 1, rng), X2(m, k2, 1, rng), Y2(k2, n, 2, rng),
              D(m, n, 2, rng);
          Padded C(m, n, 3, rng);
          const ConstView X[] = {X1.constView(), X2.constView()}, Y[] = {Y1.constView(), Y2.constView()};
          multiply(kernel, C.view(), withD ? D.constView() : ConstView{}, s, X, Y, terms, Triangle::Full);
          for (int i = 0; i < m; ++i)
            for (int j = 0; j < n; ++j) {
              double expected = 0.0;
              for (int p = 0; p < k1; ++p) expected += X1(i, p) * Y1(p, j);
              for (int p = 0; p < k2; ++p) expected += X2(i, p) * Y2(p, j);
              expected = (withD ? D(i, j) : 0.0) + s * expected;
              ASSERT_NEAR(C(i, j), expected, 1e-13 * (k1 + k2 + 1))
                  << name(kernel) << " m " << m << " n " << n << " depths " << k1 << ", " << k2 << " at " << i
                  << ", " << j;
            }
          ASSERT_TRUE(C.guardIntact()) << name(kernel) << " m " << m << " n " << n << " depths " << k1 << ", " << k2;
          ++cases;
        }
  EXPECT_GE(cases, 14 * 14 * 2);
}

TEST(DenseProducts, TransposeIsExact) {
  std::mt19937 rng(5);
  for (Kernel kernel : kernels())
    for (int m : kSizes)
      for (int n : kSizes) {
        const Padded S(m, n, 2, rng);
        Padded T(n, m, 1, rng);
        transpose(kernel, T.view(), S.constView());
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < n; ++j) ASSERT_EQ(T(j, i), S(i, j)) << name(kernel) << " " << m << " x " << n;
        ASSERT_TRUE(T.guardIntact()) << name(kernel) << " " << m << " x " << n;
      }
}

TEST(DenseProducts, MultiplyTransposedMatchesTripleLoop) {
  std::mt19937 rng(11);
  int cases = 0;
  for (Kernel kernel : kernels())
    for (int m : kSizes)
      for (int n : kSizes)
        for (int terms : {1, 2}) {
          const int k1 = (m * 7 + n) % 40, k2 = terms == 2 ? (m + n * 5) % 17 + 1 : 0;
          const bool withD = (m + n) % 2 == 1;
          const double s = terms == 2 ? 1.0 : -1.0;
          const Padded X1(k1, m, 1, rng), Y1(k1, n, 2, rng), X2(k2, m, 3, rng), Y2(k2, n, 0, rng),
              D(m, n, 1, rng);
          Padded C(m, n, 2, rng);
          const ConstView X[] = {X1.constView(), X2.constView()}, Y[] = {Y1.constView(), Y2.constView()};
          multiplyTransposed(kernel, C.view(), withD ? D.constView() : ConstView{}, s, X, Y, terms, Triangle::Full);
          for (int i = 0; i < m; ++i)
            for (int j = 0; j < n; ++j) {
              double expected = 0.0;
              for (int p = 0; p < k1; ++p) expected += X1(p, i) * Y1(p, j);
              for (int p = 0; p < k2; ++p) expected += X2(p, i) * Y2(p, j);
              expected = (withD ? D(i, j) : 0.0) + s * expected;
              ASSERT_NEAR(C(i, j), expected, 1e-13 * (k1 + k2 + 1))
                  << name(kernel) << " m " << m << " n " << n << " depths " << k1 << ", " << k2;
            }
          ASSERT_TRUE(C.guardIntact()) << name(kernel) << " m " << m << " n " << n;
          ++cases;
        }
  EXPECT_GE(cases, 14 * 14 * 2);
}

// The symmetric form of the Riccati pass, V = L + A^T (P A) + W^T K, in both products: the lower
// triangle, then mirrored.
TEST(DenseProducts, LowerTriangleThenMirrorIsTheSymmetricProduct) {
  std::mt19937 rng(3);
  for (Kernel kernel : kernels())
    for (bool transposed : {false, true})
      for (int n : kSizes)
        for (int k : {1, 5, 12, 36}) {
          const Padded A(k, n, 1, rng), B(k, n, 2, rng);
          Padded At(n, k, 0, rng), Bt(n, k, 3, rng), S(n, n, 0, rng), C(n, n, 1, rng);
          transpose(Kernel::Eigen, At.view(), A.constView());
          transpose(Kernel::Eigen, Bt.view(), B.constView());
          for (int j = 0; j < n; ++j)
            for (int i = 0; i < j; ++i) S(i, j) = S(j, i);
          // A^T A + B^T B + S is symmetric; only the lower triangle of the result is formed.
          const ConstView X[] = {A.constView(), B.constView()}, Xt[] = {At.constView(), Bt.constView()};
          if (transposed)
            multiplyTransposed(kernel, C.view(), S.constView(), 1.0, X, X, 2, Triangle::Lower);
          else
            multiply(kernel, C.view(), S.constView(), 1.0, Xt, X, 2, Triangle::Lower);
          copyLowerToUpper(C.view());
          for (int i = 0; i < n; ++i)
            for (int j = 0; j <= i; ++j) {
              double expected = S(i, j);
              for (int p = 0; p < k; ++p) expected += A(p, i) * A(p, j) + B(p, i) * B(p, j);
              ASSERT_NEAR(C(i, j), expected, 1e-13 * (2 * k + 1)) << name(kernel) << " n " << n << " k " << k;
              ASSERT_EQ(C(j, i), C(i, j)) << name(kernel) << " n " << n << " (exact symmetry)";
            }
          ASSERT_TRUE(C.guardIntact()) << name(kernel) << " n " << n << " k " << k;
        }
}

// The AVX-512 kernels give the AVX2 kernels' bits (dense_products.hpp), full and lower-triangle,
// with and without D, so a plan does not depend on whether the machine has AVX-512.
TEST(DenseProducts, Avx512GivesTheBitsOfAvx2) {
  if (!kernelAvailable(Kernel::Avx512) || !kernelAvailable(Kernel::Avx2))
    GTEST_SKIP() << "this build has no AVX-512 kernels (the machine or the compiler lacks AVX-512F)";
  std::mt19937 rng(11);
  int cases = 0;
  for (int m : kSizes)
    for (int n : kSizes)
      for (int terms : {1, 2})
        for (const Triangle triangle : {Triangle::Full, Triangle::Lower}) {
          if (triangle == Triangle::Lower && m != n) continue;
          const int k1 = (m * 7 + n) % 45 + 1, k2 = terms == 2 ? (m + 2 * n) % 17 + 1 : 0;
          const bool withD = (m + n) % 2 == 1;
          const Padded X1(m, k1, 1, rng), Y1(k1, n, 2, rng), X2(m, k2, 3, rng), Y2(k2, n, 1, rng), D(m, n, 1, rng);
          const Padded X1t(k1, m, 2, rng), X2t(k2, m, 1, rng);
          const ConstView X[] = {X1.constView(), X2.constView()}, Xt[] = {X1t.constView(), X2t.constView()},
                          Y[] = {Y1.constView(), Y2.constView()};
          const ConstView d = withD ? D.constView() : ConstView{};
          for (const bool transposed : {false, true}) {
            Padded a(m, n, 2, rng), b(m, n, 2, rng);
            b.buffer = a.buffer;
            for (const auto& [kernel, C] : {std::pair<Kernel, Padded*>{Kernel::Avx2, &a}, {Kernel::Avx512, &b}}) {
              if (transposed)
                multiplyTransposed(kernel, C->view(), d, -0.75, Xt, Y, terms, triangle);
              else
                multiply(kernel, C->view(), d, -0.75, X, Y, terms, triangle);
              if (triangle == Triangle::Lower) copyLowerToUpper(C->view());
            }
            ASSERT_EQ(a.buffer, b.buffer) << (transposed ? "multiplyTransposed" : "multiply") << " m " << m << " n " << n
                                          << " depths " << k1 << ", " << k2;
            ++cases;
          }
        }
  EXPECT_GT(cases, 400);
}

// A build on an x86-64 machine with AVX2 has the vector kernels (the build's own CPU check
// guarantees they run here).
TEST(DenseProducts, VectorKernelsMatchTheBuild) {
#if defined(__AVX2__) && defined(__FMA__)
  EXPECT_TRUE(kernelAvailable(Kernel::Avx2));
  EXPECT_NE(buildKernel(), Kernel::Eigen);
#else
  EXPECT_EQ(buildKernel(), Kernel::Eigen);
#endif
}

}  // namespace
}  // namespace glissade::dense
