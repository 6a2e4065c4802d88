#include "effects/wcsph/pressure_wcsph.h"

#include <algorithm>
#include <cmath>

#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> PressureWcsph::access() const {
  using namespace field;
  // PreForce: p from rho, and 1/rho (double) or the float copy (single) in the sorted order.
  StageAccess pre{kStagePreForce, {kFluidRho, kFluidGrid}, {kFluidP}, {}};
  StageAccess force{kStageForce, {kFluidGrid, kWallPos}, {kFluidAcc, kFluidDrho}, {}};
  if (single_) {
    pre.reads.insert(pre.reads.end(), {kFluidPos, kFluidVel});
    pre.writes.push_back(kFluidF32);
    force.reads.insert(force.reads.end(), {kFluidF32, kWallF32});
    if (terms_.body) force.reads.insert(force.reads.end(), {kBodyPos, kBodyF32});
  } else {
    force.reads.insert(force.reads.end(),
                       {kFluidPos, kFluidVel, kFluidRho, kFluidP, kWallP, kWallRho});
    if (terms_.no_slip && (terms_.alpha > 0 || terms_.nu > 0)) force.reads.push_back(kWallVel);
    if (terms_.body)
      force.reads.insert(force.reads.end(), {kBodyPos, kBodyMotion, kBodyP, kBodyRho});
  }
  return {pre, force};
}

namespace {

/// Constants of one force pass.
struct LoopConstants {
  double h, radius, inv_h, grad_factor, eta2, alpha_ch2, visc4;
};

/// F(r) of the Wendland kernel inside the support: grad_a W = F r_ab.
inline double kernel_f(const LoopConstants& c, double r2) {
  const double t = 1.0 - 0.5 * std::sqrt(r2) * c.inv_h;
  return c.grad_factor * t * t * t;
}

/// Pressure (and, with no slip, viscous) terms of one fluid particle against one set of
/// boundary particles (walls or the hull, Adami et al. 2012): adds to acc and drho.
template <bool kNoSlip, bool kArtificial, bool kLaminar, bool kMoving>
inline void boundary_terms(const WallParticles& w, const CellGrid& grid, const std::vector<double>& inv_rho_w,
                           const LoopConstants& c, const Eigen::Vector3d& xi, const Eigen::Vector3d& vi,
                           double rhoi, double pi, double inv_rhoi, Eigen::Vector3d& acc, double& drho) {
  // A boundary cannot pull on the water: tension in the fluid does not draw it into a wall.
  const double pi_wall = std::max(pi, 0.0);
  Eigen::Vector3d acc_w = Eigen::Vector3d::Zero(), visc_w = Eigen::Vector3d::Zero();
  double drho_w = 0;
  grid.for_each_near(xi, c.radius, w.pos, [&](std::uint32_t j, const Eigen::Vector3d& r, double r2) {
    const double fr = kernel_f(c, r2);
    if constexpr (kMoving)
      drho_w += fr * (vi - w.motion[j]).dot(r);
    else
      drho_w += fr * vi.dot(r);
    double s = (pi_wall + w.p[j]) * inv_rhoi * inv_rho_w[j];
    if constexpr (kNoSlip && (kArtificial || kLaminar)) {
      const Eigen::Vector3d vij = vi - w.vel[j];
      const double vr = vij.dot(r);
      const double inv_r2eta = 1.0 / (r2 + c.eta2), inv_sum_rho = 1.0 / (rhoi + w.rho[j]);
      if constexpr (kArtificial)
        if (vr < 0) s -= c.alpha_ch2 * vr * inv_r2eta * inv_sum_rho;
      if constexpr (kLaminar) visc_w += (fr * r2 * inv_r2eta * inv_sum_rho) * vij;
    }
    acc_w -= (fr * s) * r;
  });
  acc += w.mass * acc_w;
  if constexpr (kNoSlip && kLaminar) acc += (w.mass * c.visc4) * visc_w;
  drho += w.mass * drho_w;
}

/// The fluid pair loop with the optional terms chosen at compile time. Particle masses are
/// uniform, so sums are taken without them and scaled once per particle.
template <bool kDiffusion, bool kArtificial, bool kLaminar, bool kNoSlip, bool kBody>
void pair_loop(SimState& st, const PairTerms& terms, const std::vector<double>& inv_rho,
               const std::vector<double>& inv_rho_wall, const std::vector<double>& inv_rho_body) {
  FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  LoopConstants c;
  c.h = k.h();
  c.radius = k.support();
  c.inv_h = 1.0 / c.h;
  c.grad_factor = k.gradient_over_r(0.0);  // F(r) = grad_factor (1 - q/2)^3
  c.eta2 = 0.01 * c.h * c.h;
  c.alpha_ch2 = 2.0 * terms.alpha * st.eos.c0() * c.h;  // 2: rho_ab = (rho_a + rho_b) / 2
  c.visc4 = 4.0 * terms.nu;
  const double c0 = st.eos.c0(), rho0 = st.eos.rho0();
  const double m = f.mass;
  const double diff_coef = 2.0 * terms.delta * c.h * c0;
  const double hydro = rho0 * (-st.g.z()) / (c0 * c0);  // d rho_H / dz, linearised
  const Eigen::Vector3d g = st.g;
  const long n = static_cast<long>(f.size());
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d xi = f.pos[i], vi = f.vel[i];
    const double rhoi = f.rho[i], pi = f.p[i], inv_rhoi = inv_rho[i];
    Eigen::Vector3d acc = Eigen::Vector3d::Zero(), visc = Eigen::Vector3d::Zero();
    double drho = 0, diff = 0;
    st.fluid_grid.for_each_near(xi, c.radius, f.pos, [&](std::uint32_t j, const Eigen::Vector3d& r,
                                                         double r2) {
      if (j == static_cast<std::uint32_t>(i)) return;
      const double fr = kernel_f(c, r2);  // grad_a W = fr * r
      const Eigen::Vector3d vij = vi - f.vel[j];
      const double vr = vij.dot(r);
      const double inv_rhoj = inv_rho[j];
      drho += fr * vr;
      double s = (pi + f.p[j]) * inv_rhoi * inv_rhoj;
      if constexpr (kArtificial || kLaminar || kDiffusion) {
        const double inv_r2eta = 1.0 / (r2 + c.eta2);
        if constexpr (kArtificial || kLaminar) {
          const double inv_sum_rho = 1.0 / (rhoi + f.rho[j]);
          // Monaghan (1992), Annu. Rev. Astron. Astrophys. 30, Eq. 4.1.
          if constexpr (kArtificial)
            if (vr < 0) s -= c.alpha_ch2 * vr * inv_r2eta * inv_sum_rho;
          // Lo & Shao (2002), Appl. Ocean Res. 24, Eq. 8 (Morris et al. 1997 form).
          if constexpr (kLaminar) visc += (fr * r2 * inv_r2eta * inv_sum_rho) * vij;
        }
        // Fourtakas et al. (2019), Comput. Fluids 190, Eq. 14: diffuse only the dynamic part
        // of the density; the hydrostatic difference rho0 g (z_b - z_a) / c0^2 is linearised.
        if constexpr (kDiffusion) diff += ((rhoi - f.rho[j]) + hydro * r.z()) * fr * r2 * inv_r2eta * inv_rhoj;
      }
      acc -= (fr * s) * r;
    });
    acc *= m;
    drho *= m;
    if constexpr (kLaminar) acc += (m * c.visc4) * visc;
    if constexpr (kDiffusion) drho += diff_coef * m * diff;
    boundary_terms<kNoSlip, kArtificial, kLaminar, false>(st.wall, st.wall_grid, inv_rho_wall, c, xi, vi, rhoi, pi,
                                                   inv_rhoi, acc, drho);
    if constexpr (kBody)  // the hull: free slip
      boundary_terms<false, kArtificial, kLaminar, true>(st.body, st.body_grid, inv_rho_body, c, xi, vi, rhoi, pi,
                                                   inv_rhoi, acc, drho);
    f.acc[i] = acc + g;
    f.drho[i] = drho;
  }
}

/// Picks the compiled variant for a set of runtime flags, one flag at a time.
template <bool... kFlags>
PressureWcsph::PairLoop pick(const bool* flags, int count) {
  if constexpr (sizeof...(kFlags) == 5) {
    (void)flags;
    (void)count;
    return &pair_loop<kFlags...>;
  } else {
    return flags[0] ? pick<kFlags..., true>(flags + 1, count - 1)
                    : pick<kFlags..., false>(flags + 1, count - 1);
  }
}

void inverse(const std::vector<double>& rho, std::vector<double>& out, int threads) {
  const long n = static_cast<long>(rho.size());
  out.resize(rho.size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long j = 0; j < n; ++j) out[j] = 1.0 / rho[j];
}

}  // namespace

PressureWcsph::PressureWcsph(const std::string& precision)
    : single_(precision == "single"), build_(best_float_build()) {}

void PressureWcsph::bind_pair_terms(const PairTerms& terms) {
  terms_ = terms;
  const bool flags[5] = {terms.delta > 0, terms.alpha > 0, terms.nu > 0, terms.no_slip, terms.body};
  loop_ = pick<>(flags, 5);
}

void PressureWcsph::run(Stage stage, SimState& st) {
  if (stage == kStagePreForce) {
    FluidParticles& f = st.fluid;
    const long n = static_cast<long>(f.size());
    if (single_) {
#pragma omp parallel for schedule(static) num_threads(st.threads)
      for (long i = 0; i < n; ++i) f.p[i] = st.eos.pressure(f.rho[i]);
      load_fluid_f32(st);
      return;
    }
    st.pair_loop = "double";
    inv_rho_.resize(f.size());
#pragma omp parallel for schedule(static) num_threads(st.threads)
    for (long i = 0; i < n; ++i) {
      f.p[i] = st.eos.pressure(f.rho[i]);
      inv_rho_[i] = 1.0 / f.rho[i];
    }
    return;
  }
  if (single_) return pair_loop_f32(st, terms_, build_);
  // Boundary densities were set in this step's PreForce stage (the Adami effects).
  inverse(st.wall.rho, inv_rho_wall_, st.threads);
  if (terms_.body) inverse(st.body.rho, inv_rho_body_, st.threads);
  if (!loop_) bind_pair_terms(terms_);
  loop_(st, terms_, inv_rho_, inv_rho_wall_, inv_rho_body_);
}

}  // namespace shelter
