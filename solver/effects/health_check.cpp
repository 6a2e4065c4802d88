#include "effects/health_check.h"

#include <cmath>
#include <sstream>

namespace shelter {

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
  if (!finite) return st.fail("non-finite fluid position");
  if (n > 0 && (lo < kRhoLow * rho0 || hi > kRhoHigh * rho0)) {
    std::ostringstream m;
    m << "fluid density left the weakly compressible band: rho/rho0 in [" << lo / rho0 << ", "
      << hi / rho0 << "] (allowed [" << kRhoLow << ", " << kRhoHigh << "]); reduce dt (cfl) or raise the sound speed";
    return st.fail(m.str());
  }
  const double e = energy(st, z0_);
  if (e > st.initial_energy * (1.0 + kEnergyGrowth) + 1e-12) {
    std::ostringstream m;
    m << "fluid energy grew from " << st.initial_energy << " J to " << e
      << " J with no source of work";
    st.fail(m.str());
  }
}

}  // namespace shelter
