#include "effects/isph/time_integration_isph.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "effects/fluid/fluid_maxima.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> TimeIntegrationIsph::access() const {
  using namespace field;
  // Advance: dt from the last maxima, the drift; Correct: the kick with this pass's acc.
  return {{kStageAdvance, {kFluidPos, kFluidVel, kFluidAcc, kClock}, {kFluidPos, kDt}, {kUnstable}},
          {kStageCorrect, {kFluidAcc, kDt}, {}, {kFluidVel, kUnstable}}};
}

TimeIntegrationIsph::TimeIntegrationIsph(const Scene& s)
    : cfl_(s.resolution.cfl),
      nu_(s.fluid.viscosity),
      t_end_(s.time.end),
      fixed_dt_(s.resolution.fixed_dt),
      wrap_(s) {}

double TimeIntegrationIsph::stable_dt(double h, double vmax, double amax, double g, double cfl, double nu) {
  double dt = vmax > 0 ? cfl * h / vmax : std::numeric_limits<double>::infinity();
  // Water at rest has a = 0 and v = 0, yet any particle can start to fall at g: the
  // acceleration limit takes at least g (no sound speed bounds the step here).
  amax = std::max(amax, g);
  if (amax > 0) dt = std::min(dt, cfl * std::sqrt(h / amax));
  if (nu > 0) dt = std::min(dt, 0.125 * h * h / nu);
  return std::isfinite(dt) ? dt : cfl * h;  // nothing moves and nothing accelerates: any step
}

void TimeIntegrationIsph::run(Stage stage, SimState& st) {
  FluidParticles& f = st.fluid;
  const long n = static_cast<long>(f.size());
  if (stage == kStageCorrect) {
    const double dt = st.dt;
#pragma omp parallel for schedule(static) num_threads(st.threads)
    for (long i = 0; i < n; ++i) f.vel[i] += dt * f.acc[i];
    update_fluid_maxima(st);
    return;
  }
  if (first_) {
    update_fluid_maxima(st);
    first_ = false;
  }
  const double dt_wanted =
      fixed_dt_ ? *fixed_dt_ : stable_dt(st.kernel.h(), st.vmax, st.amax, st.g.norm(), cfl_, nu_);
  // The source of the Poisson equation is div v* / dt: a sliver of a last step would amplify
  // the velocity's residual divergence, so the remaining time is split into equal steps.
  const double left = std::max(t_end_ - st.t, 1e-12);
  st.dt = left <= dt_wanted ? left : left / std::ceil(left / dt_wanted);
  if (left > dt_wanted && left < 2 * dt_wanted) st.dt = 0.5 * left;
  const double dt = st.dt;
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    f.pos[i] += dt * f.vel[i];
    wrap_.apply(f.pos[i]);
  }
}

}  // namespace shelter
