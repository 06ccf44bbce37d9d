// The AVX-512F kernels of dense_products.hpp. This file alone is compiled with -mavx512f (in
// builds whose machine has it, src/solver/CMakeLists.txt), and includes nothing with external
// linkage but the declarations of dense_products.hpp, so no AVX-512 code can take the place of
// another file's at link time.
#include "dense_products_kernels.hpp"

namespace glissade::dense {
namespace {

struct Avx512 {
  using Vec = __m512d;
  using Mask = __mmask8;
  static constexpr int kWidth = 8;
  // Multiply: 3 x 8 accumulators (24 x 8 entries of C) of the 32 registers.
  static constexpr int kBlockVectors = 3;
  static constexpr int kBlockColumns = 8;

  static Vec zero() { return _mm512_setzero_pd(); }
  static Vec load(const double* p) { return _mm512_loadu_pd(p); }
  static Vec load(const double* p, Mask m) { return _mm512_maskz_loadu_pd(m, p); }
  static void store(double* p, Vec v, Mask m) { _mm512_mask_storeu_pd(p, m, v); }
  static Vec broadcast(double x) { return _mm512_set1_pd(x); }
  static Vec fma(Vec a, Vec b, Vec c) { return _mm512_fmadd_pd(a, b, c); }
  static Mask mask(int n) { return static_cast<Mask>((1u << n) - 1u); }
};

}  // namespace

namespace avx512 {

void multiply(View C, ConstView D, double s, const ConstView* X, const ConstView* Y, int count, Triangle triangle) {
  multiplyWith<Avx512>(C, D, s, X, Y, count, triangle);
}

}  // namespace avx512
}  // namespace glissade::dense
