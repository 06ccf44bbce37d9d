#pragma once
// Dense products of the Riccati recursion (solver/riccati.hpp), for the small column-major
// matrices of one knot (tens of rows: they stay in the L1 cache, so the kernels read them in place,
// without the packing a general GEMM does first):
//   multiply:            C = D + s (X1 Y1 + X2 Y2)           X_t: m x k_t,  Y_t: k_t x n
//   multiplyTransposed:  C = D + s (X1^T Y1 + X2^T Y2)       X_t: k_t x m,  Y_t: k_t x n
// and transpose. The first is the fast one (outer products of columns of X_t with entries of
// Y_t, accumulated in registers); the second sums dot products of columns, whose lanes must be
// added up at the end, and serves matrix-vector products and small blocks. With Triangle::Lower
// either forms only the lower triangle of a square C (the blocks that meet it: entries above the
// diagonal inside them are written too, with values that are right up to round-off);
// copyLowerToUpper then makes C exactly symmetric.
//
// Kernels: Kernel::Eigen (Eigen's products, any CPU), Kernel::Avx2 (AVX2/FMA, register blocks of
// 12 x 4 and 4 x 3) and Kernel::Avx512 (AVX-512F multiply, 24 x 8 blocks; an unavailable kernel
// runs as Kernel::Eigen), the last two in their own
// files (dense_products_avx2.cpp, dense_products_avx512.cpp), compiled where the build has the
// instructions (CMakeLists.txt). buildKernel() is the widest one the build has; the kernels sum in
// a fixed order, so a build's results are the same on every run and thread count. Avx2 and Avx512
// give the same bits: multiply accumulates each entry of C over the depth in the same order
// whatever the vector width (lanes are different entries), and multiplyTransposed, whose lanes
// split the depth, runs the AVX2 kernel for both. So a plan is the same on a machine with
// AVX-512 as on one with AVX2/FMA only. Entries of C
// outside its rows and columns are never written; C must not overlap X or Y (it may be D).
// Allocation-free.
namespace glissade::dense {

/// A column-major block: element (r, c) at data[r + c * stride] (stride >= rows).
struct ConstView {
  const double* data = nullptr;
  int rows = 0;
  int cols = 0;
  int stride = 0;
};

struct View {
  double* data = nullptr;
  int rows = 0;
  int cols = 0;
  int stride = 0;
};

enum class Kernel { Eigen, Avx2, Avx512 };
enum class Triangle { Full, Lower };

/// The widest kernel this build has (the one the Riccati pass uses).
Kernel buildKernel();

/// Whether this build has `kernel` (Eigen always; the others where compiled in).
bool kernelAvailable(Kernel kernel);

/// C = D + s sum_t X_t Y_t over terms t < count (1 or 2); D with data == nullptr stands for zero.
/// X_t.rows == C.rows, X_t.cols == Y_t.rows (the depth, may be 0), Y_t.cols == C.cols, D as C.
/// Triangle::Lower needs a square C.
void multiply(Kernel kernel, View C, ConstView D, double s, const ConstView* X, const ConstView* Y, int count,
              Triangle triangle);

/// C = D + s sum_t X_t^T Y_t over terms t < count (1 or 2); X_t.rows == Y_t.rows (the depth,
/// may be 0), X_t.cols == C.rows, Y_t.cols == C.cols, D as in multiply.
void multiplyTransposed(Kernel kernel, View C, ConstView D, double s, const ConstView* X, const ConstView* Y,
                        int count, Triangle triangle);

// The vector kernels behind the two products (dense_products_avx2.cpp, dense_products_avx512.cpp),
// defined only in builds that have them (kernelAvailable); the AVX2 transpose and transposed
// product serve both.
namespace avx2 {
void multiply(View C, ConstView D, double s, const ConstView* X, const ConstView* Y, int count, Triangle triangle);
void multiplyTransposed(View C, ConstView D, double s, const ConstView* X, const ConstView* Y, int count,
                        Triangle triangle);
void transpose(View dst, ConstView src);
}  // namespace avx2
namespace avx512 {
void multiply(View C, ConstView D, double s, const ConstView* X, const ConstView* Y, int count, Triangle triangle);
}  // namespace avx512

/// dst = src^T (dst.rows == src.cols, dst.cols == src.rows; no overlap).
void transpose(Kernel kernel, View dst, ConstView src);

/// Copies the strict lower triangle of the square C onto its upper triangle.
void copyLowerToUpper(View C);

}  // namespace glissade::dense
