#pragma once
/// A sparse linear system assembled row by row on several threads straight into compressed
/// row storage (each thread fills a contiguous block of rows; the blocks are joined in order),
/// and its solution with Eigen's BiCGSTAB (van der Vorst 1992, SIAM J. Sci. Stat. Comput. 13,
/// 631) and a diagonal preconditioner, warm-started from a guess.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <vector>

#include "core/thread_share.h"

namespace shelter {

struct CoarseSpace;

/// Row-major sparse matrix, the storage the solver multiplies with on several threads.
using SparseRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

/// One row being filled, appended straight to its thread's columns and values (the rows of a
/// thread follow one another there): the entries from `first` on are this row's.
struct RowEntries {
  std::vector<int>* cols;       ///< the thread's columns
  std::vector<double>* values;  ///< the thread's values
  std::size_t first = 0;        ///< where this row's entries start in both
  /// Appends one entry.
  void add(int col, double value) {
    cols->push_back(col);
    values->push_back(value);
  }
  /// The value of this row's k-th entry.
  double& value(std::size_t k) { return (*values)[first + k]; }
  /// Entries of this row so far.
  std::size_t size() const { return cols->size() - first; }
};

/// Each thread's rows while they are assembled, kept from one assembly to the next so that a
/// step allocates (and first touches) nothing: at dp 0.0125 m a system is 150 MB.
struct RowScratch {
  std::vector<std::vector<int>> cols;       ///< each thread's column indices
  std::vector<std::vector<double>> values;  ///< each thread's values
  std::vector<int> length;                  ///< row lengths, then row starts
  /// Each thread's first row (threads + 1 entries) when set by split_rows_by_cost; empty: equal
  /// counts of rows
  std::vector<int> first_row;
  std::vector<double> cost_before;  ///< split_rows_by_cost: the cost of the rows before each row
};

/// Sets scratch.first_row so that each of `threads` threads gets a contiguous run of rows
/// 0..n-1 of about the same total cost (cost(k) >= 0, e.g. the row's neighbours): rows of
/// different kinds cost different amounts, and which thread fills a row changes no bit.
template <class CostFn>
void split_rows_by_cost(int n, int threads, CostFn&& cost, RowScratch& scratch) {
  const int T = threads > 0 ? threads : 1;
  std::vector<int>& first = scratch.first_row;
  first.assign(static_cast<std::size_t>(T) + 1, n);
  first[0] = 0;
  // Each row's cost once (the split is redone every step): the running sums, then the cuts.
  std::vector<double>& before = scratch.cost_before;
  before.resize(static_cast<std::size_t>(n) + 1);
  before[0] = 0;
  for (int k = 0; k < n; ++k) before[k + 1] = before[k] + cost(k);
  const double total = before[static_cast<std::size_t>(n)];
  int t = 1;
  for (int k = 0; k < n && t < T; ++k)
    while (t < T && before[k + 1] >= total * t / T) first[static_cast<std::size_t>(t++)] = k + 1;
}

/// Fills rows 0..n-1 by calling row(k, entries, rhs_k) on `threads` threads (entries arrive
/// cleared) into A (n x n) and b, using `scratch` for the threads' rows: each thread a contiguous
/// run, of equal counts of rows or as scratch.first_row says when it was set for these n rows
/// and threads.
template <class RowFn>
void assemble_rows(int n, int threads, RowFn&& row, SparseRowMatrix& A, Eigen::VectorXd& b,
                   RowScratch& scratch);

/// The same with scratch of its own.
template <class RowFn>
void assemble_rows(int n, int threads, RowFn&& row, SparseRowMatrix& A, Eigen::VectorXd& b) {
  RowScratch scratch;
  assemble_rows(n, threads, row, A, b, scratch);
}

/// Rows grouped for a Gauss-Seidel sweep on several threads (solve_bicgstab_sgs): the groups of
/// one colour are swept side by side, the colours one after the other.
struct SweepGroups {
  std::vector<int> group;   ///< the group of each row
  std::vector<int> colour;  ///< the colour of each group; colours are swept in increasing order
};

/// One pressure Poisson system as the incompressible scheme solves it: A x = b from the guess.
struct PressureSystem {
  const SparseRowMatrix& A;      ///< the matrix, row-major
  const Eigen::VectorXd& b;      ///< the right-hand side
  const Eigen::VectorXd& guess;  ///< the warm start (the last pressure of each unknown)
  double tolerance;              ///< the relative residual the solve must reach
  const SweepGroups* groups = nullptr;  ///< the rows' sweep groups (by position along x)
};

/// Outcome of one solve.
struct LinearSolve {
  int iterations = 0;      ///< BiCGSTAB iterations
  double residual = 0;     ///< |A x - b| / |b| at the end
  bool converged = false;  ///< residual within the tolerance
};

/// Solves A x = b to the relative tolerance in at most max_iterations, starting from x.
LinearSolve solve_bicgstab(const SparseRowMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                           double tolerance, int max_iterations);

/// What solve_bicgstab_float keeps from one solve to the next, so that a step allocates
/// nothing: the rounded coefficients, the Krylov vectors and the partial sums.
struct BicgstabWorkspace {
  std::vector<float> values;                                ///< A's coefficients in float
  /// The iteration's vectors (std::vector: a resize within the capacity allocates nothing)
  std::vector<double> inv_diag, r, r0, p, v, y, s, z, t;
  std::vector<double> part;                                 ///< partial sums of each block
  std::vector<long> first_block;                            ///< each thread's first block
  /// Bytes held.
  std::size_t bytes() const {
    std::size_t total = values.capacity() * sizeof(float) + part.capacity() * sizeof(double);
    for (const auto* v : {&inv_diag, &r, &r0, &p, &v, &y, &s, &z, &t})
      total += v->capacity() * sizeof(double);
    return total;
  }
};

/// Bytes held by a matrix (its coefficients, columns and row starts) and by assembly rows.
inline std::size_t sparse_bytes(const SparseRowMatrix& A, const RowScratch& scratch) {
  std::size_t total =
      static_cast<std::size_t>(A.data().allocatedSize()) * (sizeof(double) + sizeof(int)) +
      static_cast<std::size_t>(A.outerSize() + 1) * sizeof(int) +
      scratch.length.capacity() * sizeof(int) + scratch.cost_before.capacity() * sizeof(double);
  for (const auto& c : scratch.cols) total += c.capacity() * sizeof(int);
  for (const auto& v : scratch.values) total += v.capacity() * sizeof(double);
  return total;
}

/// The same BiCGSTAB (van der Vorst 1992, Algorithm "Bi-CGSTAB", with the diagonal as right
/// preconditioner and Eigen's restart when r0 . r vanishes) on A's coefficients rounded to
/// single precision, with the vectors and every sum in double: the matrix streams at 8 bytes a
/// coefficient instead of 12. The products and the element-wise updates run on `threads`
/// threads; each dot product is summed by fixed blocks of rows in a fixed order, so the
/// iterates do not depend on the thread count. The rounded matrix is the system solved: the
/// residual reported is |A_f x - b| / |b|. Each thread takes a contiguous run of row blocks
/// with about the same number of coefficients.
///
/// With `coarse`, the preconditioner is two-level (coarse_space.h) instead of the diagonal: the
/// coarse space is built from this matrix into `coarse`, the last `separate` unknowns each their
/// own aggregate; where its coarse operator cannot be factorised the diagonal is used
/// (coarse->factorised then reads false, as it does when the warm start needs no iteration).
LinearSolve solve_bicgstab_float(const SparseRowMatrix& A, const Eigen::VectorXd& b,
                                 Eigen::VectorXd& x, double tolerance, int max_iterations,
                                 int threads, BicgstabWorkspace& workspace,
                                 CoarseSpace* coarse = nullptr, long separate = 0);

template <class RowFn>
void assemble_rows(int n, int threads, RowFn&& row, SparseRowMatrix& A, Eigen::VectorXd& b,
                   RowScratch& scratch) {
  b.resize(n);
  const int T = threads > 0 ? threads : 1;
  std::vector<std::vector<int>>& cols = scratch.cols;
  std::vector<std::vector<double>>& vals = scratch.values;
  if (cols.size() < static_cast<std::size_t>(T)) {
    cols.resize(static_cast<std::size_t>(T));
    vals.resize(static_cast<std::size_t>(T));
  }
  for (int t = 0; t < T; ++t) {
    cols[static_cast<std::size_t>(t)].clear();
    vals[static_cast<std::size_t>(t)].clear();
  }
  std::vector<int>& length = scratch.length;
  length.assign(static_cast<std::size_t>(n) + 1, 0);
  const std::vector<int>& first = scratch.first_row;
  const bool split = first.size() == static_cast<std::size_t>(T) + 1 && first.back() == n;
  // The calling thread's rows [lo, hi).
  auto share = [&]() {
    const ThreadShare equal = thread_share(n);
    if (!split) return equal;
    const auto t = static_cast<std::size_t>(equal.thread);
    return ThreadShare{equal.thread, first[t], first[t + 1]};
  };
#pragma omp parallel num_threads(T)
  {
    const auto [t, lo, hi] = share();
    // The thread's buffers are moved to its own stack while it appends: their headers lie side
    // by side in `scratch`, and appending there would share one cache line between threads.
    std::vector<int> my_cols;
    std::vector<double> my_vals;
    my_cols.swap(cols[t]);
    my_vals.swap(vals[t]);
    RowEntries e{&my_cols, &my_vals};
    for (long k = lo; k < hi; ++k) {
      e.first = my_cols.size();
      double rhs = 0;
      row(static_cast<int>(k), e, rhs);
      b[k] = rhs;
      length[k + 1] = static_cast<int>(e.size());
    }
    my_cols.swap(cols[t]);
    my_vals.swap(vals[t]);
  }
  for (int k = 0; k < n; ++k) length[k + 1] += length[k];
  A.resize(n, n);
  // Room for an eighth more, so that a system a little larger than the last one does not
  // allocate again (resize keeps the storage; it only forgets the entries).
  A.reserve(length[n] + length[n] / 8);
  A.resizeNonZeros(length[n]);
  std::copy(length.begin(), length.end(), A.outerIndexPtr());
  // Each thread copies its own block to where its rows start.
#pragma omp parallel num_threads(T)
  {
    const auto [t, lo, hi] = share();
    (void)hi;
    std::copy(cols[t].begin(), cols[t].end(), A.innerIndexPtr() + length[lo]);
    std::copy(vals[t].begin(), vals[t].end(), A.valuePtr() + length[lo]);
  }
}

}  // namespace shelter
