#include "effects/checks/health_check.h"

#include <cmath>
#include <sstream>

#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> HealthCheck::access() const {
  using namespace field;
  // init: the energy of the fluid that exists once the hull's volume is cleared.
  return {{kStageInit, {kFluidPos, kFluidVel, kFluidOrder}, {}, {}},
          {kStagePostStep, {kFluidPos, kFluidVel, kFluidRho}, {}, {kUnstable}}};
}

double HealthCheck::energy(const SimState& st, double z0) {
  const auto& f = st.fluid;
  const long n = static_cast<long>(f.size());
  const double g = -st.g.z();
  double e = 0;
#pragma omp parallel for schedule(static) num_threads(st.threads) reduction(+ : e)
  for (long i = 0; i < n; ++i) e += 0.5 * f.vel[i].squaredNorm() + g * (f.pos[i].z() - z0);
  return e * f.mass;
}

void HealthCheck::run(Stage, SimState& st) {
  const auto& f = st.fluid;
  const long n = static_cast<long>(f.size());
  if (n == 0) return;  // nothing fluid to check (a shelter or mooring in air checks itself)
  const double rho0 = st.eos.rho0();
  double lo = 1e300, hi = -1e300;
  bool finite = true;
#pragma omp parallel for schedule(static) num_threads(st.threads) reduction(min : lo) \
    reduction(max : hi) reduction(&& : finite)
  for (long i = 0; i < n; ++i) {
    lo = std::min(lo, f.rho[i]);
    hi = std::max(hi, f.rho[i]);
    finite = finite && std::isfinite(f.pos[i].squaredNorm());
  }
  // On failure only, a serial pass names the particle and field (the first bad one).
  if (!finite) {
    for (long i = 0; i < n; ++i)
      if (!std::isfinite(f.pos[i].squaredNorm()))
        return st.fail("non-finite fluid position of fluid particle " + std::to_string(i) + " of " +
                       std::to_string(n));
  }
  if (lo < kRhoLow * rho0 || hi > kRhoHigh * rho0) {
    const bool low = lo < kRhoLow * rho0;
    long worst = 0;
    for (long i = 0; i < n; ++i)
      if (f.rho[i] == (low ? lo : hi)) {
        worst = i;
        break;
      }
    std::ostringstream m;
    m << "fluid density left the weakly compressible band: rho/rho0 = " << f.rho[worst] / rho0
      << " at " << describe_fluid_particle(f, static_cast<std::size_t>(worst)) << " (all in ["
      << lo / rho0 << ", " << hi / rho0 << "], allowed [" << kRhoLow << ", " << kRhoHigh
      << "]); reduce dt (cfl) or raise the sound speed";
    return st.fail(m.str());
  }
  const double e = energy(st, z0_);
  if (e > st.initial_energy * (1.0 + kEnergyGrowth) + 1e-12) {
    std::ostringstream m;
    long fastest = 0;  // where the energy went: the particle with the largest velocity
    for (long i = 1; i < n; ++i)
      if (f.vel[i].squaredNorm() > f.vel[fastest].squaredNorm()) fastest = i;
    m << "fluid energy grew from " << st.initial_energy << " J to " << e
      << " J with no source of work; the largest velocity, " << f.vel[fastest].norm()
      << " m/s, at " << describe_fluid_particle(f, static_cast<std::size_t>(fastest));
    st.fail(m.str());
  }
}

}  // namespace shelter
