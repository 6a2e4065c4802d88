// Included once per SIMD target by core/pair_loop_simd.cpp (Highway's foreach_target), so the
// guard toggles with HWY_TARGET_TOGGLE there and acts as a plain include guard elsewhere.
#if defined(SHELTER_CORE_PAIR_MATH_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SHELTER_CORE_PAIR_MATH_H_
#undef SHELTER_CORE_PAIR_MATH_H_
#else
#define SHELTER_CORE_PAIR_MATH_H_
#endif
/// The single-precision WCSPH loop, written once over a "lane" type: a plain float (portable
/// build) or a full SIMD vector of floats (pair_loop_simd.cpp, one copy per instruction set); the
/// pair terms it evaluates for each hit are those of core/pair_formulas.h, shared with the
/// double-precision loop. Included only by the pair_loop_*.cpp files; everything here has
/// internal linkage or lives in the SIMD target's namespace, so each build keeps its own copy
/// compiled for its own instruction set. A fluid particle's candidates are scanned one row of
/// cells at a time (distances only, the hits compacted into a small index buffer), then the hits
/// are evaluated a full lane at a time. Each particle's sums are its own (a gather loop), in a
/// fixed order, so 1 and N threads give identical results.
#include <cmath>
#include <cstdint>

#include "core/pair_formulas.h"
#include "core/pair_kernel.h"

namespace shelter {
#ifdef HWY_NAMESPACE
namespace HWY_NAMESPACE {  // one copy per target, compiled for its instruction set
#else
namespace {
#endif

/// Room for the hits of one particle before they are evaluated (and the buffer reused).
constexpr int kHitCapacity = 2048;
/// Candidates scanned in one call (so that a scan always fits the buffer).
constexpr std::uint32_t kScanChunk = 1024;

/// The rows a search visits, each a run of cells contiguous in x [c0, c1) with the periodic
/// shift of its particles: at most (2 reach + 1)^2 rows, or (2 reach + 1)^3 single cells when
/// x is periodic. Structure of arrays, with room for a full lane of writes past the last row.
struct RowList {
  static constexpr int kMax = 7 * 7 * 7 + 16;  // reach <= 3
  alignas(64) int c0[kMax];
  alignas(64) int c1[kMax];
  float sx[kMax], sy[kMax];
  int n = 0;
  bool shifted = false;  ///< some row has a periodic shift
};

inline float max_f(float a, float b) {
  return a > b ? a : b;
}
inline float min_f(float a, float b) {
  return a < b ? a : b;
}

/// Distance from coordinate v to cell c of an axis of n cells of size s (c unwrapped on a
/// periodic axis). The edge cells of a bounded axis reach to infinity: they hold what lies
/// beyond the grid.
inline float slab_distance(float v, int c, int n, float s, bool periodic) {
  float lo = static_cast<float>(c) * s;
  float hi = lo + s;
  lo = c <= 0 && !periodic ? -3.0e38f : lo;
  hi = c >= n - 1 && !periodic ? 3.0e38f : hi;
  return max_f(max_f(lo - v, v - hi), 0.f);
}

/// The rows of cells that can hold a neighbour of the point (x, y, z) in cell `cell`, once for
/// all kinds of neighbour. Rows whose y-z distance exceeds the radius are dropped and each row
/// is trimmed in x to the chord of the search sphere, so the scan sees about half the
/// candidates of the full (2 reach + 1)^3 block; the margin keeps the trimming conservative
/// under float rounding. Branch-free in the common case: the row is written, then kept or not.
inline void search_rows_scalar(const PairConstants& c, const int* cell, float x, float y, float z,
                               RowList& out) {
  out.shifted = c.periodic_x || c.periodic_y;
  const int k = c.reach, cx = cell[0], cy = cell[1], cz = cell[2];
  const float r2 = c.radius * c.radius * 1.0001f, margin = 1e-4f * c.cell_x,
              inv_cell_x = 1.f / c.cell_x;
  const float last_x = static_cast<float>(c.nx - 1);
  int n = 0;
  for (int dz = -k; dz <= k; ++dz) {
    const int zc = cz + dz;
    if (zc < 0 || zc >= c.nz) continue;
    const float dzd = slab_distance(z, zc, c.nz, c.cell_z, false);
    const float dz2 = dzd * dzd;
    for (int dy = -k; dy <= k; ++dy) {
      const int yu = cy + dy;
      int yc = yu;
      float sy = 0.f;
      if (yu < 0 || yu >= c.ny) {
        if (!c.periodic_y) continue;
        sy = yu < 0 ? -c.period_y : c.period_y;
        yc = yu < 0 ? yu + c.ny : yu - c.ny;
      }
      const float dyd = slab_distance(y, yu, c.ny, c.cell_y, c.periodic_y);
      const float d2 = dz2 + dyd * dyd;
      const int row = c.nx * (yc + c.ny * zc);
      if (!c.periodic_x) {
        const float ext = std::sqrt(max_f(r2 - d2, 0.f)) + margin;
        int x0 = static_cast<int>(min_f(max_f((x - ext) * inv_cell_x, 0.f), last_x));
        int x1 = static_cast<int>(min_f(max_f((x + ext) * inv_cell_x, 0.f), last_x));
        x0 = x0 > cx - k ? x0 : cx - k;
        x1 = x1 < cx + k ? x1 : cx + k;
        out.c0[n] = row + x0;
        out.c1[n] = row + x1 + 1;
        out.sx[n] = 0.f;
        out.sy[n] = sy;
        n += (d2 < r2) & (x0 <= x1) ? 1 : 0;
      } else {
        for (int dx = -k; dx <= k; ++dx) {
          const int xu = cx + dx;
          const float dxd = slab_distance(x, xu, c.nx, c.cell_x, true);
          const int xc = xu < 0 ? xu + c.nx : (xu >= c.nx ? xu - c.nx : xu);
          const float sx = xu < 0 ? -c.period_x : (xu >= c.nx ? c.period_x : 0.f);
          out.c0[n] = row + xc;
          out.c1[n] = row + xc + 1;
          out.sx[n] = sx;
          out.sy[n] = sy;
          n += d2 + dxd * dxd < r2 ? 1 : 0;
        }
      }
    }
  }
  out.n = n;
}

/// The rows around a point: the lane's own search where it has one for this grid, else the
/// scalar one.
template <class L>
inline void search_rows(const PairConstants& c, const int* cell, float x, float y, float z,
                        RowList& out) {
  if (!L::search_rows(c, cell, x, y, z, out)) search_rows_scalar(c, cell, x, y, z, out);
}

/// The hits of one particle against one kind of neighbour, collected row by row and handed to
/// eval(idx, count, shift_x, shift_y) whenever the buffer fills or the periodic shift changes.
template <class L, class Eval>
inline void collect_hits(const RowList& rows, const std::uint32_t* start, const float* x,
                         const float* y, const float* z, float xi, float yi, float zi, float r2max,
                         std::uint32_t self, std::uint32_t* buf, Eval&& eval) {
  int count = 0;
  float bsx = 0.f, bsy = 0.f;
  // The lanes past the last hit read a real particle (the first hit) and are masked out.
  auto flush = [&] {
    for (int q = 0; q < L::kWidth; ++q) buf[count + q] = buf[0];
    eval(buf, count, bsx, bsy);
    count = 0;
  };
  for (int r = 0; r < rows.n; ++r) {
    std::uint32_t b = start[rows.c0[r]];
    const std::uint32_t e = start[rows.c1[r]];
    if (b == e) continue;
    if (rows.shifted && (rows.sx[r] != bsx || rows.sy[r] != bsy)) {
      if (count) flush();
      bsx = rows.sx[r];
      bsy = rows.sy[r];
    }
    while (b < e) {
      const std::uint32_t len = e - b < kScanChunk ? e - b : kScanChunk;
      if (count + static_cast<int>(len) + L::kWidth > kHitCapacity) flush();
      count += L::scan(x, y, z, b, b + len, xi - bsx, yi - bsy, zi, r2max, self, buf + count);
      b += len;
    }
  }
  if (count) flush();
}

/// body(i, buf) for every particle i < n on `threads` OpenMP threads, each thread with its own
/// hit buffer `buf`, the particles handed out dynamically in blocks of 64.
template <class Body>
inline void for_each_particle(long n, int threads, Body&& body) {
#pragma omp parallel num_threads(threads)
  {
    alignas(64) std::uint32_t buf[kHitCapacity + 16];
#pragma omp for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i) body(i, buf);
  }
}

/// The whole pass over the fluid with the optional terms chosen at compile time.
template <class L, bool kRenorm, bool kDiff, bool kArt, bool kLam, bool kNoSlip, bool kBody>
void pair_pass(const PairLoopArgs& a) {
  const PairConstants& pc = a.c;
  const FluidPairView& f = a.fluid;
  const LaneConstants<L> c(pc);
  for_each_particle(f.n, a.threads, [&](long i, std::uint32_t* buf) {
    const float xi = f.x[i], yi = f.y[i], zi = f.z[i];
    const float* qi = f.packed + kPackedFields * i;
    const float pi = qi[kPp];
    Self<L> me(c.zero);
    me.z = L::set(zi);
    me.vx = L::set(qi[kPvx]);
    me.vy = L::set(qi[kPvy]);
    me.vz = L::set(qi[kPvz]);
    me.p = L::set(pi);
    // A boundary cannot pull on the water: tension in the fluid does not draw it into a wall.
    me.p_wall = L::set(pi > 0.f ? pi : 0.f);
    me.rel = L::set(qi[kPrel]);
    me.inv_rho = L::set(1.f / (pc.rho0 + qi[kPrel]));
    if constexpr (kRenorm) {
      me.gx = L::set(f.grad_x[i]);
      me.gy = L::set(f.grad_y[i]);
      me.gz = L::set(f.grad_z[i]);
    }
    RowList rows;
    search_rows<L>(pc, f.cell + 3 * i, xi, yi, zi, rows);
    Sums<L> sf(c.zero), sw(c.zero), sb(c.zero);
    auto shifted = [&](float sx, float sy) {
      me.x = L::set(xi - sx);
      me.y = L::set(yi - sy);
    };
    collect_hits<L>(rows, f.start, f.x, f.y, f.z, xi, yi, zi, c.r2max,
                    static_cast<std::uint32_t>(i), buf,
                    [&](const std::uint32_t* idx, int cnt, float sx, float sy) {
                      shifted(sx, sy);
                      fluid_hits<L, kDiff, kArt, kLam, kRenorm>(f, idx, cnt, me, c, sf);
                    });
    const BoundaryPairView& w = a.wall;
    if (w.start)
      collect_hits<L>(rows, w.start, w.x, w.y, w.z, xi, yi, zi, c.r2max, 0xFFFFFFFFu, buf,
                      [&](const std::uint32_t* idx, int cnt, float sx, float sy) {
                        shifted(sx, sy);
                        boundary_hits<L, kNoSlip, kArt, kLam, false>(w, idx, cnt, me, c, sw);
                      });
    if constexpr (kBody) {  // the hull: free slip, moving
      const BoundaryPairView& b = a.body;
      collect_hits<L>(rows, b.start, b.x, b.y, b.z, xi, yi, zi, c.r2max, 0xFFFFFFFFu, buf,
                      [&](const std::uint32_t* idx, int cnt, float sx, float sy) {
                        shifted(sx, sy);
                        boundary_hits<L, false, kArt, kLam, true>(b, idx, cnt, me, c, sb);
                      });
    }
    const double m = pc.mass, mw = w.mass;
    double ax = m * L::sum(sf.ax) + mw * L::sum(sw.ax), ay = m * L::sum(sf.ay) + mw * L::sum(sw.ay),
           az = m * L::sum(sf.az) + mw * L::sum(sw.az);
    double dr = m * L::sum(sf.drho) + mw * L::sum(sw.drho);
    if constexpr (kLam) {
      const double mv = m * pc.visc4;
      ax += mv * L::sum(sf.vx);
      ay += mv * L::sum(sf.vy);
      az += mv * L::sum(sf.vz);
    }
    if constexpr (kNoSlip && kLam) {
      const double mv = mw * pc.visc4;
      ax += mv * L::sum(sw.vx);
      ay += mv * L::sum(sw.vy);
      az += mv * L::sum(sw.vz);
    }
    if constexpr (kDiff) dr += static_cast<double>(pc.diff_coef) * m * L::sum(sf.diff);
    if constexpr (kBody) {
      const double mb = a.body.mass;
      const double bx = mb * L::sum(sb.ax), by = mb * L::sum(sb.ay), bz = mb * L::sum(sb.az);
      ax += bx;
      ay += by;
      az += bz;
      dr += mb * L::sum(sb.drho);
      if (a.hull_acc) {  // the reaction is the hull's load (fluid_body_force)
        a.hull_acc[3 * i] = bx;
        a.hull_acc[3 * i + 1] = by;
        a.hull_acc[3 * i + 2] = bz;
      }
    }
    a.acc[3 * i] = ax + pc.gx;
    a.acc[3 * i + 1] = ay + pc.gy;
    a.acc[3 * i + 2] = az + pc.gz;
    a.drho[i] = dr;
  });
}

/// Adami et al. (2012) Eq. 27 for every boundary particle: kernel-weighted sums of the fluid
/// pressure, of rho_f r_wf (the hydrostatic correction, with g - a_w for a moving boundary)
/// and, with no slip, of the fluid velocity (Eq. 22).
template <class L, bool kGhost, bool kMoving>
void adami_pass_impl(const AdamiArgs& a) {
  using F = typename L::F;
  const PairConstants& pc = a.c;
  const FluidPairView& f = a.fluid;
  const LaneConstants<L> c(pc);
  const F alpha = L::set(pc.alpha), two = L::set(2.f), half = L::set(0.5f),
          inv_h = L::set(pc.inv_h), rho0 = L::set(pc.rho0);
  for_each_particle(a.n, a.threads, [&](long i, std::uint32_t* buf) {
    const float xi = a.x[i], yi = a.y[i], zi = a.z[i];
    F sw = c.zero, sp = c.zero, srx = c.zero, sry = c.zero, srz = c.zero, svx = c.zero,
      svy = c.zero, svz = c.zero;
    const int* ci = a.cell + 3 * i;
    if (!a.near[ci[0] + pc.nx * (ci[1] + pc.ny * ci[2])]) {  // dry: no fluid within reach
      a.p[i] = 0.0;
      if constexpr (kGhost)
        a.ghost_velocity[3 * i] = a.ghost_velocity[3 * i + 1] = a.ghost_velocity[3 * i + 2] = 0.0;
      return;
    }
    const F z = L::set(zi);
    RowList rows;
    search_rows<L>(pc, a.cell + 3 * i, xi, yi, zi, rows);
    collect_hits<L>(rows, f.start, f.x, f.y, f.z, xi, yi, zi, c.r2max, 0xFFFFFFFFu, buf,
                    [&](const std::uint32_t* idx, int n, float sx, float sy) {
                      const F x = L::set(xi - sx), y = L::set(yi - sy);
                      for (int k = 0; k < n; k += L::kWidth) {
                        const auto m = L::tail(n - k);
                        F fj[kPackedFields];
                        L::load_packed(f.packed, idx + k, fj);
                        const F rx = x - fj[kPx], ry = y - fj[kPy], rz = z - fj[kPz];
                        const F q = L::sqrt(rx * rx + ry * ry + rz * rz) * inv_h;
                        const F t = c.one - half * q;
                        const F t2 = t * t;
                        const F w = L::zero_unless(m, alpha * t2 * t2 * (two * q + c.one));
                        sw = sw + w;
                        sp = sp + w * fj[kPp];
                        const F wr = w * (rho0 + fj[kPrel]);
                        srx = srx + wr * rx;
                        sry = sry + wr * ry;
                        srz = srz + wr * rz;
                        if constexpr (kGhost) {
                          svx = svx + w * fj[kPvx];
                          svy = svy + w * fj[kPvy];
                          svz = svz + w * fj[kPvz];
                        }
                      }
                    });
    const double sum_w = L::sum(sw);
    double gx = pc.gx, gy = pc.gy, gz = pc.gz;
    if constexpr (kMoving) {  // a moving boundary feels g - a_w
      gx -= a.accel[3 * i];
      gy -= a.accel[3 * i + 1];
      gz -= a.accel[3 * i + 2];
    }
    double p = 0;
    if (sum_w > 0)
      p = (L::sum(sp) + gx * L::sum(srx) + gy * L::sum(sry) + gz * L::sum(srz)) / sum_w;
    // A wall does not pull on the fluid: negative extrapolated pressure is clipped.
    a.p[i] = p > 0 ? p : 0.0;
    if constexpr (kGhost) {
      const double s = sum_w > 0 ? -1.0 / sum_w : 0.0;
      a.ghost_velocity[3 * i] = s * L::sum(svx);
      a.ghost_velocity[3 * i + 1] = s * L::sum(svy);
      a.ghost_velocity[3 * i + 2] = s * L::sum(svz);
    }
  });
}

/// Entry of one build: the boundary pass for the outputs `a` asks for.
template <class L>
void run_adami_pass(const AdamiArgs& a) {
  const bool ghost = a.ghost_velocity != nullptr, moving = a.accel != nullptr;
  if (ghost && moving)
    adami_pass_impl<L, true, true>(a);
  else if (ghost)
    adami_pass_impl<L, true, false>(a);
  else if (moving)
    adami_pass_impl<L, false, true>(a);
  else
    adami_pass_impl<L, false, false>(a);
}

/// Runs the pass compiled for the given flags, one flag at a time.
template <class L, bool kRenorm, bool... kFlags>
void dispatch_pass(const PairLoopArgs& a, const bool* flags) {
  if constexpr (sizeof...(kFlags) == 5) {
    (void)flags;
    pair_pass<L, kRenorm, kFlags...>(a);
  } else {
    if (flags[0])
      dispatch_pass<L, kRenorm, kFlags..., true>(a, flags + 1);
    else
      dispatch_pass<L, kRenorm, kFlags..., false>(a, flags + 1);
  }
}

/// Entry of one build: the pass for the flags of `a` (the renormalised form only with diffusion).
template <class L>
void run_pair_loop(const PairLoopArgs& a) {
  const bool flags[5] = {a.flags.diffusion, a.flags.artificial, a.flags.laminar, a.flags.no_slip,
                         a.flags.body};
  if (a.flags.diffusion && a.flags.renormalised)
    dispatch_pass<L, true, true>(a, flags + 1);
  else
    dispatch_pass<L, false>(a, flags);
}

/// Antuono et al. (2010) Eq. 6: <grad rho>_a = L_a sum_b (rho_b - rho_a) grad_a W_ab V_b, with
/// L_a = [sum_b (x_b - x_a) (x) grad_a W_ab V_b]^-1 over the fluid neighbours, exact for a linear
/// field however truncated the support. Where L_a is near singular (det below 0.01 of the full
/// support's 1: a splash, a corner of the free surface; a face's is 1/8, an edge's about 1/32) the
/// hydrostatic gradient -rho0 g / c0^2 stands in, so the diffusion there is that of Fourtakas et
/// al. (2019).
template <class L>
void density_gradient_impl(const DensityGradientArgs& a) {
  using F = typename L::F;
  const PairConstants& pc = a.c;
  const FluidPairView& f = a.fluid;
  const LaneConstants<L> c(pc);
  for_each_particle(f.n, a.threads, [&](long i, std::uint32_t* buf) {
    const float xi = f.x[i], yi = f.y[i], zi = f.z[i];
    const F rel = L::set(f.packed[kPackedFields * i + kPrel]), z = L::set(zi);
    F mxx = c.zero, mxy = c.zero, mxz = c.zero, myy = c.zero, myz = c.zero, mzz = c.zero,
      bx = c.zero, by = c.zero, bz = c.zero;
    RowList rows;
    search_rows<L>(pc, f.cell + 3 * i, xi, yi, zi, rows);
    collect_hits<L>(rows, f.start, f.x, f.y, f.z, xi, yi, zi, c.r2max,
                    static_cast<std::uint32_t>(i), buf,
                    [&](const std::uint32_t* idx, int cnt, float sx, float sy) {
                      const F x = L::set(xi - sx), y = L::set(yi - sy);
                      for (int k = 0; k < cnt; k += L::kWidth) {
                        const auto m = L::tail(cnt - k);
                        F q[kPackedFields];
                        L::load_packed(f.packed, idx + k, q);
                        const F rx = x - q[kPx], ry = y - q[kPy], rz = z - q[kPz];
                        const F r2 = rx * rx + ry * ry + rz * rz;
                        // w = F(r) V_b / m (the uniform mass cancels in L_a times the sum)
                        const F w = kernel_f(c, r2, m) * L::rcp(c.rho0 + q[kPrel]);
                        const F wx = w * rx, wy = w * ry, wz = w * rz;
                        mxx = mxx - wx * rx;
                        mxy = mxy - wx * ry;
                        mxz = mxz - wx * rz;
                        myy = myy - wy * ry;
                        myz = myz - wy * rz;
                        mzz = mzz - wz * rz;
                        const F d = q[kPrel] - rel;
                        bx = bx + d * wx;
                        by = by + d * wy;
                        bz = bz + d * wz;
                      }
                    });
    const double m = pc.mass;
    const double axx = m * L::sum(mxx), axy = m * L::sum(mxy), axz = m * L::sum(mxz),
                 ayy = m * L::sum(myy), ayz = m * L::sum(myz), azz = m * L::sum(mzz);
    const double cxx = ayy * azz - ayz * ayz, cxy = axz * ayz - axy * azz,
                 cxz = axy * ayz - axz * ayy;
    const double det = axx * cxx + axy * cxy + axz * cxz;
    if (!(det > 0.01)) {
      a.gx[i] = 0.f;
      a.gy[i] = 0.f;
      a.gz[i] = -pc.hydro;
      return;
    }
    const double cyy = axx * azz - axz * axz, cyz = axy * axz - axx * ayz,
                 czz = axx * ayy - axy * axy;
    const double b0 = m * L::sum(bx), b1 = m * L::sum(by), b2 = m * L::sum(bz);
    const double inv = 1.0 / det;
    a.gx[i] = static_cast<float>(inv * (cxx * b0 + cxy * b1 + cxz * b2));
    a.gy[i] = static_cast<float>(inv * (cxy * b0 + cyy * b1 + cyz * b2));
    a.gz[i] = static_cast<float>(inv * (cxz * b0 + cyz * b1 + czz * b2));
  });
}

}  // namespace
}  // namespace shelter

#endif  // SHELTER_CORE_PAIR_MATH_H_
