// The mooring line system's bookkeeping (runs under the sanitizers): rest state, contacts between
// lines and against the hull and floor, and the loads routed to hull and anchors.
#include "core/line_system.h"

#include <gtest/gtest.h>

#include "scene/hull_geometry.h"

namespace shelter {
namespace {

std::vector<Eigen::Vector3d> straight(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n) {
  std::vector<Eigen::Vector3d> c;
  for (int k = 0; k < n; ++k) c.push_back(a + (b - a) * (static_cast<double>(k) / (n - 1)));
  return c;
}

TEST(LineSystem, ALineAtItsRestLengthCarriesNothing) {
  LineSystem s(LineProperties{});
  s.add_line(straight({0, 0, 0.1}, {0.2, 0, 0.1}, 11), 0.2, ElementRole::Anchor,
             ElementRole::Fairlead);
  HullFrame hull;
  hull.origin = Eigen::Vector3d(0.2, 0, 0.1);
  hull.cog = hull.origin;
  s.attach(hull, {Eigen::Vector3d::Zero()});
  const LineLoads loads = s.step(1e-6, Eigen::Vector3d::Zero(), hull);
  EXPECT_NEAR(s.fairlead_tension(0), 0.0, 1e-9);  // round-off of the element spacing only
  EXPECT_NEAR(loads.hull_force.norm(), 0.0, 1e-9);
  EXPECT_NEAR(loads.anchor_force.norm(), 0.0, 1e-9);
  EXPECT_EQ(s.broken_lines(), 0);
  EXPECT_TRUE(s.failure().empty());
}

TEST(LineSystem, AStretchedLinePullsTheHullAndTheAnchorEqually) {
  LineProperties p;
  p.line_stiffness = 100;
  LineSystem s(p);
  s.add_line(straight({0, 0, 0.1}, {0.22, 0, 0.1}, 11), 0.2, ElementRole::Anchor,
             ElementRole::Fairlead);
  HullFrame hull;
  hull.origin = Eigen::Vector3d(0.22, 0, 0.1);
  hull.cog = Eigen::Vector3d(0.32, 0, 0.1);  // the fairlead 0.1 m ahead of the centre of gravity
  s.attach(hull, {Eigen::Vector3d::Zero()});
  const LineLoads loads = s.step(1e-7, Eigen::Vector3d::Zero(), hull);
  EXPECT_NEAR(s.fairlead_tension(0), 100 * 0.02, 1e-9);  // k_line x stretch
  EXPECT_NEAR(loads.hull_force.x(), -2.0, 1e-9);         // pulled back towards the anchor
  EXPECT_NEAR(loads.anchor_force.x(), 2.0, 1e-9);        // the anchor pulled forward
  EXPECT_NEAR(loads.hull_torque.norm(), 0.0, 1e-12);     // in line with the centre of gravity
}

TEST(LineSystem, CrossingLinesPushEachOtherApartExchangingMomentum) {
  LineSystem s(LineProperties{});
  // Two free 5-element lines crossing at their middles, 4 mm apart (overlap 1 mm).
  s.add_line(straight({-0.02, 0, 0}, {0.02, 0, 0}, 5), 0.04, ElementRole::Free, ElementRole::Free);
  s.add_line(straight({0, -0.02, 0.004}, {0, 0.02, 0.004}, 5), 0.04, ElementRole::Free,
             ElementRole::Free);
  const double dt = 0.2 / s.max_frequency();
  s.step(dt, Eigen::Vector3d::Zero(), HullFrame{});
  EXPECT_LT(s.v[2].z(), 0.0);  // the middle element of line 1 is pushed down
  EXPECT_GT(s.v[7].z(), 0.0);  // and that of line 2 up
  for (int k = 0; k < 20000 && (s.x[7] - s.x[2]).norm() < 0.0055; ++k)
    s.step(dt, Eigen::Vector3d::Zero(), HullFrame{});
  EXPECT_GT((s.x[7] - s.x[2]).norm(), 0.005);        // separated
  EXPECT_NEAR(s.v[2].z() + s.v[7].z(), 0.0, 1e-12);  // momentum is exchanged, not made
}

TEST(LineSystem, AnElementInsideTheHullIsPushedOutAndTheHullFeelsTheReaction) {
  LineSystem s(LineProperties{});
  const HullGeometry geometry(Hull{});
  s.add_element({0.0, 0.0, 0.049 + 0.0015}, Eigen::Vector3d::Zero());  // 1 mm into the deck
  HullFrame hull;
  hull.geometry = &geometry;
  hull.cog = geometry.centroid();
  const LineLoads loads = s.step(1e-6, Eigen::Vector3d::Zero(), hull);
  EXPECT_GT(s.v[0].z(), 0.0);
  EXPECT_LT(loads.hull_force.z(), 0.0);
  EXPECT_NEAR(loads.hull_force.z(), -s.element_mass() * s.v[0].z() / 1e-6, 1e-9);
}

}  // namespace
}  // namespace shelter
