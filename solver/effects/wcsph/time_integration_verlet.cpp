#include "effects/wcsph/time_integration_verlet.h"

#include "effects/fluid/fluid_maxima.h"

#include <algorithm>
#include <cmath>

#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> TimeIntegrationVerlet::access() const {
  using namespace field;
  // Advance: kick-drift from the last force pass (acc, drho become the previous ones), dt.
  // Correct: the half-kick with this pass's acc and drho.
  return {{kStageAdvance,
           {kFluidPos, kFluidVel, kFluidRho, kFluidAcc, kFluidDrho, kClock},
           {kFluidPos, kFluidVel, kFluidRho, kFluidAcc, kFluidDrho, kDt},
           {kUnstable}},
          {kStageCorrect, {kFluidAcc, kFluidDrho, kDt}, {}, {kFluidVel, kFluidRho, kUnstable}}};
}

TimeIntegrationVerlet::TimeIntegrationVerlet(const Scene& s)
    : cfl_(s.resolution.cfl),
      nu_(s.fluid.viscosity),
      t_end_(s.time.end),
      fixed_dt_(s.resolution.fixed_dt),
      wrap_(s) {}

double TimeIntegrationVerlet::stable_dt(double h, double c0, double vmax, double amax, double cfl,
                                        double nu) {
  double dt = cfl * h / (c0 + vmax);
  if (amax > 0) dt = std::min(dt, cfl * std::sqrt(h / amax));
  if (nu > 0) dt = std::min(dt, 0.125 * h * h / nu);
  return dt;
}

void TimeIntegrationVerlet::run(Stage stage, SimState& st) {
  if (stage == kStageAdvance) advance(st);
  if (stage == kStageCorrect) correct(st);
}

void TimeIntegrationVerlet::advance(SimState& st) {
  FluidParticles& f = st.fluid;
  if (first_) {
    maxima(st);
    first_ = false;
  }
  const double dt_wanted =
      fixed_dt_ ? *fixed_dt_ : stable_dt(st.kernel.h(), st.eos.c0(), st.vmax, st.amax, cfl_, nu_);
  st.dt = std::min(dt_wanted, std::max(t_end_ - st.t, 1e-12));
  const double dt = st.dt;
  const long n = static_cast<long>(f.size());
  f.acc_prev.swap(f.acc);
  f.drho_prev.swap(f.drho);
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    f.pos[i] += dt * (f.vel[i] + 0.5 * dt * f.acc_prev[i]);
    f.vel[i] += dt * f.acc_prev[i];  // predicted v(n+1), corrected after the force pass
    f.rho[i] += dt * f.drho_prev[i];
    wrap_.apply(f.pos[i]);
  }
}

void TimeIntegrationVerlet::correct(SimState& st) const {
  FluidParticles& f = st.fluid;
  const double half = 0.5 * st.dt;
  const long n = static_cast<long>(f.size());
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    f.vel[i] += half * (f.acc[i] - f.acc_prev[i]);
    f.rho[i] += half * (f.drho[i] - f.drho_prev[i]);
  }
  maxima(st);
}

void TimeIntegrationVerlet::maxima(SimState& st) const { update_fluid_maxima(st); }

}  // namespace shelter
