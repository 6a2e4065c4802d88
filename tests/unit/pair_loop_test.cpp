// The WCSPH pair loop itself: every compiled build (double, single portable, single
// AVX-512 where the CPU has it) against a brute-force double evaluation of the same sums over
// every pair, for every combination of optional terms, with and without a periodic axis; and
// each build gives bit-identical results on 1 and 2 threads.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "core/float_passes.h"
#include "core/pair_kernel.h"
#include "effects/walls/wall_boundary_adami.h"
#include "effects/wcsph/pressure_wcsph.h"
#include "run/simulation.h"
#include "support/test_support.h"

namespace shelter {
namespace {

constexpr double kDp = 0.01, kH = 1.3 * kDp, kRho0 = 1000, kC0 = 20, kG = 9.81;
const Eigen::Vector3d kLo(0, 0, 0), kHi(0.12, 0.08, 0.1);
/// Float sums of ~100 terms whose pressure parts cancel: measured up to 1.8e-6 of the largest
/// rate (2026-12-14); a wrong term or a missed neighbour shows at 1e-3 or more.
constexpr double kFloatTolerance = 1e-5;

/// The sums of one fluid particle, as plain numbers.
struct Rates {
  std::vector<Eigen::Vector3d> acc;
  std::vector<double> drho;
  std::vector<double> hull_acc;  ///< the hull's part of acc, kept for the hull's load
};

/// Random fluid, wall and hull particles in one small box, sorted and binned as the solver does.
SimState random_state(bool periodic_y, unsigned seed) {
  SimState st(kH, kRho0, kC0, kG);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  auto jitter = [&](double x, double y, double z) {
    return Eigen::Vector3d(x + 0.2 * kDp * u(rng), y + 0.2 * kDp * u(rng), z + 0.2 * kDp * u(rng));
  };
  std::vector<Eigen::Vector3d> fluid, wall, body;
  for (double z = 0.005; z < 0.09; z += kDp)
    for (double y = 0.005; y < 0.08; y += kDp)
      for (double x = 0.015; x < 0.11; x += kDp) fluid.push_back(jitter(x, y, z));
  for (double y = 0.005; y < 0.08; y += kDp)
    for (double x = -0.015; x < 0.13; x += kDp) {
      wall.push_back(Eigen::Vector3d(x, y, -0.005));
      wall.push_back(Eigen::Vector3d(x, y, -0.015));
    }
  for (double y = 0.005; y < 0.08; y += kDp)
    for (double z = 0.005; z < 0.09; z += kDp) wall.push_back(Eigen::Vector3d(-0.005, y, z));
  for (int k = 0; k < 60; ++k)
    body.push_back(
        Eigen::Vector3d(0.06 + 0.02 * u(rng), 0.04 + 0.035 * u(rng), 0.05 + 0.02 * u(rng)));

  const double pad = 4 * kH;
  const Eigen::Vector3d lo(kLo.x() - pad, kLo.y() - (periodic_y ? 0 : pad), kLo.z() - pad);
  const Eigen::Vector3d hi(kHi.x() + pad, kHi.y() + (periodic_y ? 0 : pad), kHi.z() + pad);
  st.geometry = GridGeometry::covering(lo, hi, st.kernel.support(), {false, periodic_y, false}, 2);
  std::vector<std::uint32_t> order, cells, counts;
  auto sort = [&](std::vector<Eigen::Vector3d>& pos, CellGrid& grid) {
    CellGrid::sort_order(st.geometry, pos, order, cells, counts);
    permute_field(pos, order);
    grid.bin_sorted(st.geometry, pos);
  };
  sort(fluid, st.fluid_grid);
  sort(wall, st.wall_grid);
  sort(body, st.body_grid);

  st.fluid.resize(fluid.size());
  st.fluid.mass = kRho0 * kDp * kDp * kDp;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    st.fluid.pos[i] = fluid[i];
    st.fluid.vel[i] = 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    st.fluid.rho[i] = kRho0 * (1.005 + 0.005 * u(rng));  // compressed: walls see p > 0
  }
  auto boundary = [&](WallParticles& w, const std::vector<Eigen::Vector3d>& pos) {
    w.pos = pos;
    w.mass = kRho0 * kDp * kDp * kDp;
    for (std::size_t i = 0; i < pos.size(); ++i) {
      w.p.push_back(500 * (1 + u(rng)));
      w.rho.push_back(st.eos.density(w.p.back()));
      w.vel.push_back(0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
      w.motion.push_back(0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
    }
  };
  boundary(st.wall, wall);
  boundary(st.body, body);
  return st;
}

/// Brute force over every pair, in double, straight from the equations of PressureWcsph; with
/// `grad`, the renormalised diffusion (Antuono et al. 2010) with those density gradients.
Rates brute_force(SimState st, const PairTerms& t, bool periodic_y,
                  const std::vector<Eigen::Vector3d>* grad = nullptr) {
  const KernelWendland& k = st.kernel;
  const FluidParticles& f = st.fluid;
  const double r2max = k.support() * k.support(), eta2 = 0.01 * kH * kH, m = f.mass;
  for (std::size_t i = 0; i < f.size(); ++i) st.fluid.p[i] = st.eos.pressure(f.rho[i]);
  auto image = [&](Eigen::Vector3d r) {
    if (periodic_y) r.y() -= (kHi.y() - kLo.y()) * std::round(r.y() / (kHi.y() - kLo.y()));
    return r;
  };
  Rates out{std::vector<Eigen::Vector3d>(f.size()), std::vector<double>(f.size()), {}};
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double rhoi = f.rho[i], pi = f.p[i];
    Eigen::Vector3d acc = Eigen::Vector3d::Zero(), visc = Eigen::Vector3d::Zero();
    double drho = 0, diff = 0;
    for (std::size_t j = 0; j < f.size(); ++j) {
      const Eigen::Vector3d r = image(f.pos[i] - f.pos[j]);
      const double r2 = r.squaredNorm();
      if (i == j || r2 >= r2max) continue;
      const double fr = k.gradient_over_r(std::sqrt(r2));
      const Eigen::Vector3d vij = f.vel[i] - f.vel[j];
      const double vr = vij.dot(r);
      drho += m * fr * vr;
      double s = (pi + f.p[j]) / (rhoi * f.rho[j]);
      if (t.alpha > 0 && vr < 0) s -= 2 * t.alpha * kC0 * kH * vr / (r2 + eta2) / (rhoi + f.rho[j]);
      if (t.nu > 0) visc += fr * r2 / (r2 + eta2) / (rhoi + f.rho[j]) * vij;
      if (t.delta > 0 && grad)
        diff += ((rhoi - f.rho[j]) - 0.5 * ((*grad)[i] + (*grad)[j]).dot(r)) * fr * r2 /
                (r2 + eta2) / f.rho[j];
      else if (t.delta > 0)
        diff += ((rhoi - f.rho[j]) + kRho0 * kG * r.z() / (kC0 * kC0)) * fr * r2 / (r2 + eta2) /
                f.rho[j];
      acc -= m * fr * s * r;
    }
    acc += 4 * t.nu * m * visc;
    drho += 2 * t.delta * kH * kC0 * m * diff;
    auto boundary = [&](const WallParticles& w, bool no_slip, bool moving) {
      for (std::size_t j = 0; j < w.size(); ++j) {
        const Eigen::Vector3d r = image(f.pos[i] - w.pos[j]);
        const double r2 = r.squaredNorm();
        if (r2 >= r2max) continue;
        const double fr = k.gradient_over_r(std::sqrt(r2));
        drho += w.mass * fr * (f.vel[i] - (moving ? w.motion[j] : Eigen::Vector3d::Zero())).dot(r);
        double s = (std::max(pi, 0.0) + w.p[j]) / (rhoi * w.rho[j]);
        if (no_slip) {
          const Eigen::Vector3d vij = f.vel[i] - w.vel[j];
          const double vr = vij.dot(r);
          if (t.alpha > 0 && vr < 0)
            s -= 2 * t.alpha * kC0 * kH * vr / (r2 + eta2) / (rhoi + w.rho[j]);
          if (t.nu > 0) acc += 4 * t.nu * w.mass * fr * r2 / (r2 + eta2) / (rhoi + w.rho[j]) * vij;
        }
        acc -= w.mass * fr * s * r;
      }
    };
    boundary(st.wall, t.no_slip, false);
    if (t.body) boundary(st.body, false, true);
    out.acc[i] = acc + st.g;
    out.drho[i] = drho;
  }
  return out;
}

Rates rates_of(const SimState& st) {
  return {st.fluid.acc, st.fluid.drho, st.fluid_hull_acc};
}

/// The double build through the effect itself (its PreForce sets p and 1/rho).
Rates run_double(SimState st, const PairTerms& t, int threads) {
  st.threads = threads;
  PressureWcsph eff("double", best_float_build(), true);
  eff.bind_pair_terms(t);
  eff.run(kStagePreForce, st);
  eff.run(kStageForce, st);
  EXPECT_EQ(st.pair_loop, "double");
  return rates_of(st);
}

/// A single-precision build on the float copies of the state.
Rates run_single(SimState st, const PairTerms& t, int threads, FloatBuild build) {
  st.threads = threads;
  for (std::size_t i = 0; i < st.fluid.size(); ++i)
    st.fluid.p[i] = st.eos.pressure(st.fluid.rho[i]);
  load_fluid_f32(st);
  load_boundary_geometry_f32(st, st.wall, st.wall_f32);
  load_boundary_state_f32(st, st.wall, st.wall_f32, t.no_slip);
  load_boundary_geometry_f32(st, st.body, st.body_f32);
  load_boundary_state_f32(st, st.body, st.body_f32, false);
  pair_loop_f32(st, t, build, true);
  EXPECT_EQ(st.pair_loop, float_build_name(build));
  return rates_of(st);
}

/// Largest difference relative to the largest reference magnitude, for acc and drho.
std::pair<double, double> relative_error(const Rates& a, const Rates& ref) {
  double ea = 0, sa = 0, ed = 0, sd = 0;
  for (std::size_t i = 0; i < ref.acc.size(); ++i) {
    ea = std::max(ea, (a.acc[i] - ref.acc[i]).norm());
    sa = std::max(sa, (ref.acc[i] - Eigen::Vector3d(0, 0, -kG)).norm());
    ed = std::max(ed, std::abs(a.drho[i] - ref.drho[i]));
    sd = std::max(sd, std::abs(ref.drho[i]));
  }
  return {ea / sa, ed / sd};
}

bool identical(const Rates& a, const Rates& b) {
  return a.acc == b.acc && a.drho == b.drho && a.hull_acc == b.hull_acc;
}

/// Largest difference of the hull's part of acc relative to its largest reference magnitude.
double hull_error(const Rates& a, const Rates& ref) {
  double e = 0, s = 0;
  for (std::size_t i = 0; i + 2 < ref.hull_acc.size(); i += 3) {
    const Eigen::Vector3d r(ref.hull_acc[i], ref.hull_acc[i + 1], ref.hull_acc[i + 2]);
    const Eigen::Vector3d x(a.hull_acc[i], a.hull_acc[i + 1], a.hull_acc[i + 2]);
    e = std::max(e, (x - r).norm());
    s = std::max(s, r.norm());
  }
  return s > 0 ? e / s : 1.0;
}

/// Every build of the float passes this CPU runs: the SIMD copies, the portable one, and the
/// hand-written AVX-512 one of before the SIMD source where the CPU has AVX-512.
std::vector<FloatBuild> every_build() {
  return float_builds();
}

class PairLoop : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(PairLoop, EveryBuildMatchesBruteForceAndIsThreadCountIndependent) {
  const int bits = std::get<0>(GetParam());
  const bool periodic = std::get<1>(GetParam());
  PairTerms t;
  t.delta = bits & 1 ? 0.1 : 0;
  t.alpha = bits & 2 ? 0.05 : 0;
  t.nu = bits & 4 ? 1e-3 : 0;  // large enough that the laminar term shows above round-off
  t.no_slip = bits & 8;
  t.body = bits & 16;
  const SimState st = random_state(periodic, 7u + static_cast<unsigned>(bits));
  ASSERT_GT(st.fluid.size(), 500u);
  const Rates ref = brute_force(st, t, periodic);

  const Rates d1 = run_double(st, t, 1), d2 = run_double(st, t, 2);
  const auto [dea, ded] = relative_error(d1, ref);
  EXPECT_LT(dea, 1e-12);
  EXPECT_LT(ded, 1e-12);
  EXPECT_TRUE(identical(d1, d2));

  for (const FloatBuild& b : every_build()) {
    const Rates p1 = run_single(st, t, 1, b), p2 = run_single(st, t, 2, b);
    const auto [pea, ped] = relative_error(p1, ref);
    EXPECT_LT(pea, kFloatTolerance) << b.name << ", acc";
    EXPECT_LT(ped, kFloatTolerance) << b.name << ", drho";
    EXPECT_GT(pea + ped, 0.0) << "float sums that equal double to the bit are not float sums";
    EXPECT_TRUE(identical(p1, p2)) << b.name;
    if (t.body) {
      ASSERT_EQ(p1.hull_acc.size(), 3 * st.fluid.size()) << b.name;
      EXPECT_LT(hull_error(p1, d1), kFloatTolerance) << b.name << ", the hull's part of acc";
    }
  }
  if (t.body) {
    ASSERT_EQ(d1.hull_acc.size(), 3 * st.fluid.size());
    // Without the hull's part the double loop's acc is that of the same scene without a hull.
    PairTerms no_hull = t;
    no_hull.body = false;
    const Rates bare = run_double(st, no_hull, 1);
    EXPECT_TRUE(bare.hull_acc.empty());
    double e = 0, s = 0, hull_max = 0;
    for (std::size_t i = 0; i < st.fluid.size(); ++i) {
      const Eigen::Vector3d h(d1.hull_acc[3 * i], d1.hull_acc[3 * i + 1], d1.hull_acc[3 * i + 2]);
      e = std::max(e, (d1.acc[i] - h - bare.acc[i]).norm());
      s = std::max(s, d1.acc[i].norm());
      hull_max = std::max(hull_max, h.norm());
    }
    EXPECT_GT(hull_max, 1e-3 * s);
    EXPECT_LT(e, 1e-12 * s);
  }
}

TEST(PairLoop, TheRenormalisedDiffusionMatchesBruteForceInEveryBuild) {
  for (bool periodic : {false, true}) {
    PairTerms t;
    t.delta = 0.1;
    t.renormalised = true;
    t.alpha = 0.05;
    t.body = true;
    SimState st = random_state(periodic, 41u + periodic);
    for (std::size_t i = 0; i < st.fluid.size(); ++i)
      st.fluid.p[i] = st.eos.pressure(st.fluid.rho[i]);
    load_fluid_f32(st);
    density_gradient_f32(st, portable_float_build());
    std::vector<Eigen::Vector3d> grad(st.fluid.size());
    double largest = 0;
    for (std::size_t i = 0; i < grad.size(); ++i) {
      grad[i] =
          Eigen::Vector3d(st.fluid_f32.grad_x[i], st.fluid_f32.grad_y[i], st.fluid_f32.grad_z[i]);
      largest = std::max(largest, grad[i].norm());
    }
    // The random densities have gradients of ~1e3 kg/m^4, far above the hydrostatic 25: the
    // correction is large enough to show if it were dropped or misplaced.
    ASSERT_GT(largest, 100.0);
    const Rates ref = brute_force(st, t, periodic, &grad);
    PairTerms hydrostatic = t;
    hydrostatic.renormalised = false;
    const auto [hea, hed] = relative_error(brute_force(st, hydrostatic, periodic), ref);
    EXPECT_GT(hed, 1e-3) << "the renormalised and hydrostatic forms must differ on this field";
    (void)hea;
    for (const FloatBuild& b : every_build()) {
      const Rates p1 = run_single(st, t, 1, b), p2 = run_single(st, t, 2, b);
      const auto [pea, ped] = relative_error(p1, ref);
      EXPECT_LT(pea, kFloatTolerance) << b.name << ", acc";
      EXPECT_LT(ped, kFloatTolerance) << b.name << ", drho";
      EXPECT_TRUE(identical(p1, p2)) << b.name;
    }
  }
}

/// Boundary pressure and ghost velocity of every wall and hull particle, by one build.
struct BoundaryState {
  std::vector<double> p;
  std::vector<Eigen::Vector3d> vel;
};

BoundaryState adami(SimState st, bool single, FloatBuild build, bool hull, int threads) {
  st.threads = threads;
  for (std::size_t i = 0; i < st.fluid.size(); ++i)
    st.fluid.p[i] = st.eos.pressure(st.fluid.rho[i]);
  WallParticles& w = hull ? st.body : st.wall;
  if (hull) {  // a moving hull feels g - a_w
    w.accel.assign(w.size(), Eigen::Vector3d(1.5, -0.5, 3.0));
    w.vel.assign(w.size(), Eigen::Vector3d::Zero());
  }
  if (!single) {
    adami_boundary_pressure(st, w, !hull);
  } else {
    FloatBoundary& copy = hull ? st.body_f32 : st.wall_f32;
    load_fluid_f32(st);
    load_boundary_geometry_f32(st, w, copy);
    adami_boundary_pressure_f32(st, w, copy, !hull, build);
  }
  return {w.p, w.vel};
}

TEST(AdamiPass, FloatBuildsMatchTheDoublePassOnWallsAndAMovingHull) {
  for (bool periodic : {false, true})
    for (bool hull : {false, true}) {
      const SimState st = random_state(periodic, 3u);
      const BoundaryState ref = adami(st, false, portable_float_build(), hull, 1);
      double pmax = 0, vmax = 0;
      int wet = 0;
      for (std::size_t i = 0; i < ref.p.size(); ++i) {
        pmax = std::max(pmax, ref.p[i]);
        vmax = std::max(vmax, ref.vel[i].norm());
        wet += ref.p[i] > 0;
      }
      ASSERT_GT(pmax, 100.0);
      ASSERT_GT(wet, 50);
      for (const FloatBuild& b : every_build()) {
        const BoundaryState one = adami(st, true, b, hull, 1), two = adami(st, true, b, hull, 2);
        double ep = 0, ev = 0;
        for (std::size_t i = 0; i < ref.p.size(); ++i) {
          ep = std::max(ep, std::abs(one.p[i] - ref.p[i]));
          if (!hull) ev = std::max(ev, (one.vel[i] - ref.vel[i]).norm());
        }
        EXPECT_LT(ep / pmax, kFloatTolerance) << float_build_name(b) << (hull ? " hull" : " walls");
        if (!hull) {
          EXPECT_LT(ev / vmax, kFloatTolerance) << float_build_name(b);
        }
        EXPECT_GT(ep, 0.0) << "float sums that equal double to the bit are not float sums";
        EXPECT_EQ(one.p, two.p);
        EXPECT_EQ(one.vel, two.vel);
      }
    }
}

INSTANTIATE_TEST_SUITE_P(AllTerms, PairLoop,
                         ::testing::Combine(::testing::Range(0, 32), ::testing::Bool()));

TEST(FloatBuilds, TheWidestCopyThisCpuRunsIsChosenAndEveryOneIsNamed) {
  const std::vector<FloatBuild> all = float_builds();
  ASSERT_FALSE(all.empty());
  EXPECT_STREQ(all.back().name, "single-portable");
  EXPECT_STREQ(best_float_build().name, all.front().name);
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                      __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
  auto has = [&](const char* name) {
    for (const FloatBuild& b : all)
      if (std::string(b.name) == name) return true;
    return false;
  };
  EXPECT_EQ(has("single-avx2"), avx2);
  EXPECT_EQ(has("single-avx512"), avx512);
  const char* widest = avx512 ? "single-avx512" : avx2 ? "single-avx2" : "single-portable";
  EXPECT_EQ(has("single-avx512-intrinsics"), avx512);
  EXPECT_STREQ(all.front().name, widest);
#endif
  for (const FloatBuild& b : all) {
    const std::string full = b.name, short_name = full.substr(7);
    ASSERT_TRUE(float_build_named(full).has_value()) << full;
    ASSERT_TRUE(float_build_named(short_name).has_value()) << short_name;
    EXPECT_EQ(float_build_named(short_name)->pair_loop, b.pair_loop) << short_name;
    EXPECT_NE(float_build_names().find(short_name), std::string::npos) << short_name;
  }
  EXPECT_FALSE(float_build_named("avx1024").has_value());
  EXPECT_FALSE(float_build_named("").has_value());
}

TEST(FloatBuilds, EveryBuildRunsTheFloatingBoxToTheSameLoadAndAnUnknownOneIsRefusedByName) {
  const Scene s = test::load_scene(
      "floating_box",
      {"/fluid/scheme=\"wcsph\"", "/resolution/precision=\"single\"", "/time/end=0.015"});
  struct Box {
    Eigen::Vector3d force;
    long steps;
    std::string pair_loop;
  };
  auto run = [&](const std::string& build) {
    RunOptions opt;
    opt.threads = 2;
    opt.float_build = build;
    Simulation sim(s, opt);
    while (!sim.done()) sim.step();
    EXPECT_FALSE(sim.state().unstable) << build;
    return Box{sim.state().body_force, sim.state().step, sim.state().pair_loop};
  };
  const Box ref = run("portable");
  ASSERT_EQ(ref.pair_loop, "single-portable");
  ASSERT_GT(ref.steps, 50);
  ASSERT_GT(ref.force.norm(), 0.5);
  for (const FloatBuild& b : every_build()) {
    const Box other = run(b.name);
    EXPECT_EQ(other.pair_loop, b.name);
    // Float round-off of a different summation order, carried through the steps.
    EXPECT_LT((other.force - ref.force).norm(), 1e-4 * ref.force.norm())
        << b.name << ": " << other.force.transpose() << " against " << ref.force.transpose();
  }
  RunOptions bad;
  bad.float_build = "avx1024";
  try {
    Simulation sim(s, bad);
    FAIL() << "an unknown build was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("float_build"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("avx1024"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shelter
