// Included once per SIMD target by core/pair_loop_simd.cpp (Highway's foreach_target), so the
// guard toggles with HWY_TARGET_TOGGLE there and acts as a plain include guard elsewhere.
#if defined(SHELTER_CORE_PAIR_FORMULAS_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SHELTER_CORE_PAIR_FORMULAS_H_
#undef SHELTER_CORE_PAIR_FORMULAS_H_
#else
#define SHELTER_CORE_PAIR_FORMULAS_H_
#endif
/// The WCSPH pair terms, written once over a "lane" type L (F a value, M the lanes in use, I
/// neighbour indices, and set, tail, index, gather, load_packed, sqrt, rcp, less, select,
/// zero_unless): a SIMD vector of floats or one float in the builds of the single-precision loop
/// (core/pair_math.h, core/pair_loop_simd.cpp), one double in the double-precision loop of
/// PressureWcsph. Per pair, with r = x_a - x_b, v = v_a - v_b and grad_a W = F(r) r: continuity
/// F v.r and momentum -F (p_a + p_b) / (rho_a rho_b) r (Monaghan 2005, Rep. Prog. Phys. 68, Eqs.
/// 2.13 and 4.1), artificial viscosity (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, Eq.
/// 4.1), laminar viscosity (Lo & Shao 2002, Appl. Ocean Res. 24, Eq. 8), density diffusion of
/// the dynamic density (Fourtakas et al. 2019, Comput. Fluids 190, Eq. 14) or with the
/// renormalised gradient correction (Antuono et al. 2010, Comput. Phys. Commun. 181, Eq. 5),
/// and the boundary particles of Adami et al. (2012, J. Comput. Phys. 231). Sums leave out the
/// uniform masses. Everything here has internal linkage, so each build keeps its own copy for its
/// instruction set.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/pair_kernel.h"

namespace shelter {
#ifdef HWY_NAMESPACE
namespace HWY_NAMESPACE {  // one copy per target, compiled for its instruction set
#else
namespace {
#endif

/// A lane of one value of type T: the portable single-precision build (float) and the
/// double-precision loop (double) evaluate the pair terms one pair at a time through it.
template <class T>
struct LaneOne {
  static constexpr int kWidth = 1;
  using F = T;
  using M = bool;
  using I = std::uint32_t;
  static F set(T a) { return a; }
  static M tail(int) { return true; }
  static I index(const std::uint32_t* p, M) { return *p; }
  static F gather(const T* base, I j, M) { return base[j]; }
  /// The packed fields of neighbour idx[0].
  static void load_packed(const T* packed, const std::uint32_t* idx, F* out) {
    const T* q = packed + kPackedFields * static_cast<std::size_t>(*idx);
    for (int f = 0; f < kPackedFields; ++f) out[f] = q[f];
  }
  static F sqrt(F a) { return std::sqrt(a); }
  static F rcp(F a) { return T(1) / a; }
  static M less(F a, F b) { return a < b; }
  static F select(M m, F a, F b) { return m ? a : b; }
  static F zero_unless(M, F a) { return a; }
};

/// Constants broadcast into lanes once per pass.
template <class L>
struct LaneConstants {
  using F = typename L::F;
  F zero, one, half, half_inv_h, grad_factor, eta2, alpha_ch2, rho0, two_rho0, hydro;
  float r2max;
  explicit LaneConstants(const PairConstants& c)
      : zero(L::set(0.f)),
        one(L::set(1.f)),
        half(L::set(0.5f)),
        half_inv_h(L::set(0.5f * c.inv_h)),
        grad_factor(L::set(c.grad_factor)),
        eta2(L::set(c.eta2)),
        alpha_ch2(L::set(c.alpha_ch2)),
        rho0(L::set(c.rho0)),
        two_rho0(L::set(2.f * c.rho0)),
        hydro(L::set(c.hydro)),
        r2max(c.radius * c.radius) {}
  /// The same constants for a double-precision pass: smoothing length h, F(0), the artificial
  /// viscosity alpha, c0, rho0 and g.
  LaneConstants(double h, double grad_factor, double alpha, double c0, double rho0, double g)
      : zero(L::set(0.0)),
        one(L::set(1.0)),
        half(L::set(0.5)),
        half_inv_h(L::set(0.5 * (1.0 / h))),
        grad_factor(L::set(grad_factor)),
        eta2(L::set(0.01 * h * h)),
        alpha_ch2(L::set(2.0 * alpha * c0 * h)),  // 2: rho_ab = (rho_a + rho_b) / 2
        rho0(L::set(rho0)),
        two_rho0(L::set(2.0 * rho0)),
        hydro(L::set(rho0 * g / (c0 * c0))),
        r2max(static_cast<float>(4.0 * h * h)) {}
};

/// The particle whose sums are being taken, broadcast into lanes.
template <class L>
struct Self {
  using F = typename L::F;
  F x, y, z, vx, vy, vz, p, p_wall, rel, inv_rho;
  F gx, gy, gz;  ///< renormalised density gradient (used by the renormalised diffusion only)
  /// Every field `zero`. (A constructor of its own, not the implicit one, so that a SIMD
  /// target's copy is compiled for that target: GCC gives implicit members no target.)
  explicit Self(F zero)
      : x(zero), y(zero), z(zero), vx(zero), vy(zero), vz(zero), p(zero), p_wall(zero),
        rel(zero), inv_rho(zero), gx(zero), gy(zero), gz(zero) {}
};

/// Running sums of one particle against one kind of neighbour.
template <class L>
struct Sums {
  using F = typename L::F;
  F ax, ay, az, drho, vx, vy, vz, diff;
  explicit Sums(F zero)
      : ax(zero), ay(zero), az(zero), drho(zero), vx(zero), vy(zero), vz(zero), diff(zero) {}
};

/// Kernel gradient factor F(r) (grad_a W = F r_ab) of Wendland C2, zero outside the lanes in use.
template <class L>
inline typename L::F kernel_f(const LaneConstants<L>& c, typename L::F r2, typename L::M m) {
  const typename L::F t = c.one - c.half_inv_h * L::sqrt(r2);
  return L::zero_unless(m, c.grad_factor * t * t * t);
}

/// Fluid neighbours: pressure, continuity, and the optional viscosity and diffusion terms.
/// `f.packed` holds each neighbour's kPackedFields values (positions relative to the one `me`
/// was set from, density as rho - rho0), read a lane at a time by L::load_packed.
/// With kRenorm the diffusion subtracts the mean of the two particles' renormalised density
/// gradients along r (f.grad_*, me.g*) instead of the hydrostatic gradient.
template <class L, bool kDiff, bool kArt, bool kLam, bool kRenorm = false, class FluidView>
inline void fluid_hits(const FluidView& f, const std::uint32_t* idx, int n, const Self<L>& me,
                       const LaneConstants<L>& c, Sums<L>& s) {
  using F = typename L::F;
  for (int k = 0; k < n; k += L::kWidth) {
    const auto m = L::tail(n - k);
    F q[kPackedFields];  // the neighbours' packed fields, one lane each
    L::load_packed(f.packed, idx + k, q);
    const F rx = me.x - q[kPx], ry = me.y - q[kPy], rz = me.z - q[kPz];
    const F r2 = rx * rx + ry * ry + rz * rz;
    const F fr = kernel_f(c, r2, m);
    const F vx = me.vx - q[kPvx], vy = me.vy - q[kPvy], vz = me.vz - q[kPvz];
    const F vr = vx * rx + vy * ry + vz * rz;
    const F relj = q[kPrel];
    const F inv_rhoj = L::rcp(c.rho0 + relj);  // cheaper than a gather of 1/rho
    s.drho = s.drho + fr * vr;
    F sc = (me.p + q[kPp]) * me.inv_rho * inv_rhoj;
    if constexpr (kArt || kLam || kDiff) {
      const F inv_r2eta = L::rcp(r2 + c.eta2);
      if constexpr (kArt || kLam) {
        const F inv_sum_rho = L::rcp(c.two_rho0 + me.rel + relj);
        if constexpr (kArt)
          sc = sc -
               L::select(L::less(vr, c.zero), c.alpha_ch2 * vr * inv_r2eta * inv_sum_rho, c.zero);
        if constexpr (kLam) {
          const F w = fr * r2 * inv_r2eta * inv_sum_rho;
          s.vx = s.vx + w * vx;
          s.vy = s.vy + w * vy;
          s.vz = s.vz + w * vz;
        }
      }
      if constexpr (kDiff && kRenorm) {
        // Antuono et al. (2010) Eq. 5: psi = (rho_a - rho_b) - (<grad rho>_a + <grad rho>_b) . r /
        // 2
        const auto j = L::index(idx + k, m);
        const F gx = me.gx + L::gather(f.grad_x, j, m), gy = me.gy + L::gather(f.grad_y, j, m),
                gz = me.gz + L::gather(f.grad_z, j, m);
        const F lin = c.half * (gx * rx + gy * ry + gz * rz);
        s.diff = s.diff + ((me.rel - relj) - lin) * fr * r2 * inv_r2eta * inv_rhoj;
      } else if constexpr (kDiff) {
        s.diff = s.diff + ((me.rel - relj) + c.hydro * rz) * fr * r2 * inv_r2eta * inv_rhoj;
      }
    }
    const F fs = fr * sc;
    s.ax = s.ax - fs * rx;
    s.ay = s.ay - fs * ry;
    s.az = s.az - fs * rz;
  }
}

/// Boundary neighbours (Adami et al. 2012): pressure, continuity against the boundary's own
/// velocity, and with no slip the viscous terms against the ghost velocity. `w` holds the
/// boundary's fields as arrays (BoundaryPairView's), read a lane at a time by L::gather.
template <class L, bool kNoSlip, bool kArt, bool kLam, bool kMoving, class BoundaryView>
inline void boundary_hits(const BoundaryView& w, const std::uint32_t* idx, int n, const Self<L>& me,
                          const LaneConstants<L>& c, Sums<L>& s) {
  using F = typename L::F;
  for (int k = 0; k < n; k += L::kWidth) {
    const auto m = L::tail(n - k);
    const auto j = L::index(idx + k, m);
    const F rx = me.x - L::gather(w.x, j, m), ry = me.y - L::gather(w.y, j, m),
            rz = me.z - L::gather(w.z, j, m);
    const F r2 = rx * rx + ry * ry + rz * rz;
    const F fr = kernel_f(c, r2, m);
    if constexpr (kMoving) {
      const F dvx = me.vx - L::gather(w.mx, j, m), dvy = me.vy - L::gather(w.my, j, m),
              dvz = me.vz - L::gather(w.mz, j, m);
      s.drho = s.drho + fr * (dvx * rx + dvy * ry + dvz * rz);
    } else {
      s.drho = s.drho + fr * (me.vx * rx + me.vy * ry + me.vz * rz);
    }
    F sc = (me.p_wall + L::gather(w.p, j, m)) * me.inv_rho * L::gather(w.inv_rho, j, m);
    if constexpr (kNoSlip && (kArt || kLam)) {
      const F vx = me.vx - L::gather(w.vx, j, m), vy = me.vy - L::gather(w.vy, j, m),
              vz = me.vz - L::gather(w.vz, j, m);
      const F vr = vx * rx + vy * ry + vz * rz;
      const F inv_r2eta = L::rcp(r2 + c.eta2);
      const F inv_sum_rho = L::rcp(c.two_rho0 + me.rel + L::gather(w.rel, j, m));
      if constexpr (kArt)
        sc =
            sc - L::select(L::less(vr, c.zero), c.alpha_ch2 * vr * inv_r2eta * inv_sum_rho, c.zero);
      if constexpr (kLam) {
        const F wv = fr * r2 * inv_r2eta * inv_sum_rho;
        s.vx = s.vx + wv * vx;
        s.vy = s.vy + wv * vy;
        s.vz = s.vz + wv * vz;
      }
    }
    const F fs = fr * sc;
    s.ax = s.ax - fs * rx;
    s.ay = s.ay - fs * ry;
    s.az = s.az - fs * rz;
  }
}

}  // namespace
}  // namespace shelter

#endif  // SHELTER_CORE_PAIR_FORMULAS_H_
