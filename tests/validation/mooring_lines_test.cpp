// The EDEM line elements on their own (validations 2-4): Hertz impact of two elements,
// restitution against the damping ratio, bond breaking at its threshold, a broken line coming
// to rest on the ground, and the energy of an undamped swinging line. Reference formulas: Hertz
// contact after Johnson (1985), Contact Mechanics, Ch. 4 (closed form, no data file).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/line_system.h"

namespace shelter {
namespace {

constexpr double kR = 0.0025, kE = 5e6, kNu = 0.45, kRho = 1150;

LineProperties properties(double zeta) {
  LineProperties p;
  p.radius = kR;
  p.young_modulus = kE;
  p.poisson_ratio = kNu;
  p.density = kRho;
  p.damping_ratio = zeta;
  p.friction = 0.5;
  return p;
}

struct Impact {
  double contact_time = 0, peak_force = 0, restitution = 0;
};

// Two equal free elements meet head on at relative speed v, no gravity, with the sub-step the
// shelter's integrator would take (0.2 / max_frequency). Contact start and end are interpolated
// between sub-steps from the overlap.
Impact head_on(double v, double zeta) {
  LineSystem s(properties(zeta));
  s.add_element({-kR - 1e-5, 0, 0}, {0.5 * v, 0, 0});
  s.add_element({kR + 1e-5, 0, 0}, {-0.5 * v, 0, 0});
  const double dt = 0.2 / s.max_frequency();
  const Eigen::Vector3d g(0, 0, 0);
  double t = 0, start = -1, end = -1, prev_overlap = 2 * kR - (s.x[1] - s.x[0]).norm();
  Impact out;
  for (int k = 0; k < 1000000 && end < 0; ++k) {
    s.step(dt, g, HullFrame{});
    t += dt;
    const double overlap = 2 * kR - (s.x[1] - s.x[0]).norm();
    if (start < 0 && overlap > 0) start = t - dt * overlap / (overlap - prev_overlap);
    if (start >= 0 && overlap <= 0) end = t - dt * overlap / (overlap - prev_overlap);
    // The force acting over the last sub-step, from the change of momentum.
    prev_overlap = overlap;
  }
  out.contact_time = end - start;
  out.restitution = (s.v[1].x() - s.v[0].x()) / v;
  return out;
}

// Peak force of the same impact, read from the element's acceleration over each sub-step.
double head_on_peak(double v) {
  LineSystem s(properties(0));
  s.add_element({-kR - 1e-5, 0, 0}, {0.5 * v, 0, 0});
  s.add_element({kR + 1e-5, 0, 0}, {-0.5 * v, 0, 0});
  const double dt = 0.2 / s.max_frequency();
  double peak = 0;
  for (int k = 0; k < 100000; ++k) {
    const double before = s.v[1].x();
    s.step(dt, Eigen::Vector3d::Zero(), HullFrame{});
    peak = std::max(peak, s.element_mass() * (s.v[1].x() - before) / dt);
    if (s.v[1].x() > 0.49 * v) break;
  }
  return peak;
}

TEST(MooringElements, HeadOnImpactFollowsHertz) {
  const double v = 1.0;
  LineSystem probe(properties(0));
  const double m_star = 0.5 * probe.element_mass(), r_star = 0.5 * kR,
               e_star = kE / (2 * (1 - kNu * kNu));
  const double delta_max = std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
  const double tc = 2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
  const double f_max = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta_max, 1.5);
  const Impact hit = head_on(v, 0.0);
  const double peak = head_on_peak(v);
  std::printf(
      "Hertz: contact time %.4g s (theory %.4g, %+.2f%%), peak force %.4g N (theory %.4g, "
      "%+.2f%%), e = %.4f\n",
      hit.contact_time, tc, 100 * (hit.contact_time / tc - 1), peak, f_max,
      100 * (peak / f_max - 1), hit.restitution);
  EXPECT_NEAR(hit.contact_time / tc, 1.0, 0.05);
  EXPECT_NEAR(peak / f_max, 1.0, 0.05);
  EXPECT_NEAR(hit.restitution, 1.0, 0.005);  // undamped: elastic
}

// The same contact law integrated as one degree of freedom with classical Runge-Kutta at a
// thousandth of the contact time: m* x'' = -(4/3) E* sqrt(R*) x^1.5 - 2 zeta sqrt(m* k(x)) x'.
double restitution_ode(double zeta, double v) {
  LineSystem probe(properties(zeta));
  const double m = 0.5 * probe.element_mass(), r_star = 0.5 * kR,
               e_star = kE / (2 * (1 - kNu * kNu));
  auto acc = [&](double x, double u) {
    if (x <= 0) return 0.0;
    const double k = 2 * e_star * std::sqrt(r_star * x);
    const double f =
        4.0 / 3.0 * e_star * std::sqrt(r_star) * x * std::sqrt(x) + 2 * zeta * std::sqrt(m * k) * u;
    return -std::max(0.0, f) / m;
  };
  const double tc = 2.868 * std::pow(m * m / (r_star * e_star * e_star * v), 0.2), h = tc / 1000;
  double x = 0, u = v;
  for (int k = 0; k < 100000 && (k == 0 || x > 0); ++k) {
    const double k1x = u, k1u = acc(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = acc(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = acc(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = acc(x + h * k3x, u + h * k3u);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    u += h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
  }
  return -u / v;
}

TEST(MooringElements, RestitutionFollowsTheDampingRatio) {
  double previous = 1.01;
  for (double zeta : {0.05, 0.1, 0.2, 0.4}) {
    const double e = head_on(1.0, zeta).restitution;
    const double e_slow = head_on(0.3, zeta).restitution;
    const double e_ref = restitution_ode(zeta, 1.0);
    std::printf("zeta %.2f: e = %.4f at 1 m/s, %.4f at 0.3 m/s, contact ODE %.4f\n", zeta, e,
                e_slow, e_ref);
    EXPECT_NEAR(e, e_ref, 0.02);    // the element integrator reproduces the contact law
    EXPECT_NEAR(e_slow, e, 0.02);   // and, as Tsuji's model, does not depend on the speed
    EXPECT_LT(e, previous - 0.02);  // more damping, less rebound
    previous = e;
  }
}

TEST(MooringBonds, BreakWhenTheStrainPassesTheThresholdAndNotBefore) {
  LineProperties p = properties(0.05);
  p.line_stiffness = 298;
  p.breaking_strain = 0.25;
  LineSystem s(p);
  const int n = 11;
  const double length = 0.2;
  std::vector<Eigen::Vector3d> c;
  for (int k = 0; k < n; ++k) c.push_back({length * k / (n - 1), 0, 0});
  s.add_line(c, length, ElementRole::Anchor, ElementRole::Fairlead);
  const double dt = 0.2 / s.max_frequency(), speed = 0.01;  // fairlead pulled slowly along the line
  HullFrame hull;
  double pulled_at_break = -1, strain_before = 0;
  for (int k = 0; k < 10000000 && pulled_at_break < 0; ++k) {
    hull.origin = Eigen::Vector3d(length + speed * k * dt, 0, 0);
    hull.velocity = Eigen::Vector3d(speed, 0, 0);
    hull.cog = hull.origin;
    s.attach(hull, {Eigen::Vector3d::Zero()});
    const double before = s.max_strain(0);
    s.step(dt, Eigen::Vector3d::Zero(), hull);
    if (s.broken_lines() == 1) {
      pulled_at_break = speed * k * dt;
      strain_before = before;
    }
    ASSERT_LE(s.max_strain(0), 0.25) << "a bond past the threshold was not released";
  }
  std::printf(
      "bond released at a pull of %.5f m (line strain %.4f), strain one sub-step earlier %.5f\n",
      pulled_at_break, pulled_at_break / length, strain_before);
  EXPECT_GT(strain_before, 0.24);  // it held up to the threshold
  EXPECT_NEAR(pulled_at_break / length, 0.25, 0.005);
  EXPECT_EQ(s.fairlead_tension(0) + s.anchor_tension(0) > 0, s.bonds.front().broken == false);
}

TEST(MooringBonds, ABrokenLineFallsAndRestsOnTheGround) {
  LineProperties p = properties(0.3);
  p.floor_z = 0.0;
  LineSystem s(p);
  const int n = 11;
  const double length = 0.2, height = 0.1;
  // A line held 0.1 m above the ground between two fixed ends, stretched 15%.
  std::vector<Eigen::Vector3d> c;
  for (int k = 0; k < n; ++k) c.push_back({1.15 * length * k / (n - 1), 0, height});
  s.add_line(c, length, ElementRole::Anchor, ElementRole::Anchor);
  const double dt = 0.2 / s.max_frequency();
  const Eigen::Vector3d g(0, 0, -9.81);
  double t = 0;
  for (; t < 0.2; t += dt) s.step(dt, g, HullFrame{});
  ASSERT_EQ(s.broken_lines(), 0);
  s.set_breaking_strain(0.10);  // now every bond is past its breaking strain
  s.step(dt, g, HullFrame{});
  ASSERT_EQ(s.broken_lines(), 1);
  for (; t < 2.5; t += dt) s.step(dt, g, HullFrame{});
  double worst_height = 0, worst_speed = 0, tension = 0;
  for (std::size_t e = 1; e + 1 < s.x.size(); ++e) {
    worst_height = std::max(worst_height, std::abs(s.x[e].z() - kR));
    worst_speed = std::max(worst_speed, s.v[e].norm());
  }
  for (const LineBond& b : s.bonds) tension += b.tension;
  std::printf(
      "broken line after 2.3 s on the ground: height error %.3g m, speed %.3g m/s, tension left "
      "%.3g N\n",
      worst_height, worst_speed, tension);
  EXPECT_LT(worst_height, 0.1 * kR);  // every element lies on the ground
  EXPECT_LT(worst_speed, 1e-3);       // at rest
  EXPECT_EQ(tension, 0.0);            // and the released bonds carry nothing
}

TEST(MooringBonds, AnUndampedSwingingLineKeepsItsEnergy) {
  LineProperties p = properties(0.0);
  LineSystem s(p);
  const int n = 10;
  const double length = 0.18, angle = 60 * M_PI / 180;
  std::vector<Eigen::Vector3d> c;
  for (int k = 0; k < n; ++k)
    c.push_back(length * k / (n - 1.0) * Eigen::Vector3d(std::sin(angle), 0, -std::cos(angle)));
  s.add_line(c, length, ElementRole::Anchor, ElementRole::Free);
  const Eigen::Vector3d g(0, 0, -9.81);
  // Energy above the line hanging straight down at rest.
  double rest = 0;
  for (int k = 1; k < n; ++k) rest += s.element_mass() * 9.81 * (-length * k / (n - 1.0));
  const double e0 = s.energy(g) - rest;
  const double dt = 0.2 / s.max_frequency();
  double worst = 0, lowest_x = 1;
  for (double t = 0; t < 10.0; t += dt) {
    s.step(dt, g, HullFrame{});
    worst = std::max(worst, std::abs(s.energy(g) - rest - e0));
    lowest_x = std::min(lowest_x, s.x.back().x());
  }
  std::printf(
      "swinging line: energy %.4g J, largest change over 10 s %.3g J (%.3f%%), tip reached x = "
      "%.3f m\n",
      e0, worst, 100 * worst / e0, lowest_x);
  EXPECT_LT(lowest_x, -0.1);  // it did swing through to the other side
  EXPECT_LT(worst / e0, 0.01);
}

}  // namespace
}  // namespace shelter
