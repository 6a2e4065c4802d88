#include "effects/fluid/fluid_maxima.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace shelter {

void update_fluid_maxima(SimState& st) {
  const FluidParticles& f = st.fluid;
  const long n = static_cast<long>(f.size());
  double v2max = 0, a2max = 0;
  bool finite = true;
#pragma omp parallel for schedule(static) num_threads(st.threads) \
    reduction(max : v2max, a2max) reduction(&& : finite)
  for (long i = 0; i < n; ++i) {
    const double v2 = f.vel[i].squaredNorm(), a2 = f.acc[i].squaredNorm();
    finite = finite && std::isfinite(v2) && std::isfinite(a2) && std::isfinite(f.rho[i]);
    v2max = std::max(v2max, v2);
    a2max = std::max(a2max, a2);
  }
  if (!finite) {
    // Name the first particle and field that went wrong (a serial pass, on failure only).
    for (long i = 0; i < n; ++i) {
      const char* field = !std::isfinite(f.vel[i].squaredNorm())   ? "velocity"
                          : !std::isfinite(f.acc[i].squaredNorm()) ? "acceleration"
                          : !std::isfinite(f.rho[i])               ? "density"
                                                                   : nullptr;
      if (field)
        return st.fail(std::string("non-finite fluid ") + field + " at " +
                       describe_fluid_particle(f, static_cast<std::size_t>(i)));
    }
    return st.fail("non-finite fluid velocity, acceleration or density");
  }
  st.vmax = std::sqrt(v2max);
  st.amax = std::sqrt(a2max);
}

}  // namespace shelter
