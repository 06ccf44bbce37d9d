#pragma once
// The register-blocked kernels of dense_products.hpp, written once over a vector type T (the
// Avx2 and Avx512 structs of dense_products_avx2.cpp and dense_products_avx512.cpp, which include
// this file). Everything here has internal linkage and uses no standard-library code, so the
// AVX-512 file's copies never stand in for the AVX2 ones at link time.
//
// multiplyWith and multiplyTransposedWith are the two products; transposeBlocks (plain AVX2) is
// the AVX2 file's transpose. The AVX-512 file instantiates multiplyWith only: the transposed
// product's lanes split the depth, so a wider vector would sum in another order, and the AVX-512
// build runs the AVX2 one (dense_products.hpp). T provides: Vec, Mask, kWidth (lanes),
// kBlockVectors and kBlockColumns (the multiply kernel's register block: kBlockVectors * kWidth
// rows by kBlockColumns columns); zero(), load(p), load(p, mask), store(p, v, mask),
// broadcast(x), fma(a, b, c) (a b + c, one rounding), mask(n) (the first n lanes, 1 <= n <=
// kWidth); and for multiplyTransposedWith kDotColumns (its block: 4 rows by kDotColumns columns)
// and sum4(a0, a1, a2, a3) (the four sums of lanes, as one __m256d).
#include <immintrin.h>

#include "dense_products.hpp"

// Register blocks are fully unrolled (loops over compile-time block sizes), so that the
// compiler keeps each accumulator in a register.
#if defined(__clang__)
#define GLISSADE_UNROLL _Pragma("clang loop unroll(full)")
#else
#define GLISSADE_UNROLL _Pragma("GCC unroll 32")
#endif

namespace glissade::dense {
namespace {

inline int smaller(int a, int b) { return a < b ? a : b; }

// [sum of a0's lanes, a1's, a2's, a3's].
inline __m256d sumLanes(__m256d a0, __m256d a1, __m256d a2, __m256d a3) {
  const __m256d t0 = _mm256_hadd_pd(a0, a1);  // a0[0]+a0[1], a1[0]+a1[1], a0[2]+a0[3], a1[2]+a1[3]
  const __m256d t1 = _mm256_hadd_pd(a2, a3);
  return _mm256_add_pd(_mm256_permute2f128_pd(t0, t1, 0x20), _mm256_permute2f128_pd(t0, t1, 0x31));
}

// The first n of the 4 lanes of a __m256d (1 <= n <= 4).
inline __m256i mask4(int n) { return _mm256_cmpgt_epi64(_mm256_set1_epi64x(n), _mm256_setr_epi64x(0, 1, 2, 3)); }

// C(i0.., j0..) = D + s sum_t X_t Y_t over a block of RV vectors (the last one masked by
// `last`) by CJ columns: for each p, a column of X_t times the broadcast entries of a row of Y_t
// (outer products, no reduction). c = &C(i0, j0), d = &D(i0, j0) or null.
template <class T, int RV, int CJ>
void multiplyBlock(double* c, int ldc, const double* d, int ldd, double s, const ConstView* X, const ConstView* Y,
                   int count, int i0, int j0, typename T::Mask last) {
  using Vec = typename T::Vec;
  constexpr int W = T::kWidth;
  Vec acc[RV][CJ];
  GLISSADE_UNROLL
  for (int r = 0; r < RV; ++r)
    GLISSADE_UNROLL
    for (int b = 0; b < CJ; ++b) acc[r][b] = T::zero();
  for (int t = 0; t < count; ++t) {
    const double* x = X[t].data + i0;
    const double* y = Y[t].data + static_cast<long>(j0) * Y[t].stride;
    const long ldx = X[t].stride, ldy = Y[t].stride;
    const int depth = X[t].cols;
    for (int p = 0; p < depth; ++p) {
      const double* xp = x + p * ldx;
      Vec xv[RV];
      GLISSADE_UNROLL
      for (int r = 0; r + 1 < RV; ++r) xv[r] = T::load(xp + r * W);
      xv[RV - 1] = T::load(xp + (RV - 1) * W, last);
      GLISSADE_UNROLL
      for (int b = 0; b < CJ; ++b) {
        const Vec yb = T::broadcast(y[p + b * ldy]);
        GLISSADE_UNROLL
        for (int r = 0; r < RV; ++r) acc[r][b] = T::fma(xv[r], yb, acc[r][b]);
      }
    }
  }
  const Vec scale = T::broadcast(s);
  const typename T::Mask full = T::mask(W);
  GLISSADE_UNROLL
  for (int b = 0; b < CJ; ++b)
    GLISSADE_UNROLL
    for (int r = 0; r < RV; ++r) {
      const typename T::Mask m = r + 1 < RV ? full : last;
      const long offset = r * W;
      const Vec base = d ? T::load(d + offset + static_cast<long>(b) * ldd, m) : T::zero();
      T::store(c + offset + static_cast<long>(b) * ldc, T::fma(scale, acc[r][b], base), m);
    }
}

// The column count of a block, dispatched to its instantiation (CJ = T::kBlockColumns down to 1).
template <class T, int RV, int CJ>
void multiplyColumns(int columns, double* c, int ldc, const double* d, int ldd, double s, const ConstView* X,
                     const ConstView* Y, int count, int i0, int j0, typename T::Mask last) {
  if constexpr (CJ > 1) {
    if (columns < CJ)
      return multiplyColumns<T, RV, CJ - 1>(columns, c, ldc, d, ldd, s, X, Y, count, i0, j0, last);
  }
  multiplyBlock<T, RV, CJ>(c, ldc, d, ldd, s, X, Y, count, i0, j0, last);
}

template <class T, int RV>
void multiplyVectors(int vectors, int columns, double* c, int ldc, const double* d, int ldd, double s,
                     const ConstView* X, const ConstView* Y, int count, int i0, int j0, typename T::Mask last) {
  if constexpr (RV > 1) {
    if (vectors < RV)
      return multiplyVectors<T, RV - 1>(vectors, columns, c, ldc, d, ldd, s, X, Y, count, i0, j0, last);
  }
  multiplyColumns<T, RV, T::kBlockColumns>(columns, c, ldc, d, ldd, s, X, Y, count, i0, j0, last);
}

template <class T>
void multiplyWith(View C, ConstView D, double s, const ConstView* X, const ConstView* Y, int count, Triangle triangle) {
  constexpr int W = T::kWidth;
  constexpr int rowsPerBlock = T::kBlockVectors * W;
  for (int j0 = 0; j0 < C.cols; j0 += T::kBlockColumns) {
    const int columns = smaller(T::kBlockColumns, C.cols - j0);
    // With Triangle::Lower, from the vector that holds row j0.
    for (int i0 = triangle == Triangle::Lower ? j0 / W * W : 0; i0 < C.rows; i0 += rowsPerBlock) {
      const int rows = smaller(rowsPerBlock, C.rows - i0);
      const int vectors = (rows + W - 1) / W;
      multiplyVectors<T, T::kBlockVectors>(vectors, columns, C.data + i0 + static_cast<long>(j0) * C.stride, C.stride,
                                           D.data ? D.data + i0 + static_cast<long>(j0) * D.stride : nullptr, D.stride,
                                           s, X, Y, count, i0, j0, T::mask(rows - (vectors - 1) * W));
    }
  }
}

// C(i0..i0+RI, j0..j0+CJ) = D + s sum_t X_t(:, i)^T Y_t(:, j): dot products of columns, lanes
// accumulated along the depth and summed at the end (rows RI..3 of the block stay zero).
template <class T, int RI, int CJ>
void dotBlock(double* c, int ldc, const double* d, int ldd, double s, const ConstView* X, const ConstView* Y, int count,
              int i0, int j0) {
  using Vec = typename T::Vec;
  constexpr int W = T::kWidth;
  Vec acc[4][CJ];
  GLISSADE_UNROLL
  for (int a = 0; a < 4; ++a)
    GLISSADE_UNROLL
    for (int b = 0; b < CJ; ++b) acc[a][b] = T::zero();
  for (int t = 0; t < count; ++t) {
    const double* x = X[t].data + static_cast<long>(i0) * X[t].stride;
    const double* y = Y[t].data + static_cast<long>(j0) * Y[t].stride;
    const int ldx = X[t].stride, ldy = Y[t].stride, depth = X[t].rows;
    int p = 0;
    for (; p + W <= depth; p += W) {
      Vec yv[CJ];
      GLISSADE_UNROLL
      for (int b = 0; b < CJ; ++b) yv[b] = T::load(y + static_cast<long>(b) * ldy + p);
      GLISSADE_UNROLL
      for (int a = 0; a < RI; ++a) {
        const Vec xa = T::load(x + static_cast<long>(a) * ldx + p);
        GLISSADE_UNROLL
        for (int b = 0; b < CJ; ++b) acc[a][b] = T::fma(xa, yv[b], acc[a][b]);
      }
    }
    if (p < depth) {
      const typename T::Mask m = T::mask(depth - p);
      Vec yv[CJ];
      GLISSADE_UNROLL
      for (int b = 0; b < CJ; ++b) yv[b] = T::load(y + static_cast<long>(b) * ldy + p, m);
      GLISSADE_UNROLL
      for (int a = 0; a < RI; ++a) {
        const Vec xa = T::load(x + static_cast<long>(a) * ldx + p, m);
        GLISSADE_UNROLL
        for (int b = 0; b < CJ; ++b) acc[a][b] = T::fma(xa, yv[b], acc[a][b]);
      }
    }
  }
  const __m256d scale = _mm256_set1_pd(s);
  const __m256i m = mask4(RI);
  GLISSADE_UNROLL
  for (int b = 0; b < CJ; ++b) {
    const __m256d sums = T::sum4(acc[0][b], acc[1][b], acc[2][b], acc[3][b]);
    const __m256d base = d ? _mm256_maskload_pd(d + static_cast<long>(b) * ldd, m) : _mm256_setzero_pd();
    _mm256_maskstore_pd(c + static_cast<long>(b) * ldc, m, _mm256_fmadd_pd(scale, sums, base));
  }
}

template <class T, int RI, int CJ>
void dotColumns(int columns, double* c, int ldc, const double* d, int ldd, double s, const ConstView* X,
                const ConstView* Y, int count, int i0, int j0) {
  if constexpr (CJ > 1) {
    if (columns < CJ) return dotColumns<T, RI, CJ - 1>(columns, c, ldc, d, ldd, s, X, Y, count, i0, j0);
  }
  dotBlock<T, RI, CJ>(c, ldc, d, ldd, s, X, Y, count, i0, j0);
}

template <class T, int RI>
void dotRows(int rows, int columns, double* c, int ldc, const double* d, int ldd, double s, const ConstView* X,
             const ConstView* Y, int count, int i0, int j0) {
  if constexpr (RI > 1) {
    if (rows < RI) return dotRows<T, RI - 1>(rows, columns, c, ldc, d, ldd, s, X, Y, count, i0, j0);
  }
  dotColumns<T, RI, T::kDotColumns>(columns, c, ldc, d, ldd, s, X, Y, count, i0, j0);
}

template <class T>
void multiplyTransposedWith(View C, ConstView D, double s, const ConstView* X, const ConstView* Y, int count,
                            Triangle triangle) {
  for (int j0 = 0; j0 < C.cols; j0 += T::kDotColumns) {
    const int columns = smaller(T::kDotColumns, C.cols - j0);
    // Row blocks start at multiples of 4; with Triangle::Lower, at the one holding row j0.
    for (int i0 = triangle == Triangle::Lower ? j0 / 4 * 4 : 0; i0 < C.rows; i0 += 4) {
      const long ci = i0 + static_cast<long>(j0) * C.stride;
      dotRows<T, 4>(smaller(4, C.rows - i0), columns, C.data + ci, C.stride,
                    D.data ? D.data + i0 + static_cast<long>(j0) * D.stride : nullptr, D.stride, s, X, Y, count, i0,
                    j0);
    }
  }
}

// dst = src^T by 4 x 4 blocks (four columns of src in registers, transposed by unpacks and lane
// permutes), the edges entry by entry.
inline void transposeBlocks(View dst, ConstView src) {
  const int rows = src.rows, cols = src.cols;
  const long ls = src.stride, ld = dst.stride;
  int j = 0;
  for (; j + 4 <= cols; j += 4) {
    int i = 0;
    for (; i + 4 <= rows; i += 4) {
      const double* s0 = src.data + i + j * ls;
      const __m256d r0 = _mm256_loadu_pd(s0), r1 = _mm256_loadu_pd(s0 + ls), r2 = _mm256_loadu_pd(s0 + 2 * ls),
                    r3 = _mm256_loadu_pd(s0 + 3 * ls);
      const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1), t2 = _mm256_unpacklo_pd(r2, r3),
                    t3 = _mm256_unpackhi_pd(r2, r3);
      double* d0 = dst.data + j + i * ld;
      _mm256_storeu_pd(d0, _mm256_permute2f128_pd(t0, t2, 0x20));
      _mm256_storeu_pd(d0 + ld, _mm256_permute2f128_pd(t1, t3, 0x20));
      _mm256_storeu_pd(d0 + 2 * ld, _mm256_permute2f128_pd(t0, t2, 0x31));
      _mm256_storeu_pd(d0 + 3 * ld, _mm256_permute2f128_pd(t1, t3, 0x31));
    }
    for (; i < rows; ++i)
      for (int b = 0; b < 4; ++b) dst.data[j + b + i * ld] = src.data[i + (j + b) * ls];
  }
  for (; j < cols; ++j)
    for (int i = 0; i < rows; ++i) dst.data[j + i * ld] = src.data[i + j * ls];
}

}  // namespace
}  // namespace glissade::dense
