// Equation of state round trip and the time-step selection.
#include <gtest/gtest.h>

#include <cmath>

#include "core/eos_tait.h"
#include "effects/wcsph/time_integration_verlet.h"

namespace shelter {
namespace {

TEST(EosTait, RoundTripAndReference) {
  const EosTait eos(1000.0, 15.0);
  EXPECT_DOUBLE_EQ(eos.b(), 15.0 * 15.0 * 1000.0 / 7.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  for (double p : {-500.0, 0.0, 10.0, 1000.0, 2.0e4})
    EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-8 * (1 + std::abs(p)));
  for (double rho : {990.0, 1000.0, 1013.0}) EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-9);
  // Small compression: dp/drho = c0^2.
  const double e = 1e-4;
  EXPECT_NEAR((eos.pressure(1000.0 + e) - eos.pressure(1000.0 - e)) / (2 * e), 225.0, 1e-3);
}

TEST(TimeStep, TakesTheMostRestrictiveLimit) {
  const double h = 0.01, c0 = 20.0;
  // Sound-speed limit only.
  EXPECT_DOUBLE_EQ(TimeIntegrationVerlet::stable_dt(h, c0, 0.0, 0.0, 0.2, 0.0), 0.2 * h / c0);
  // Speed adds to the signal speed.
  EXPECT_DOUBLE_EQ(TimeIntegrationVerlet::stable_dt(h, c0, 5.0, 0.0, 0.2, 0.0), 0.2 * h / 25.0);
  // A large acceleration dominates.
  EXPECT_DOUBLE_EQ(TimeIntegrationVerlet::stable_dt(h, c0, 0.0, 1.0e6, 0.2, 0.0),
                   0.2 * std::sqrt(h / 1.0e6));
  // A large viscosity dominates.
  EXPECT_DOUBLE_EQ(TimeIntegrationVerlet::stable_dt(h, c0, 0.0, 0.0, 0.2, 1.0), 0.125 * h * h);
}

}  // namespace
}  // namespace shelter
