#pragma once
/// A two-level preconditioner for the Poisson solve of the incompressible scheme, built from the
/// matrix alone.
///
/// The rows are grouped into aggregates by the first two steps of the aggregation of Vaněk,
/// Mandel & Brezina (1996, Computing 56, 179): a row whose neighbours are all still free becomes
/// a root and takes them; a row left over joins the aggregate of a neighbour the first step
/// placed; a row with none stands alone. The prolongation P is piecewise constant over the
/// aggregates and the coarse operator is Galerkin's for the system scaled by its diagonal D,
/// A_c = P^T D^-1 A P, factorised by sparse LU: the fluid's rows (a Laplacian) and the boundary
/// particles' rows (an interpolation) are in different units, and unscaled, the coarse
/// correction of an aggregate that holds both weighs them by their units.
///
/// A preconditioning step is the two-grid cycle with one Jacobi step before and after the coarse
/// correction (the V(1,1) "MG" preconditioner of Tang, Nabben, Vuik & Erlangga 2009, J. Sci.
/// Comput. 39, 340, with M = D):
///   y1 = D^-1 r,  r1 = r - A y1,  y2 = y1 + P A_c^-1 P^T D^-1 r1,  y = y2 + D^-1 (r - A y2).
/// The last residual is taken as r1 - (A P) e with e = A_c^-1 P^T D^-1 r1 and A P kept as a
/// sparse matrix of a few entries a row, so that a step costs one product with A and a fraction
/// of another. On the seed's fixed rectangle at dp 0.0125 m it takes a fifth of the diagonal's
/// iterations; below about 10^5 unknowns its set-up costs more than it saves
/// (docs/performance.md).
///
/// Everything is built in index order from the matrix, so the preconditioner, like the rest of
/// the solve, does not depend on the thread count.
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <cstddef>
#include <vector>

namespace shelter {

/// The coarse space of the two-level preconditioner, kept from one solve to the next so that
/// its buffers are allocated once.
struct CoarseSpace {
  int count = 0;                  ///< aggregates (unknowns of the coarse system)
  std::vector<int> aggregate;     ///< each row's aggregate
  std::vector<int> member_start;  ///< each aggregate's first entry in `members` (count + 1)
  std::vector<int> members;       ///< the rows of each aggregate, in index order
  std::vector<int> ap_start;      ///< A P: each row's first entry (n + 1)
  std::vector<int> ap_col;        ///< A P: the aggregate of each entry
  std::vector<float> ap_value;    ///< A P: each entry's coefficient
  std::vector<std::vector<int>> thread_cols;        ///< A P's rows while each thread forms its own
  std::vector<std::vector<double>> thread_values;   ///< their coefficients
  Eigen::SparseMatrix<double> coarse;               ///< A_c = P^T A P
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;  ///< A_c's factors
  Eigen::VectorXd restricted;                       ///< P^T D^-1 r1
  Eigen::VectorXd correction;                       ///< A_c^-1 P^T r
  std::vector<double> smoothed_residual;            ///< r1 = r - A D^-1 r
  std::vector<int> scratch;                         ///< the aggregation's and A_c's marks
  std::vector<unsigned char> first_step;  ///< 1 for a row the aggregation's first step placed
  bool factorised = false;  ///< A_c was factorised (false: the solve uses the diagonal alone)
  /// Bytes held by the coarse space's own buffers (the LU's factors not counted).
  std::size_t bytes() const;
};

/// The rows of an n x n matrix in compressed rows (row starts, columns, coefficients) that the
/// coarse space is built from.
struct CoarseRows {
  const int* outer;     ///< the n + 1 row starts
  const int* inner;     ///< each entry's column
  const float* values;  ///< each entry's coefficient
  long n;               ///< rows
  long separate;        ///< the last rows, each its own aggregate (the hull's velocity unknowns)
};

/// Groups the rows into aggregates (sequential, in index order). Rows in the last `separate`
/// are never taken into another's aggregate.
void build_aggregates(const CoarseRows& A, CoarseSpace& c);

/// One thread's marks while it forms rows of A P: for each aggregate, the last row that met it
/// and where that row keeps it.
struct CoarseRowMarks {
  std::vector<int> row;   ///< the last row that met each aggregate (-1: none yet)
  std::vector<int> slot;  ///< where in the thread's entries that row's entry for it is
  /// Marks for `count` aggregates, none met yet.
  explicit CoarseRowMarks(int count)
      : row(static_cast<std::size_t>(count), -1), slot(static_cast<std::size_t>(count), 0) {}
};

/// Appends row i of A P to one thread's entries (columns and coefficients) and returns its
/// length; rows are appended in increasing order, each thread with its own marks.
int append_coarse_row(const CoarseRows& A, const CoarseSpace& c, long i, CoarseRowMarks& m,
                      std::vector<int>& cols, std::vector<double>& values);

/// Forms A_c = P^T D^-1 (A P) and factorises it (sequential); sets c.factorised.
void factorise_coarse(CoarseSpace& c, const double* inv_diag);

/// The cycle's last two steps for rows [lo, hi), once c.correction holds e = A_c^-1 P^T D^-1 r1:
/// y_i += e_agg(i) + D^-1_ii (r1_i - (A P e)_i), where y holds y1 = D^-1 r on entry.
inline void correct_and_smooth(const CoarseSpace& c, const double* inv_diag, const double* r1,
                               double* y, long lo, long hi) {
  const double* e = c.correction.data();
  for (long i = lo; i < hi; ++i) {
    double ape = 0;
    for (int k = c.ap_start[i]; k < c.ap_start[i + 1]; ++k)
      ape += static_cast<double>(c.ap_value[k]) * e[c.ap_col[k]];
    y[i] += e[c.aggregate[i]] + inv_diag[i] * (r1[i] - ape);
  }
}

/// (P^T D^-1 r)_I for aggregates [lo, hi), each summed over its rows in index order.
inline void restrict_to_coarse(CoarseSpace& c, const double* inv_diag, const double* r, long lo,
                               long hi) {
  for (long I = lo; I < hi; ++I) {
    double s = 0;
    for (int k = c.member_start[I]; k < c.member_start[I + 1]; ++k) {
      const int i = c.members[k];
      s += inv_diag[i] * r[i];
    }
    c.restricted[I] = s;
  }
}

}  // namespace shelter
