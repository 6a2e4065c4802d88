// The parametric hull: closed forms for the box, fine integration for the shaped members,
// signed distance, and boundary sampling without holes.
#include "scene/hull_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shelter {
namespace {

Hull box(double L, double B, double d) {
  Hull h;
  h.length = L;
  h.breadth = B;
  h.height = d;
  return h;
}

Hull shaped(double bow_len, double bow_n, double stern_len, double stern_n) {
  Hull h = box(0.497, 0.14, 0.049);
  h.bow = {bow_len, bow_n};
  h.stern = {stern_len, stern_n};
  return h;
}

/// Volume, centroid and inertia of the hull by brute-force midpoint integration of inside().
void integrate(const HullGeometry& g, int n, double mass, double& vol, Eigen::Vector3d& c,
               Eigen::Matrix3d& I) {
  const Hull& h = g.hull();
  const double dx = h.length / n, dy = h.breadth / (n / 4), dz = h.height / (n / 4);
  vol = 0;
  c.setZero();
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < n / 4; ++k)
    for (int j = 0; j < n / 4; ++j)
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d p(-0.5 * h.length + (i + 0.5) * dx, -0.5 * h.breadth + (j + 0.5) * dy,
                                (k + 0.5) * dz);
        if (!g.inside(p)) continue;
        pts.push_back(p);
      }
  const double dv = dx * dy * dz;
  vol = pts.size() * dv;
  for (const auto& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  I.setZero();
  const double dm = mass / pts.size();
  for (const auto& p : pts) {
    const Eigen::Vector3d r = p - c;
    I += dm * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
}

TEST(HullGeometry, BoxMatchesClosedForms) {
  const double L = 0.497, B = 0.14, d = 0.049, m = 1.7;
  const HullGeometry g(box(L, B, d));
  EXPECT_NEAR(g.volume(), L * B * d, 1e-12);
  EXPECT_NEAR(g.frontal_area(), B * d, 1e-12);
  const Eigen::Vector3d c = g.centroid();
  EXPECT_NEAR(c.x(), 0.0, 1e-9);
  EXPECT_NEAR(c.z(), d / 2, 0.01 * d);
  const Eigen::Matrix3d I = g.inertia(m);
  EXPECT_NEAR(I(0, 0), m * (B * B + d * d) / 12, 0.01 * m * (B * B + d * d) / 12);
  EXPECT_NEAR(I(1, 1), m * (L * L + d * d) / 12, 0.01 * m * (L * L + d * d) / 12);
  EXPECT_NEAR(I(2, 2), m * (L * L + B * B) / 12, 0.01 * m * (L * L + B * B) / 12);
  EXPECT_NEAR(I(0, 2), 0.0, 1e-9);
}

TEST(HullGeometry, ShapedMembersMatchFineIntegration) {
  for (const Hull& h :
       {shaped(0.2, 1.0, 0.2, 1.0), shaped(0.25, 2.0, 0.0, 1.0), shaped(0.3, 3.0, 0.1, 0.7)}) {
    const HullGeometry g(h);
    double vol;
    Eigen::Vector3d c;
    Eigen::Matrix3d I;
    integrate(g, 320, 1.7, vol, c, I);
    EXPECT_NEAR(g.volume(), vol, 0.005 * vol) << "bow " << h.bow.length << " n " << h.bow.exponent;
    const Eigen::Vector3d gc = g.centroid();
    EXPECT_NEAR(gc.x(), c.x(), 0.002 * h.length);
    EXPECT_NEAR(gc.z(), c.z(), 0.005 * h.height);
    const Eigen::Matrix3d gI = g.inertia(1.7);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(gI(a, a), I(a, a), 0.01 * I(a, a)) << "axis " << a;
    EXPECT_NEAR(gI(0, 2), I(0, 2), 0.01 * I(1, 1));
  }
}

TEST(HullGeometry, TrapezoidAndStreamlineVolumesHaveKnownFractions) {
  // A straight 20% bow removes half its rectangle; an elliptic one removes 1 - pi/4 of it.
  const double L = 0.497, B = 0.14, d = 0.049;
  EXPECT_NEAR(HullGeometry(shaped(0.2, 1.0, 0.0, 1.0)).volume(), B * d * (L - 0.5 * 0.2 * L),
              1e-12);
  EXPECT_NEAR(HullGeometry(shaped(0.2, 2.0, 0.0, 1.0)).volume(),
              B * d * (L - (1 - M_PI / 4) * 0.2 * L), 1e-9);
}

TEST(HullGeometry, SignedDistanceHasTheRightSignAndSize) {
  const HullGeometry g(shaped(0.2, 1.0, 0.0, 1.0));
  EXPECT_NEAR(g.signed_distance({0, 0, 0.0245}), -0.0245, 1e-6);       // centre: half the height
  EXPECT_NEAR(g.signed_distance({0, 0, 0.06}), 0.011, 1e-6);           // above the deck
  EXPECT_NEAR(g.signed_distance({0, 0.1, 0.02}), 0.03, 1e-6);          // beside the hull
  EXPECT_NEAR(g.signed_distance({0.3, 0, 0.02}), 0.3 - 0.2485, 1e-6);  // behind the stern
  // On the sloped bow face, the distance is measured along its normal.
  const double z = 0.0245, x = g.bow_x(z);
  const Eigen::Vector3d n = g.normal({x - 0.001, 0, z});
  EXPECT_LT(n.x(), -0.1);
  EXPECT_GT(n.z(), 0.1);
  EXPECT_NEAR(g.signed_distance(Eigen::Vector3d(x, 0, z) + 0.002 * n), 0.002, 1e-5);
}

TEST(HullGeometry, BoundaryParticlesLeaveNoHoles) {
  const double dp = 0.005;
  for (const Hull& h :
       {box(0.497, 0.14, 0.049), shaped(0.2, 1.0, 0.2, 1.0), shaped(0.25, 2.0, 0.0, 1.0)}) {
    const HullGeometry g(h);
    const auto pts = g.boundary_points(dp, 3 * dp);
    ASSERT_GT(pts.size(), 100u);
    for (const auto& p : pts) {
      EXPECT_LE(g.signed_distance(p), 1e-9);  // inside or on the surface
      EXPECT_GT(g.signed_distance(p), -3 * dp);
    }
    // Every point of the surface has a boundary particle within 1.5 dp_body.
    double worst = 0;
    for (int i = 0; i <= 60; ++i)
      for (int k = 0; k <= 20; ++k) {
        const double z = h.height * k / 20.0;
        const double x = g.bow_x(z) + (g.stern_x(z) - g.bow_x(z)) * i / 60.0;
        const double x_top =
            g.bow_x(h.height) + (g.stern_x(h.height) - g.bow_x(h.height)) * i / 60.0;
        for (const Eigen::Vector3d& s :
             {Eigen::Vector3d(x, 0.5 * h.breadth, z), Eigen::Vector3d(x_top, 0.0, h.height),
              Eigen::Vector3d(g.bow_x(z), 0.3 * h.breadth, z),
              Eigen::Vector3d(g.stern_x(z), -0.2 * h.breadth, z)}) {
          double best = 1e9;
          for (const auto& p : pts) best = std::min(best, (p - s).norm());
          worst = std::max(worst, best);
        }
      }
    EXPECT_LE(worst, 1.5 * dp) << "bow " << h.bow.length;
  }
}

}  // namespace
}  // namespace shelter
