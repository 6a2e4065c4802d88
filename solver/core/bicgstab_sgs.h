#pragma once
/// BiCGSTAB preconditioned by a symmetric Gauss-Seidel sweep, applied with Eisenstat's trick so
/// that an iteration streams the matrix once per product, as an unpreconditioned one does
/// (Eisenstat 1981, SIAM J. Sci. Stat. Comput. 2, 1, Eqs. 2.3-2.5; Saad, Iterative Methods for
/// Sparse Linear Systems, 2nd ed. 2003, §9.2 and §12.4 for the multicolour sweep). The sweep
/// runs on several threads over groups of rows: groups of one colour are swept side by side,
/// the colours one after the other, and a coefficient that couples two groups of the same
/// colour is left out of the sweep (the preconditioner is then a block one there, the system
/// solved is still A x = b). The iterates depend on the groups, never on the thread count.
#include <Eigen/Core>
#include <vector>

#include "core/sparse_rows.h"

namespace shelter {

/// Groups rows by their position along one axis: `slabs` slabs holding the same number of rows
/// (the last `extra` rows, if any, form a group of their own swept last), coloured alternately
/// so that two slabs of one colour are a slab apart; fewer slabs where the rows span less than
/// `slabs` times `min_width` (the kernel's support keeps same-coloured slabs uncoupled).
void slab_groups(const std::vector<double>& coordinate, int slabs, double min_width, int extra,
                 SweepGroups& out);

/// What solve_bicgstab_sgs keeps from one solve to the next, so that a step allocates nothing.
struct SgsWorkspace {
  std::vector<float> values;  ///< off-diagonal coefficients, in sweep order
  std::vector<int> columns;   ///< their columns
  std::vector<int> lower_end, coupled_end, upper_end;  ///< each row's parts of those arrays
  std::vector<double> diag, inv_diag;                  ///< the diagonal, and 1 / the sweep's pivot
  std::vector<int> group_start, group_rows, colour_start;  ///< rows of each group by colour
  std::vector<int> sweep_of, key, row_begin;  ///< each row's place in the sweep, its group, start
  /// The iteration's vectors.
  std::vector<double> r, rh, rh0, p, v, s, t, y, back, fwd, bh, xp, bp;
  std::vector<double> part;       ///< partial sums of each block of rows
  std::vector<long> first_block;  ///< each thread's first block
  /// Bytes held.
  std::size_t bytes() const {
    std::size_t total = values.capacity() * sizeof(float);
    for (const auto* v : {&columns, &lower_end, &coupled_end, &upper_end, &group_start, &group_rows,
                          &colour_start, &sweep_of, &key, &row_begin})
      total += v->capacity() * sizeof(int);
    for (const auto* v :
         {&diag, &inv_diag, &r, &rh, &rh0, &p, &v, &s, &t, &y, &back, &fwd, &bh, &xp, &bp, &part})
      total += v->capacity() * sizeof(double);
    return total;
  }
};

/// Solves A x = b from the guess in x to |b - A_f x| / |b| <= tolerance, A_f being A with its
/// coefficients rounded to single precision (the vectors and sums in double): BiCGSTAB (van der
/// Vorst 1992) on the split-preconditioned system (D + L)^-1 D A (D + U)^-1, L and U the parts
/// of A below and above the diagonal in the sweep's order, on `threads` threads. The stopping
/// test is taken on the preconditioned residual and confirmed on the true one (the iteration
/// goes on from the true residual when it is not met). A zero pivot is taken as 1.
LinearSolve solve_bicgstab_sgs(const SparseRowMatrix& A, const Eigen::VectorXd& b,
                               Eigen::VectorXd& x, double tolerance, int max_iterations,
                               int threads, const SweepGroups& groups, SgsWorkspace& workspace);

}  // namespace shelter
