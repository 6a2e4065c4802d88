#include <algorithm>
#include <cmath>
#include <limits>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/coarse_space.h"
#include "core/row_blocks.h"
#include "core/sparse_rows.h"
#include "core/thread_share.h"

namespace shelter {

namespace {

/// The matrix with single-precision coefficients, borrowing A's row starts and columns.
struct FloatRows {
  const int* outer;
  const int* inner;
  const float* values;
  /// (A_f y)_i in double. Four partial sums, so that a row of 40-70 coefficients is not one
  /// chain of dependent additions.
  double row_times(long i, const double* y) const {
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    int k = outer[i];
    const int e = outer[i + 1];
    for (; k + 4 <= e; k += 4) {
      s0 += static_cast<double>(values[k]) * y[inner[k]];
      s1 += static_cast<double>(values[k + 1]) * y[inner[k + 1]];
      s2 += static_cast<double>(values[k + 2]) * y[inner[k + 2]];
      s3 += static_cast<double>(values[k + 3]) * y[inner[k + 3]];
    }
    for (; k < e; ++k) s0 += static_cast<double>(values[k]) * y[inner[k]];
    return (s0 + s1) + (s2 + s3);
  }
};

}  // namespace

LinearSolve solve_bicgstab_float(const SparseRowMatrix& A, const Eigen::VectorXd& b,
                                 Eigen::VectorXd& x, double tolerance, int max_iterations,
                                 int threads, BicgstabWorkspace& w, CoarseSpace* coarse,
                                 long separate) {
  LinearSolve out;
  const long n = A.rows();
  if (n == 0) {
    out.converged = true;
    return out;
  }
  const double bnorm = b.norm();
  if (bnorm == 0) {  // the zero right-hand side has the zero solution
    x.setZero(n);
    out.converged = true;
    return out;
  }
  if (x.size() != n) x.setZero(n);
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* av = A.valuePtr();
  w.values.resize(static_cast<std::size_t>(A.nonZeros()));
  for (std::vector<double>* v : {&w.inv_diag, &w.r, &w.r0, &w.p, &w.v, &w.y, &w.s, &w.z, &w.t})
    v->resize(static_cast<std::size_t>(n));
  const FloatRows M{outer, inner, w.values.data()};
  const long blocks = row_blocks(n);
  w.part.resize(static_cast<std::size_t>(2 * blocks));
  double* part = w.part.data();
  // Each thread takes a contiguous run of blocks holding about the same number of coefficients
  // (the fluid's rows are two to three times the boundary's).
  const int T = split_row_blocks(outer, n, threads, w.first_block);
  double *inv_diag = w.inv_diag.data(), *r = w.r.data(), *r0 = w.r0.data(), *p = w.p.data(),
         *v = w.v.data(), *y = w.y.data(), *s = w.s.data(), *z = w.z.data(), *t_ = w.t.data(),
         *xs = x.data();
  const double* bs = b.data();
  auto sum_parts = [&](int which) { return sum_block_parts(w.part, which); };
  const double eps2 =
      std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
  const double tol2 = tolerance * tolerance * bnorm * bnorm;
  double rho = 1, alpha = 1, omega = 1, r_r = 0, r0_r0 = 0, r0_r = 0, alpha_new = 0, omega_new = 0;
  int iteration = 0;
  bool finite = true, restart = false, build_coarse = false, two_level = false;
  const CoarseRows rows{outer, inner, w.values.data(), n, std::min(separate, n)};
  // Within the region each thread works on its own blocks; a value computed from the partial
  // sums is computed once (single) and read by all after that construct's barrier.
#pragma omp parallel num_threads(T)
  {
#ifdef _OPENMP
    const int tid = omp_get_thread_num();
#else
    const int tid = 0;
#endif
    const long b_lo = w.first_block[tid], b_hi = w.first_block[tid + 1];
    auto each_block = [&](auto&& body) {
      for (long blk = b_lo; blk < b_hi; ++blk)
        body(blk, blk * kRowBlock, std::min(n, (blk + 1) * kRowBlock));
    };
    // Round the coefficients and take the diagonal (1 where a row has none, or a zero one);
    // then r = r0 = b - A x.
    each_block([&](long blk, long lo, long hi) {
      for (long i = lo; i < hi; ++i) {
        double d = 0;
        bool seen = false;  // the row's first diagonal entry, as Eigen's preconditioner takes it
        for (int k = outer[i]; k < outer[i + 1]; ++k) {
          w.values[static_cast<std::size_t>(k)] = static_cast<float>(av[k]);
          if (!seen && inner[k] == i) {
            d = static_cast<double>(w.values[static_cast<std::size_t>(k)]);
            seen = true;
          }
        }
        inv_diag[i] = d != 0 ? 1.0 / d : 1.0;
      }
      double rr = 0;
      for (long i = lo; i < hi; ++i) {
        r[i] = r0[i] = bs[i] - M.row_times(i, xs);
        p[i] = v[i] = 0;
        rr += r[i] * r[i];
      }
      part[2 * blk] = rr;
    });
#pragma omp barrier
#pragma omp single
    {
      r_r = r0_r0 = r0_r = sum_parts(0);
      restart = std::abs(r0_r) < eps2 * r0_r0;
      // No coarse space for a warm start that already meets the tolerance.
      build_coarse = coarse && r_r > tol2;
      if (coarse) coarse->factorised = false;
      if (build_coarse) {
        build_aggregates(rows, *coarse);
        coarse->ap_start.assign(static_cast<std::size_t>(n) + 1, 0);
        coarse->smoothed_residual.resize(static_cast<std::size_t>(n));
        if (coarse->thread_cols.size() < static_cast<std::size_t>(T)) {
          coarse->thread_cols.resize(static_cast<std::size_t>(T));
          coarse->thread_values.resize(static_cast<std::size_t>(T));
        }
      }
    }
    if (build_coarse) {
      // A P on every thread, each its own rows into its own buffers (moved to its stack, as
      // assemble_rows does, so that the threads share no cache line), then joined in order.
      std::vector<int> my_cols;
      std::vector<double> my_values;
      my_cols.swap(coarse->thread_cols[tid]);
      my_values.swap(coarse->thread_values[tid]);
      my_cols.clear();
      my_values.clear();
      CoarseRowMarks marks(coarse->count);
      // The thread's rows are its blocks', which hold about the same number of coefficients.
      const long lo = b_lo * kRowBlock, hi = std::min(n, b_hi * kRowBlock);
      for (long i = lo; i < hi; ++i)
        coarse->ap_start[i + 1] = append_coarse_row(rows, *coarse, i, marks, my_cols, my_values);
#pragma omp barrier
#pragma omp single
      {
        for (long i = 0; i < n; ++i) coarse->ap_start[i + 1] += coarse->ap_start[i];
        coarse->ap_col.resize(static_cast<std::size_t>(coarse->ap_start[n]));
        coarse->ap_value.resize(static_cast<std::size_t>(coarse->ap_start[n]));
      }
      std::copy(my_cols.begin(), my_cols.end(), coarse->ap_col.begin() + coarse->ap_start[lo]);
      std::transform(my_values.begin(), my_values.end(),
                     coarse->ap_value.begin() + coarse->ap_start[lo],
                     [](double v) { return static_cast<float>(v); });
      my_cols.swap(coarse->thread_cols[tid]);
      my_values.swap(coarse->thread_values[tid]);
#pragma omp barrier
#pragma omp single
      {
        factorise_coarse(*coarse, inv_diag);
        two_level = coarse->factorised;
      }
    }
    // dst = B src, the two-grid cycle (coarse_space.h). Every thread calls it after a barrier
    // that follows the writes of src and of dst = D^-1 src (the first smoothing step, taken in
    // the loop that writes src); dst is complete after the barrier after it.
    auto precondition = [&](const double* src, double* dst) {
      double* r1 = coarse->smoothed_residual.data();
      each_block([&](long, long lo, long hi) {
        for (long i = lo; i < hi; ++i) r1[i] = src[i] - M.row_times(i, dst);
      });
#pragma omp barrier
      {
        const auto [tt, lo, hi] = thread_share(coarse->count);
        (void)tt;
        restrict_to_coarse(*coarse, inv_diag, r1, lo, hi);
      }
#pragma omp barrier
#pragma omp single
      coarse->correction = coarse->lu.solve(coarse->restricted);
      each_block(
          [&](long, long lo, long hi) { correct_and_smooth(*coarse, inv_diag, r1, dst, lo, hi); });
    };
    while (r_r > tol2 && iteration < max_iterations && finite) {
      if (restart) {
        // r0 has become orthogonal to r: start again from the true residual (as Eigen does).
        each_block([&](long blk, long lo, long hi) {
          double rr = 0;
          for (long i = lo; i < hi; ++i) {
            r[i] = r0[i] = bs[i] - M.row_times(i, xs);
            rr += r[i] * r[i];
          }
          part[2 * blk] = rr;
        });
#pragma omp barrier
#pragma omp single
        r_r = r0_r0 = r0_r = sum_parts(0);
      }
      const double beta = (r0_r / rho) * (alpha / omega);
      // p = r + beta (p - omega v); y = D^-1 p.
      each_block([&](long, long lo, long hi) {
        for (long i = lo; i < hi; ++i) {
          p[i] = r[i] + beta * (p[i] - omega * v[i]);
          y[i] = inv_diag[i] * p[i];
        }
      });
#pragma omp barrier
      if (two_level) {
        precondition(p, y);
#pragma omp barrier
      }
      // v = A y, with r0 . v.
      each_block([&](long blk, long lo, long hi) {
        double r0v = 0;
        for (long i = lo; i < hi; ++i) {
          v[i] = M.row_times(i, y);
          r0v += r0[i] * v[i];
        }
        part[2 * blk] = r0v;
      });
#pragma omp barrier
#pragma omp single
      alpha_new = r0_r / sum_parts(0);
      // s = r - alpha v; z = D^-1 s.
      each_block([&](long, long lo, long hi) {
        for (long i = lo; i < hi; ++i) {
          s[i] = r[i] - alpha_new * v[i];
          z[i] = inv_diag[i] * s[i];
        }
      });
#pragma omp barrier
      if (two_level) {
        precondition(s, z);
#pragma omp barrier
      }
      // t = A z, with t . t and t . s.
      each_block([&](long blk, long lo, long hi) {
        double tt = 0, ts = 0;
        for (long i = lo; i < hi; ++i) {
          t_[i] = M.row_times(i, z);
          tt += t_[i] * t_[i];
          ts += t_[i] * s[i];
        }
        part[2 * blk] = tt;
        part[2 * blk + 1] = ts;
      });
#pragma omp barrier
#pragma omp single
      {
        const double t_t = sum_parts(0);
        omega_new = t_t > 0 ? sum_parts(1) / t_t : 0.0;
      }
      // x += alpha y + omega z; r = s - omega t, with r . r and r0 . r.
      each_block([&](long blk, long lo, long hi) {
        double rr = 0, r0r = 0;
        for (long i = lo; i < hi; ++i) {
          xs[i] += alpha_new * y[i] + omega_new * z[i];
          r[i] = s[i] - omega_new * t_[i];
          rr += r[i] * r[i];
          r0r += r0[i] * r[i];
        }
        part[2 * blk] = rr;
        part[2 * blk + 1] = r0r;
      });
#pragma omp barrier
#pragma omp single
      {
        rho = r0_r;
        alpha = alpha_new;
        omega = omega_new;
        r_r = sum_parts(0);
        r0_r = sum_parts(1);
        restart = std::abs(r0_r) < eps2 * r0_r0;
        finite = std::isfinite(r_r) && std::isfinite(r0_r);
        ++iteration;
      }
    }
    // The true residual of the rounded system.
    each_block([&](long blk, long lo, long hi) {
      double rr = 0;
      for (long i = lo; i < hi; ++i) {
        const double e = M.row_times(i, xs) - bs[i];
        rr += e * e;
      }
      part[2 * blk] = rr;
    });
  }
  out.iterations = iteration;
  out.residual = std::sqrt(sum_parts(0)) / bnorm;
  out.converged = x.allFinite() && out.residual <= 10 * tolerance;
  return out;
}

}  // namespace shelter
