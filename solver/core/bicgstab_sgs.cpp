#include "core/bicgstab_sgs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/row_blocks.h"
#ifdef _OPENMP
#include <omp.h>
#endif

namespace shelter {

namespace {

int team_thread() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

int team_size() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

}  // namespace

void slab_groups(const std::vector<double>& coordinate, int slabs, double min_width, int extra,
                 SweepGroups& out) {
  const long n = static_cast<long>(coordinate.size());
  const long rows = n - extra;
  if (extra < 0 || rows < 0) throw std::invalid_argument("slab_groups: extra exceeds the rows");
  out.group.assign(static_cast<std::size_t>(n), 0);
  out.colour.clear();
  if (rows == 0) {
    if (extra > 0) out.colour.push_back(0);
    return;
  }
  const auto [lo_it, hi_it] = std::minmax_element(coordinate.begin(), coordinate.begin() + rows);
  const double span = *hi_it - *lo_it;
  int k = std::max(1, slabs);
  if (min_width > 0) k = std::min<long>(k, std::max(1L, static_cast<long>(span / min_width)));
  if (k > 1 && k % 2) --k;  // an even count, so the first and the last slab differ in colour
  // The cuts at the quantiles of the coordinate, so that each slab holds about rows / k rows.
  std::vector<double> sorted(coordinate.begin(), coordinate.begin() + rows);
  std::vector<double> cut(static_cast<std::size_t>(k - 1));
  for (int c = 1; c < k; ++c) {
    auto at = sorted.begin() + rows * c / k;
    std::nth_element(sorted.begin(), at, sorted.end());
    cut[static_cast<std::size_t>(c - 1)] = *at;
  }
  std::sort(cut.begin(), cut.end());
  for (long i = 0; i < rows; ++i)
    out.group[static_cast<std::size_t>(i)] = static_cast<int>(
        std::upper_bound(cut.begin(), cut.end(), coordinate[static_cast<std::size_t>(i)]) -
        cut.begin());
  for (int g = 0; g < k; ++g) out.colour.push_back(k > 1 ? g % 2 : 0);
  if (extra > 0) {
    for (long i = rows; i < n; ++i) out.group[static_cast<std::size_t>(i)] = k;
    out.colour.push_back(k > 1 ? 2 : 1);
  }
}

LinearSolve solve_bicgstab_sgs(const SparseRowMatrix& A, const Eigen::VectorXd& b,
                               Eigen::VectorXd& x, double tolerance, int max_iterations,
                               int threads, const SweepGroups& groups, SgsWorkspace& w) {
  LinearSolve out;
  const long n = A.rows();
  if (n == 0) {
    out.converged = true;
    return out;
  }
  if (static_cast<long>(groups.group.size()) != n)
    throw std::invalid_argument("solve_bicgstab_sgs: the sweep groups do not cover the rows");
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
  const int G = static_cast<int>(groups.colour.size());
  const int* gr = groups.group.data();
  for (long i = 0; i < n; ++i)
    if (gr[i] < 0 || gr[i] >= G)
      throw std::invalid_argument("solve_bicgstab_sgs: a row's group has no colour");

  // The sweep's order: the groups by colour, each group's rows in increasing order. The solve
  // runs on rows and unknowns renumbered in that order (m = sweep_of[i]), so that each group's
  // rows, and the coefficients of each, lie one after the other.
  int colours = 0;
  for (int c : groups.colour) colours = std::max(colours, c + 1);
  if (colours >= 256) throw std::invalid_argument("solve_bicgstab_sgs: more than 255 colours");
  std::vector<int> by_colour(static_cast<std::size_t>(G));
  for (int g = 0; g < G; ++g) by_colour[static_cast<std::size_t>(g)] = g;
  std::stable_sort(by_colour.begin(), by_colour.end(),
                   [&](int a, int c) { return groups.colour[a] < groups.colour[c]; });
  w.colour_start.assign(static_cast<std::size_t>(colours) + 1, 0);
  for (int c : groups.colour) ++w.colour_start[static_cast<std::size_t>(c) + 1];
  for (int c = 0; c < colours; ++c) w.colour_start[c + 1] += w.colour_start[c];
  std::vector<int> slot(static_cast<std::size_t>(G));  // the position of group g in by_colour
  for (int k = 0; k < G; ++k) slot[static_cast<std::size_t>(by_colour[k])] = k;
  w.group_start.assign(static_cast<std::size_t>(G) + 1, 0);
  for (long i = 0; i < n; ++i) ++w.group_start[static_cast<std::size_t>(slot[gr[i]]) + 1];
  for (int k = 0; k < G; ++k) w.group_start[k + 1] += w.group_start[k];
  w.group_rows.resize(static_cast<std::size_t>(n));
  w.sweep_of.resize(static_cast<std::size_t>(n));
  w.key.resize(static_cast<std::size_t>(n));
  {
    std::vector<int> fill(w.group_start.begin(), w.group_start.end() - 1);
    for (long i = 0; i < n; ++i) {
      const int k = slot[gr[i]];
      const int m = fill[static_cast<std::size_t>(k)]++;
      w.group_rows[static_cast<std::size_t>(m)] = static_cast<int>(i);
      w.sweep_of[static_cast<std::size_t>(i)] = m;
      // The colour in the high byte: two unknowns are in one group when their keys are equal,
      // in one colour when their keys agree above the low 24 bits.
      w.key[static_cast<std::size_t>(m)] = groups.colour[gr[i]] << 24 | k;
    }
  }
  w.row_begin.resize(static_cast<std::size_t>(n) + 1);
  w.row_begin[0] = 0;
  for (long m = 0; m < n; ++m) {
    const int i = w.group_rows[static_cast<std::size_t>(m)];
    w.row_begin[m + 1] = w.row_begin[m] + (outer[i + 1] - outer[i]);
  }

  w.values.resize(static_cast<std::size_t>(A.nonZeros()));
  w.columns.resize(static_cast<std::size_t>(A.nonZeros()));
  for (std::vector<int>* v : {&w.lower_end, &w.coupled_end, &w.upper_end})
    v->resize(static_cast<std::size_t>(n));
  for (std::vector<double>* v : {&w.diag, &w.inv_diag, &w.r, &w.rh, &w.rh0, &w.p, &w.v, &w.s, &w.t,
                                 &w.y, &w.back, &w.fwd, &w.bh, &w.xp, &w.bp})
    v->resize(static_cast<std::size_t>(n));
  w.part.resize(static_cast<std::size_t>(2 * row_blocks(n)));
  double* part = w.part.data();
  const int* row_begin = w.row_begin.data();
  const int T = split_row_blocks(row_begin, n, threads, w.first_block);
  float* val = w.values.data();
  int* col = w.columns.data();
  int *lower_end = w.lower_end.data(), *coupled_end = w.coupled_end.data(),
      *upper_end = w.upper_end.data();
  double *diag = w.diag.data(), *inv_diag = w.inv_diag.data(), *r = w.r.data(), *rh = w.rh.data(),
         *rh0 = w.rh0.data(), *p = w.p.data(), *v = w.v.data(), *s = w.s.data(), *t_ = w.t.data(),
         *y = w.y.data(), *back = w.back.data(), *fwd = w.fwd.data(), *bh = w.bh.data(),
         *xs = w.xp.data(), *bs = w.bp.data();
  const int* group_start = w.group_start.data();
  const int* group_rows = w.group_rows.data();
  const int* sweep_of = w.sweep_of.data();
  const int* key = w.key.data();
  const int* colour_start = w.colour_start.data();
  auto sum_parts = [&](int which) { return sum_block_parts(w.part, which); };
  const double eps2 =
      std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
  const double tol2 = tolerance * tolerance * bnorm * bnorm;
  double hat_tol2 = 0;  // the preconditioned residual's stopping threshold, squared
  double rho = 1, alpha = 1, omega = 1, r_r = 0, r0_r0 = 0, r0_r = 0, true_r = 0;
  int iteration = 0, restarts = 0;
  bool finite = true, done = false;

#pragma omp parallel num_threads(T)
  {
    const int tid = team_thread(), nt = team_size();
    const long b_lo = w.first_block[tid], b_hi = w.first_block[tid + 1];
    auto each_block = [&](auto&& body) {
      for (long blk = b_lo; blk < b_hi; ++blk)
        body(blk, blk * kRowBlock, std::min(n, (blk + 1) * kRowBlock));
    };
    // This thread's groups of colour c, a contiguous share of them.
    auto each_group = [&](int c, auto&& body) {
      const int g0 = colour_start[c], m = colour_start[c + 1] - g0;
      for (int k = g0 + m * tid / nt; k < g0 + m * (tid + 1) / nt; ++k) body(k);
    };
    // Each row in the sweep's numbering, its coefficients rounded to single precision in three
    // parts: below the diagonal in the sweep's order, coupling two groups of one colour, above.
    each_block([&](long, long lo, long hi) {
      std::vector<int> place;  // each entry's column in the sweep's numbering and its part
      for (long m = lo; m < hi; ++m) {
        const int i = group_rows[m], km = key[m];
        const int b0 = outer[i], len = outer[i + 1] - b0;
        if (place.size() < static_cast<std::size_t>(len))
          place.resize(static_cast<std::size_t>(len));
        // Counted in registers: an array indexed by the part would chain each entry's count
        // through memory.
        int c0 = 0, c1 = 0, c2 = 0;
        double d = 0;
        for (int k = 0; k < len; ++k) {
          const int mj = sweep_of[inner[b0 + k]], kj = key[mj];
          const bool coupled = (kj >> 24) == (km >> 24) && kj != km;
          const bool below = !coupled && mj < m, above = !coupled && mj > m;
          c0 += below;
          c1 += coupled;
          c2 += above;
          if (mj == m) d += static_cast<double>(static_cast<float>(av[b0 + k]));
          // part in the top two bits: 0 below, 1 coupled, 2 above, 3 the diagonal; by
          // arithmetic, since below and above are a coin toss a branch would mispredict
          const int part = static_cast<int>(coupled) + 2 * static_cast<int>(above) +
                           3 * static_cast<int>(mj == m);
          place[static_cast<std::size_t>(k)] = mj | part << 30;
        }
        const int row0 = row_begin[m];
        lower_end[m] = row0 + c0;
        coupled_end[m] = row0 + c0 + c1;
        upper_end[m] = row0 + c0 + c1 + c2;
        // Without branches: the slot by arithmetic; a diagonal entry goes to the row's last slot,
        // after its three parts, which nothing reads (it exists only when the row has one).
        int at0 = row0, at1 = row0 + c0, at2 = row0 + c0 + c1, spare = row0 + c0 + c1 + c2;
        for (int k = 0; k < len; ++k) {
          const int pk = place[static_cast<std::size_t>(k)];
          const unsigned part = static_cast<unsigned>(pk) >> 30;
          const int at = at0 + static_cast<int>(part == 1) * (at1 - at0) +
                         static_cast<int>(part == 2) * (at2 - at0) +
                         static_cast<int>(part == 3) * (spare - at0);
          at0 += part == 0;
          at1 += part == 1;
          at2 += part == 2;
          col[at] = pk & 0x3fffffff;
          val[at] = static_cast<float>(av[b0 + k]);
        }
        diag[m] = d;
        inv_diag[m] = 1.0 / (d != 0 ? d : 1.0);
        bs[m] = b[i];
        xs[m] = x[i];
      }
    });
#pragma omp barrier
    auto pivot = [&](long m) { return diag[m] != 0 ? diag[m] : 1.0; };
    // sum over entries [k, e) of value * z[column], four partial sums so that a row is not one
    // chain of dependent additions (the sweep's rows wait on each other's results).
    auto partial = [&](int k, int e, const double* z) {
      double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
      for (; k + 4 <= e; k += 4) {
        s0 += static_cast<double>(val[k]) * z[col[k]];
        s1 += static_cast<double>(val[k + 1]) * z[col[k + 1]];
        s2 += static_cast<double>(val[k + 2]) * z[col[k + 2]];
        s3 += static_cast<double>(val[k + 3]) * z[col[k + 3]];
      }
      for (; k < e; ++k) s0 += static_cast<double>(val[k]) * z[col[k]];
      return (s0 + s1) + (s2 + s3);
    };
    // (A_f z)_m over every part.
    auto row_times = [&](long m, const double* z) {
      return diag[m] * z[m] + partial(row_begin[m], upper_end[m], z);
    };
    // back = (D + U)^-1 in: the groups of the last colour first, each row after those above it.
    auto sweep_back = [&](const double* in) {
      for (int c = colours - 1; c >= 0; --c) {
        each_group(c, [&](int g) {
          for (long m = group_start[g + 1] - 1; m >= group_start[g]; --m)
            back[m] = (in[m] - partial(coupled_end[m], upper_end[m], back)) * inv_diag[m];
        });
#pragma omp barrier
      }
    };
    // fwd = (D + L)^-1 (in + (D - 2 D) back + C back), C the couplings the sweep leaves out;
    // with with_back false, fwd = (D + L)^-1 in.
    auto sweep_forward = [&](const double* in, bool with_back) {
      for (int c = 0; c < colours; ++c) {
        each_group(c, [&](int g) {
          for (long m = group_start[g]; m < group_start[g + 1]; ++m) {
            double sum = in[m];
            if (with_back)
              sum += (diag[m] - 2.0 * pivot(m)) * back[m] +
                     partial(lower_end[m], coupled_end[m], back);
            fwd[m] = (sum - partial(row_begin[m], lower_end[m], fwd)) * inv_diag[m];
          }
        });
#pragma omp barrier
      }
    };
    // The preconditioned operator's product: D (back + fwd) after both sweeps of `in`
    // (Eisenstat's trick: (D + L)^-1 D A (D + U)^-1 in without a product by A).
    auto apply = [&](const double* in) {
      sweep_back(in);
      sweep_forward(in, true);
    };
    // r = b - A_f x, rh = D (D + L)^-1 r, rh0 = rh, and the search vectors zeroed.
    auto restart_from_x = [&]() {
      each_block([&](long, long lo, long hi) {
        for (long i = lo; i < hi; ++i) r[i] = bs[i] - row_times(i, xs);
      });
#pragma omp barrier
      sweep_forward(r, false);
      each_block([&](long blk, long lo, long hi) {
        double rr = 0;
        for (long i = lo; i < hi; ++i) {
          rh[i] = rh0[i] = pivot(i) * fwd[i];
          p[i] = v[i] = y[i] = 0;
          rr += rh[i] * rh[i];
        }
        part[2 * blk] = rr;
      });
#pragma omp barrier
#pragma omp single
      {
        r_r = r0_r0 = r0_r = sum_parts(0);
        rho = alpha = omega = 1;
        finite = std::isfinite(r_r);
      }
    };
    // The threshold on the preconditioned residual: tolerance |D (D + L)^-1 b|.
    sweep_forward(bs, false);
    each_block([&](long blk, long lo, long hi) {
      double bb = 0;
      for (long i = lo; i < hi; ++i) {
        bh[i] = pivot(i) * fwd[i];
        bb += bh[i] * bh[i];
      }
      part[2 * blk] = bb;
    });
#pragma omp barrier
#pragma omp single
    hat_tol2 = tolerance * tolerance * sum_parts(0);
    while (!done) {
      restart_from_x();
      while (r_r > hat_tol2 && iteration < max_iterations && finite &&
             std::abs(r0_r) >= eps2 * r0_r0) {
        const double beta = (r0_r / rho) * (alpha / omega);
        each_block([&](long, long lo, long hi) {
          for (long i = lo; i < hi; ++i) p[i] = rh[i] + beta * (p[i] - omega * v[i]);
        });
#pragma omp barrier
        apply(p);
        each_block([&](long blk, long lo, long hi) {
          double r0v = 0;
          for (long i = lo; i < hi; ++i) {
            v[i] = pivot(i) * (back[i] + fwd[i]);
            r0v += rh0[i] * v[i];
          }
          part[2 * blk] = r0v;
        });
#pragma omp barrier
        const double alpha_new = r0_r / sum_parts(0);
        each_block([&](long, long lo, long hi) {
          for (long i = lo; i < hi; ++i) s[i] = rh[i] - alpha_new * v[i];
        });
#pragma omp barrier
        apply(s);
        each_block([&](long blk, long lo, long hi) {
          double tt = 0, ts = 0;
          for (long i = lo; i < hi; ++i) {
            t_[i] = pivot(i) * (back[i] + fwd[i]);
            tt += t_[i] * t_[i];
            ts += t_[i] * s[i];
          }
          part[2 * blk] = tt;
          part[2 * blk + 1] = ts;
        });
#pragma omp barrier
        const double t_t = sum_parts(0);
        const double omega_new = t_t > 0 ? sum_parts(1) / t_t : 0.0;
#pragma omp barrier
        each_block([&](long blk, long lo, long hi) {
          double rr = 0, r0r = 0;
          for (long i = lo; i < hi; ++i) {
            y[i] += alpha_new * p[i] + omega_new * s[i];
            rh[i] = s[i] - omega_new * t_[i];
            rr += rh[i] * rh[i];
            r0r += rh0[i] * rh[i];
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
          finite = std::isfinite(r_r) && std::isfinite(r0_r);
          ++iteration;
        }
      }
      // x += (D + U)^-1 y, then the true residual of the rounded system.
      sweep_back(y);
      each_block([&](long, long lo, long hi) {
        for (long i = lo; i < hi; ++i) xs[i] += back[i];
      });
#pragma omp barrier
      each_block([&](long blk, long lo, long hi) {
        double rr = 0;
        for (long i = lo; i < hi; ++i) {
          const double e = bs[i] - row_times(i, xs);
          rr += e * e;
        }
        part[2 * blk] = rr;
      });
#pragma omp barrier
#pragma omp single
      {
        true_r = sum_parts(0);
        const bool ok = true_r <= tol2;
        // A restart that gains nothing ends the solve (unconverged) rather than looping.
        done = ok || !finite || !std::isfinite(true_r) || iteration >= max_iterations ||
               ++restarts > 50;
        // Not met on the true residual: tighten the preconditioned threshold by the miss.
        if (!done && r_r <= hat_tol2) hat_tol2 *= std::max(1e-4, 0.8 * tol2 / true_r);
      }
    }
  }
  for (long i = 0; i < n; ++i) x[i] = xs[sweep_of[i]];
  out.iterations = iteration;
  out.residual = std::sqrt(true_r) / bnorm;
  out.converged = x.allFinite() && out.residual <= tolerance;
  return out;
}

}  // namespace shelter
