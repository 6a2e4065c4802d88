// The hard cases: scenes that break naive solvers, each in
// studies/hard_cases/, each with the outcome it must reach. Every run is stepped here so that the
// health invariants are checked at every step from the outside, not only by the solver's own
// health check: no fluid past a wall face or inside the hull, fluid mass accounted for
// (in = present + removed + left + leaked), an orthonormal attitude (the unit quaternion), no
// hull into a wall, and mechanical energy not above its start plus the work of the applied load;
// the density extremes are recorded (and bounded where a case knows its bound). After the run
// every series value and metric must be finite. docs/hard-cases.md has the figures.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "effects/checks/health_check.h"
#include "run/simulation.h"
#include "scene/hull_geometry.h"
#include "scene/mooring_layout.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shelter {
namespace {

Scene hard_case(const std::string& name, const std::vector<std::string>& overrides = {}) {
  nlohmann::json doc = read_json_file(std::string(SHELTER_HARD_CASES_DIR) + "/" + name + ".json");
  std::vector<Override> list;
  for (const auto& o : overrides) list.push_back(parse_override(o));
  apply_overrides(doc, list);
  return parse_scene(doc);
}

/// What the watcher saw over a whole run, step by step.
struct Watch {
  long steps = 0;
  std::size_t past_wall = 0;            // particle-steps beyond a wall face
  double deepest_past_wall = 0;         // how far (m)
  std::size_t inside_hull = 0;          // particle-steps inside the hull
  std::size_t over_deck_max = 0;        // most fluid particles above the deck's footprint at once
  long mass_mismatch = 0;               // steps where in != present + removed + left + leaked
  double rho_min = 1e300, rho_max = 0;  // density extremes / rho0 over every step
  double rotation_error = 0;            // max |R^T R - I| (a unit quaternion gives 0)
  double energy_excess = 0;             // max (E - E0 - W) / E_scale
  double x_max = -1e300;                // largest fluid x reached
  double hull_past_wall = 0;            // deepest a corner of the hull went past a wall face (m)
  /// The attitude at each sample the series took (time, rotation), to check the series' angles.
  std::vector<std::pair<double, Eigen::Matrix3d>> sampled_attitude;
};

struct Checked {
  RunResult result;
  Watch watch;
  double wall_s = 0;
  std::string scene;  // its name
};

/// Mechanical energy the run can account for: fluid kinetic + potential, and the shelter's
/// translational kinetic + potential (its rotational energy and the lines' elastic and element
/// energies are left out: all are >= 0, so E <= E0 + W must hold for this part as well).
double mechanical_energy(const Scene& s, const SimState& st) {
  const double z0 = s.domain.box.min[2];
  double e = HealthCheck::energy(st, z0);
  if (s.shelter && s.shelter->support != Support::Fixed)
    e += s.shelter->mass *
         (0.5 * st.body_velocity.squaredNorm() - st.g.z() * (st.body_cog.z() - z0));
  return e;
}

/// Threads per run: OMP_NUM_THREADS when it is set, else one. Results do not depend on the
/// count (bitwise, docs/solver.md), and on a shared machine OpenMP's barriers with more threads
/// than free cores cost far more than they gain: with load 6.7 on 2 cores the colliding columns
/// took 10.8 s on one thread and ran past 300 s on two (docs/hard-cases.md).
int test_threads() {
  return std::getenv("OMP_NUM_THREADS") ? omp_get_max_threads() : 1;
}

/// Runs a scene step by step, watching the invariants.
Checked run_checked(const Scene& s, int threads = test_threads()) {
  RunOptions opt;
  opt.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  Simulation sim(s, opt);
  Watch w;
  const SimState& st = sim.state();
  const bool has_hull = s.shelter.has_value();
  const bool moving_hull = has_hull && s.shelter->support != Support::Fixed;
  std::optional<HullGeometry> hull;
  if (has_hull) hull.emplace(s.shelter->hull);
  const double rho0 = s.fluid.density;
  const Eigen::Vector3d cog0 = st.body_cog;
  const Eigen::Vector3d applied(moving_hull ? s.shelter->applied_force[0] : 0.0,
                                moving_hull ? s.shelter->applied_force[1] : 0.0,
                                moving_hull ? s.shelter->applied_force[2] : 0.0);
  const double e0 = mechanical_energy(s, st);
  std::size_t samples = st.series.size();
  auto look = [&]() {
    const auto& f = st.fluid;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Eigen::Vector3d& p = f.pos[i];
      for (const Face& face : s.domain.walls) {
        const double depth = face.upper ? p[face.axis] - s.domain.box.max[face.axis]
                                        : s.domain.box.min[face.axis] - p[face.axis];
        if (depth > 0) {
          ++w.past_wall;
          w.deepest_past_wall = std::max(w.deepest_past_wall, depth);
        }
      }
      w.rho_min = std::min(w.rho_min, f.rho[i] / rho0);
      w.rho_max = std::max(w.rho_max, f.rho[i] / rho0);
      w.x_max = std::max(w.x_max, p.x());
    }
    if (hull) {
      const Hull& h = s.shelter->hull;
      const double reach = 0.5 * std::sqrt(h.length * h.length + h.breadth * h.breadth) + h.height;
      std::size_t over_deck = 0;
      for (std::size_t i = 0; i < f.size(); ++i) {
        if ((f.pos[i] - st.body_cog).squaredNorm() > reach * reach) continue;
        const Eigen::Vector3d local = st.body_rotation.transpose() * (f.pos[i] - st.body_origin);
        if (hull->signed_distance(local) < 0) ++w.inside_hull;
        if (local.z() > h.height && std::abs(local.x()) < 0.5 * h.length &&
            std::abs(local.y()) < 0.5 * h.breadth)
          ++over_deck;
      }
      w.over_deck_max = std::max(w.over_deck_max, over_deck);
      // The corners of the hull's side profile, across the breadth, against every wall face.
      for (const double z : {0.0, h.height})
        for (const double x : {hull->bow_x(z), hull->stern_x(z)})
          for (const double y : {-0.5 * h.breadth, 0.5 * h.breadth}) {
            const Eigen::Vector3d corner =
                st.body_origin + st.body_rotation * Eigen::Vector3d(x, y, z);
            for (const Face& face : s.domain.walls)
              w.hull_past_wall = std::max(
                  w.hull_past_wall, face.upper ? corner[face.axis] - s.domain.box.max[face.axis]
                                               : s.domain.box.min[face.axis] - corner[face.axis]);
          }
      const Eigen::Matrix3d r = st.body_rotation;
      w.rotation_error =
          std::max(w.rotation_error,
                   (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff());
    }
    if (f.size() + st.removed_by_outflow + st.left_domain + st.leaked != st.initial_fluid)
      ++w.mass_mismatch;
    const double work = applied.dot(st.body_cog - cog0);
    const double scale = std::max({std::abs(e0), std::abs(work), 1e-12});
    w.energy_excess = std::max(w.energy_excess, (mechanical_energy(s, st) - e0 - work) / scale);
    if (st.series.size() > samples) {
      samples = st.series.size();
      w.sampled_attitude.emplace_back(st.t, st.body_rotation);
    }
  };
  look();
  RunResult r;
  bool finished = false;
  while (!sim.done()) {
    sim.step();
    ++w.steps;
    look();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (wall > s.time.max_wall_s) {
      r = sim.finish(RunStatus::Timeout, "wall-time budget spent");
      finished = true;
      break;
    }
  }
  if (!finished) r = sim.finish();
  Checked c{std::move(r), std::move(w), 0, s.name};
  c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

/// Every series value and every metric is a finite number.
void expect_finite_outputs(const RunResult& r) {
  std::size_t bad = 0;
  std::string first;
  for (const auto& row : r.series)
    for (std::size_t c = 0; c < row.size(); ++c)
      if (!std::isfinite(row[c])) {
        if (bad++ == 0) first = r.series_names[c] + " at t = " + std::to_string(row[0]);
      }
  EXPECT_EQ(bad, 0u) << "non-finite series values, the first " << first;
  for (const auto& [name, v] : r.metrics) EXPECT_TRUE(std::isfinite(v)) << "metric " << name;
  ASSERT_FALSE(r.series.empty());
  for (const auto& row : r.series) ASSERT_EQ(row.size(), r.series_names.size());
}

/// The invariants every hard case must keep, whatever its outcome.
void expect_healthy(const Checked& c, double energy_tolerance) {
  const RunResult& r = c.result;
  const Watch& w = c.watch;
  char density[64] = "no fluid";
  if (w.rho_min <= w.rho_max)
    std::snprintf(density, sizeof density, "[%.4f, %.4f]", w.rho_min, w.rho_max);
  std::printf(
      "  health (%s, %ld steps): energy above E0 + W by %.3g of E0 at most, |R^T R - I| %.2g, "
      "rho/rho0 in %s, %zu particle-steps past a wall, %zu inside the hull, hull %.2g m into a "
      "wall, %ld mass mismatches\n",
      c.scene.c_str(), w.steps, w.energy_excess, w.rotation_error, density, w.past_wall,
      w.inside_hull, w.hull_past_wall, w.mass_mismatch);
  expect_finite_outputs(r);
  EXPECT_EQ(w.mass_mismatch, 0) << "steps where the fluid particles did not add up";
  EXPECT_EQ(r.particles.fluid_final + r.particles.removed_by_outflow + r.particles.left_domain +
                r.particles.leaked,
            r.particles.fluid);
  EXPECT_LT(w.rotation_error, 1e-9) << "the attitude is not a rotation (quaternion norm)";
  EXPECT_LT(w.energy_excess, energy_tolerance)
      << "mechanical energy grew beyond its start and the work done on the system";
}

void expect_contained(const Checked& c) {
  EXPECT_EQ(c.watch.past_wall, 0u) << "deepest " << c.watch.deepest_past_wall << " m";
  // The keel's pad compresses by micrometres at rest and a fraction of a millimetre on landing;
  // a hull whose edge or deck meets the floor, or whose side meets a wall, must not go further.
  EXPECT_LT(c.watch.hull_past_wall, 1e-3) << "the hull went into a wall or the floor";
  EXPECT_EQ(c.watch.inside_hull, 0u);
  EXPECT_EQ(c.result.particles.leaked, 0u);
}

std::vector<double> column(const RunResult& r, const std::string& name) {
  return test::series_column(r.series_names, r.series, name);
}

/// Mean of v over the samples with t >= t0.
double mean_from(const RunResult& r, const std::string& name, double t0) {
  return test::mean_after(column(r, "t"), column(r, name), t0);
}

Eigen::Matrix3d from_roll_pitch_yaw_deg(double roll, double pitch, double yaw) {
  const double k = M_PI / 180.0;
  return (Eigen::AngleAxisd(yaw * k, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch * k, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll * k, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The solver's health invariants allow its energy to grow by 10% (HealthCheck::kEnergyGrowth)
// before it calls a run unstable; the hard cases ask for more: the water's elastic energy, which
// E leaves out, is of order (u / c0)^2 ~ 1% of its kinetic energy (c0 = 10 u_max), so E may sit
// above E0 + W by at most that.
constexpr double kEnergyTolerance = 0.01;

/// How one mooring line's fairlead tension follows k x its stretch (the chord from its fairlead,
/// placed by the series' pose of the hull, to its anchor, minus the line's length).
struct LineFit {
  double slope = 0;    // least-squares T / (k stretch) over the taut samples
  int taut = 0;        // samples where both exceed the threshold
  double largest = 0;  // largest tension over the samples from t_from
};

std::vector<LineFit> tension_against_stretch(const Scene& s, const RunResult& r, double threshold,
                                             double t_from) {
  const auto t = column(r, "t"), x = column(r, "x"), y = column(r, "y"), z = column(r, "z");
  const auto roll = column(r, "roll"), pitch = column(r, "pitch"), yaw = column(r, "yaw");
  const Eigen::Vector3d cog_local = HullGeometry(s.shelter->hull).centroid();
  const double k = s.mooring->stiffness;
  std::vector<LineFit> fits;
  const auto lines = mooring_anchorages(s);
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const auto tension = column(r, "tension_" + std::to_string(l + 1));
    double num = 0, den = 0;
    LineFit fit;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < t_from) continue;
      const Eigen::Vector3d fairlead =
          Eigen::Vector3d(x[i], y[i], z[i]) +
          from_roll_pitch_yaw_deg(roll[i], pitch[i], yaw[i]) * (lines[l].fairlead_body - cog_local);
      const double spring = k * ((fairlead - lines[l].anchor).norm() - s.mooring->line_length);
      fit.largest = std::max(fit.largest, tension[i]);
      if (spring > threshold && tension[i] > threshold) {
        num += tension[i] * spring;
        den += spring * spring;
        ++fit.taut;
      }
    }
    fit.slope = den > 0 ? num / den : 0;
    fits.push_back(fit);
  }
  return fits;
}

double substeps_per_step(const RunResult& r) {
  return r.metrics.at("solid_substeps") / r.steps;
}

// 1. Stiff mooring: the solid sub-step follows the stiffest line; tension = k x stretch. In air
// (exact: a steady pull on four straight lines) at 1, 100 and 1000 times the seed's stiffness.
TEST(HardCases, StiffMooringAdaptsItsSubStepAndItsTensionFollowsTheStretch) {
  struct Trial {
    double factor;
    Checked run;
  };
  std::vector<Trial> trials;
  for (double factor : {1.0, 100.0, 1000.0}) {
    const double k = 298.0 * factor, pull = 1.192 * factor;
    trials.push_back(
        {factor, run_checked(hard_case("stiff_mooring",
                                       {"/mooring/stiffness=" + std::to_string(k),
                                        "/shelter/applied_force/1=" + std::to_string(pull)}))});
  }
  const double per_step_base = substeps_per_step(trials[0].run.result);
  for (const Trial& tr : trials) {
    const RunResult& r = tr.run.result;
    ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
    expect_healthy(tr.run, kEnergyTolerance);
    const double k = 298.0 * tr.factor, pull = 1.192 * tr.factor;
    const Scene s = hard_case("stiff_mooring", {"/mooring/stiffness=" + std::to_string(k)});
    const double per_step = substeps_per_step(r);
    const double t_from = s.time.end - 0.1;
    const auto fits = tension_against_stretch(s, r, 0.05 * pull, t_from);
    const double sway = mean_from(r, "y", t_from) - column(r, "y").front();
    std::printf(
        "stiff mooring in air x%.0f: %.1f solid sub-steps per step (x%.2f the seed's; sqrt(k "
        "ratio) %.2f), sway %.6f m (F/k %.6f), T/(k stretch) lines 1, 3: %.4f %.4f, largest "
        "tension of lines 2, 4: %.3g N %.3g N, %.2f s\n",
        tr.factor, per_step, per_step / per_step_base, std::sqrt(tr.factor), sway, pull / k,
        fits[0].slope, fits[2].slope, fits[1].largest, fits[3].largest, tr.run.wall_s);
    if (tr.factor > 1) {
      EXPECT_GT(per_step / per_step_base, 0.8 * std::sqrt(tr.factor));   // the sub-step shrank
      EXPECT_LT(per_step / per_step_base, 1.25 * std::sqrt(tr.factor));  // and no further
    }
    // The -y lines (1 and 3) carry the pull, stretched; the +y lines go slack.
    for (int l : {0, 2}) {
      EXPECT_GT(fits[l].taut, 50);
      EXPECT_NEAR(fits[l].slope, 1.0, 0.03);
    }
    for (int l : {1, 3}) EXPECT_LT(fits[l].largest, 0.01 * fits[0].largest);  // slack: no tension
    // The linear spring system's sway F / k, over the last 0.1 s: several periods of the stiff
    // lines (15 ms at x1000), less than one of the seed's (0.47 s), so not checked there. The
    // stiffening of the lines' geometry (their angle and tension grow with the sway) takes 3-4%.
    if (tr.factor > 1) {
      EXPECT_NEAR(sway / (pull / k), 1.0, 0.05);
    }
  }
}

// 1, in the bore: the moored quick preset on lines 100 and 1000 times the seed's stiffness. The
// hull chatters on the stiff lines (taut and slack within milliseconds), the hard part.
TEST(HardCases, StiffMooringInTheBoreStaysStableAndItsTensionFollowsTheStretch) {
  const Scene s1000 = hard_case("stiff_mooring_bore");
  const Scene s100 = hard_case("stiff_mooring_bore", {"/mooring/stiffness=29800"});
  const Checked stiffest = run_checked(s1000), stiff = run_checked(s100);
  for (const auto& [s, c] : {std::pair{&s100, &stiff}, std::pair{&s1000, &stiffest}}) {
    const RunResult& r = c->result;
    ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
    expect_healthy(*c, kEnergyTolerance);
    expect_contained(*c);
    // Taut samples: both the tension and k x stretch above 5 N (the bore's load is tens of N);
    // the series' tension is the mean over a fluid step, its stretch that of the step's end.
    const auto fits = tension_against_stretch(*s, r, 5.0, 0.0);
    std::printf(
        "stiff mooring in the bore, k = %.0f N/m: %.1f sub-steps per step, tension_max %.2f N, "
        "T/(k stretch) lines 1-4: %.4f (%d) %.4f (%d) %.4f (%d) %.4f (%d) over (taut samples), "
        "%.2f s\n",
        s->mooring->stiffness, substeps_per_step(r), r.metrics.at("tension_max"), fits[0].slope,
        fits[0].taut, fits[1].slope, fits[1].taut, fits[2].slope, fits[2].taut, fits[3].slope,
        fits[3].taut, c->wall_s);
    EXPECT_EQ(r.metrics.at("lines_broken"), 0);
    for (int l : {0, 1}) EXPECT_GT(fits[l].taut, 20);  // the bow lines held the hull
    for (const LineFit& f : fits)
      if (f.taut >= 20) {
        EXPECT_NEAR(f.slope, 1.0, 0.05);
      }
  }
  const double ratio = substeps_per_step(stiffest.result) / substeps_per_step(stiff.result);
  EXPECT_GT(ratio, 0.8 * std::sqrt(10.0));  // the sub-step follows sqrt(k) in the water too
  EXPECT_LT(ratio, 1.25 * std::sqrt(10.0));
}

// 2. A bore three times the hull's height overtops it.
TEST(HardCases, ABoreThreeTimesTheHullsHeightOvertopsItWithoutFluidInsideOrThroughAWall) {
  const Scene s = hard_case("overtopping_bore");
  const Checked c = run_checked(s);
  const RunResult& r = c.result;
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  expect_healthy(c, kEnergyTolerance);
  expect_contained(c);
  const double d = s.shelter->hull.height;
  std::printf(
      "overtopping: h2 %.4f m = %.2f hull heights, up to %zu particles over the deck at once, "
      "fx_max %.2f N, %zu fluid particles left, %.2f s\n",
      r.metrics.at("h2"), r.metrics.at("h2") / d, c.watch.over_deck_max, r.metrics.at("fx_max"),
      r.particles.removed_by_outflow + r.particles.left_domain, c.wall_s);
  EXPECT_GT(r.metrics.at("h2"), 2.5 * d);  // the incident bore is about three hull heights
  EXPECT_GT(c.watch.over_deck_max, 10u);   // and the water went over the deck
}

// 3. A light shelter rolled past 90 degrees by the bore.
TEST(HardCases, ALightShelterRolledPastNinetyDegreesKeepsAUnitQuaternionAndTrueAngles) {
  const Scene s = hard_case("light_shelter_capsize");
  const Checked c = run_checked(s);
  const RunResult& r = c.result;
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  expect_healthy(c, kEnergyTolerance);
  expect_contained(c);
  const Hull& h = s.shelter->hull;
  const double density = s.shelter->mass / (h.length * h.breadth * h.height);
  // The series' roll, pitch and yaw must give back the attitude the body had at each sample (a
  // gimbal artefact would not), and consecutive samples may differ only by a physical rotation.
  const auto t = column(r, "t");
  const auto roll = column(r, "roll"), pitch = column(r, "pitch"), yaw = column(r, "yaw");
  ASSERT_EQ(c.watch.sampled_attitude.size() + 1, t.size());
  double mismatch = 0, largest_jump = 0;
  Eigen::Matrix3d before = from_roll_pitch_yaw_deg(roll[0], pitch[0], yaw[0]);
  for (std::size_t i = 1; i < t.size(); ++i) {
    const auto& [ts, truth] = c.watch.sampled_attitude[i - 1];
    EXPECT_EQ(ts, t[i]);
    const Eigen::Matrix3d now = from_roll_pitch_yaw_deg(roll[i], pitch[i], yaw[i]);
    mismatch =
        std::max(mismatch, Eigen::AngleAxisd(Eigen::Matrix3d(truth.transpose() * now)).angle());
    largest_jump = std::max(largest_jump,
                            Eigen::AngleAxisd(Eigen::Matrix3d(before.transpose() * now)).angle());
    before = now;
  }
  std::printf(
      "light shelter (%.0f kg/m^3): roll_max %.1f deg, pitch_max %.1f deg, attitude from the "
      "series off by %.2g rad at most, largest rotation between samples %.2f deg, |R^T R - I| "
      "%.2g, %.2f s\n",
      density, r.metrics.at("roll_max_deg"), r.metrics.at("pitch_max_deg"), mismatch,
      largest_jump * 180 / M_PI, c.watch.rotation_error, c.wall_s);
  EXPECT_NEAR(density, 200.0, 1.0);
  EXPECT_GT(r.metrics.at("roll_max_deg"), 90.0);  // it rolled past 90 degrees
  EXPECT_LT(mismatch, 1e-6);                      // the angles are the attitude, no artefact
  EXPECT_LT(largest_jump, 20.0 * M_PI / 180.0);   // and the series is continuous
}

// 4. Snap loads: slack lines that go taut at speed; the peak does not depend on the step.
TEST(HardCases, ASnapLoadsPeakTensionMovesLessThanTenPercentWhenTheTimeStepIsHalved) {
  const Checked coarse = run_checked(hard_case("snap_load"));
  const Checked fine = run_checked(hard_case("snap_load", {"/resolution/cfl=0.1"}));
  for (const Checked* c : {&coarse, &fine}) {
    ASSERT_EQ(c->result.status, RunStatus::Ok) << c->result.reason;
    expect_healthy(*c, kEnergyTolerance);
    expect_contained(*c);
  }
  const double t1 = coarse.result.metrics.at("tension_max"),
               t2 = fine.result.metrics.at("tension_max");
  // Slack, the lines carry nothing until the hull has drifted 0.3 x 0.2 m: taut at speed.
  const auto tension = column(coarse.result, "tension_1");
  const auto t = column(coarse.result, "t");
  double slack_until = 0;
  for (std::size_t i = 0; i < t.size() && tension[i] < 0.05 * t1; ++i) slack_until = t[i];
  std::printf(
      "snap load: tension_max %.3f N at CFL 0.2 (%ld steps), %.3f N at CFL 0.1 (%ld steps), "
      "%+.1f%%; lines slack until t = %.3f s; %.2f s + %.2f s\n",
      t1, coarse.result.steps, t2, fine.result.steps, 100 * (t2 / t1 - 1), slack_until,
      coarse.wall_s, fine.wall_s);
  EXPECT_GT(fine.result.steps, 1.8 * coarse.result.steps);  // the step was halved
  EXPECT_GT(slack_until, 0.2);                              // the lines started slack
  EXPECT_GT(t1, 1.0);                                       // and were snapped taut
  EXPECT_LT(std::abs(t2 / t1 - 1), 0.10);
}

// 5. A line that breaks mid-run.
TEST(HardCases, ALineThatBreaksMidRunLetsTheShelterDrift) {
  const Scene s = hard_case("line_break");
  const Checked c = run_checked(s);
  const RunResult& r = c.result;
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  expect_healthy(c, kEnergyTolerance);
  expect_contained(c);
  const auto t = column(r, "t"), x = column(r, "x"), tension = column(r, "tension_1");
  const double breaking =
      *s.mooring->breaking_strain * s.mooring->stiffness * s.mooring->line_length;
  // The break: the last sample with a tension above half the breaking load.
  std::size_t at = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (tension[i] > 0.5 * breaking) at = i;
  std::printf(
      "line break: lines_broken %.0f, tension peak %.3f N (breaking load %.3f N), broke at t = "
      "%.3f s, the hull drifted %.4f m after it, %.2f s\n",
      r.metrics.at("lines_broken"), r.metrics.at("tension_max"), breaking, t[at], x.back() - x[at],
      c.wall_s);
  EXPECT_EQ(r.metrics.at("lines_broken"), 1.0);
  EXPECT_GT(t[at], 0.2);  // mid-run: after the bore arrived, not at the start
  EXPECT_LT(t[at], s.time.end - 0.2);
  // Broken for good: what the line carries afterwards is the weight and drag of the piece left
  // on the hull, a few hundredths of a newton. Which bond breaks, and so how long that piece is,
  // changes with the last bits of the arithmetic. Were the line still holding, the drift past the
  // break would stretch it by far more than its breaking strain and load it past 8.9 N.
  // A sample is the mean over its output interval; the one after `at` may still hold the break.
  double after = 0;
  for (std::size_t i = at + 2; i < t.size(); ++i) after = std::max(after, tension[i]);
  std::printf("line break: at most %.4f N on the line after the break\n", after);
  EXPECT_LT(after, 0.05 * breaking);
  EXPECT_GT(x.back() - x[at], 0.05);  // and the shelter drifted on
}

// 6. Particles thrown at 20 m/s at a wall and at the hull.
TEST(HardCases, ParticlesThrownAtTwentyMetresPerSecondCrossNeitherAWallNorTheHull) {
  const Scene s = hard_case("fast_jets");
  const Checked c = run_checked(s);
  const RunResult& r = c.result;
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  expect_healthy(c, kEnergyTolerance);
  expect_contained(c);
  std::printf(
      "fast jets: c0 %.0f m/s, dt %.3g..%.3g s, fx_max on the hull %.1f N, fluid reached x = "
      "%.4f m (wall at %.2f), %zu wall-contact corrections, %zu left the domain, %.2f s\n",
      r.sound_speed, r.dt_min, r.dt_max, r.metrics.at("fx_max"), c.watch.x_max, s.domain.box.max[0],
      r.particles.wall_contact_corrections, r.particles.left_domain, c.wall_s);
  EXPECT_NEAR(r.sound_speed, 200.0, 1e-9);                          // 10 x the thrown speed
  EXPECT_GT(c.watch.x_max, s.domain.box.max[0] - s.resolution.dp);  // the jet reached the wall
  // and struck the hull: the momentum flux of the jet, rho A v^2 = 480 N, while it lasts.
  EXPECT_GT(r.metrics.at("fx_max"), 100.0);
  // Its impulse on the hull: the jet's momentum m v when the hull turns it square to its path,
  // up to 2 m v when it turns it fully back.
  const Box& jet = s.fluid.columns[0];
  const double momentum = s.fluid.density * (jet.max[0] - jet.min[0]) * (jet.max[1] - jet.min[1]) *
                          (jet.max[2] - jet.min[2]) * s.fluid.columns[0].velocity[0];
  std::printf("fast jets: impulse on the hull %.3f N s, the jet's momentum %.3f N s\n",
              r.metrics.at("fx_impulse_ns"), momentum);
  EXPECT_GT(r.metrics.at("fx_impulse_ns"), 0.7 * momentum);
  EXPECT_LT(r.metrics.at("fx_impulse_ns"), 2.0 * momentum);
}

// 7. Two water columns colliding head on.
TEST(HardCases, TwoColumnsCollidingHeadOnKeepTheDensityWithinAFewPercent) {
  const Checked c = run_checked(hard_case("colliding_columns"));
  const RunResult& r = c.result;
  ASSERT_EQ(r.status, RunStatus::Ok) << r.reason;
  expect_healthy(c, kEnergyTolerance);
  expect_contained(c);
  const auto p = column(r, "p_middle");
  double p_max = 0;
  for (double v : p) p_max = std::max(p_max, v);
  std::printf(
      "colliding columns: rho/rho0 in [%.4f, %.4f] over every step, peak pressure in the middle "
      "%.0f Pa (hydrostatic of the columns %.0f Pa), %.2f s\n",
      c.watch.rho_min, c.watch.rho_max, p_max, 1000 * 9.81 * 0.15, c.wall_s);
  // Two fronts that meet head on, each at most at the dam-break front speed u = 2 sqrt(g H)
  // (Ritter 1892), are stopped by a pressure of at most rho0 c0 u (Joukowsky's water hammer),
  // which the linearised Tait equation turns into |rho / rho0 - 1| <= u / c0 (0.14 here); the
  // rarefaction that follows is bounded alike. The solver's own band [0.5, 1.5] is far wider.
  const Scene s = hard_case("colliding_columns");
  const double u = 2 * std::sqrt(s.fluid.gravity * 0.15), bound = u / r.sound_speed;
  std::printf("colliding columns: Joukowsky bound |rho/rho0 - 1| <= u / c0 = %.4f\n", bound);
  EXPECT_GT(c.watch.rho_min, 1 - bound);
  EXPECT_LT(c.watch.rho_max, 1 + bound);
  EXPECT_GT(p_max, 1000 * 9.81 * 0.15);  // the collision piles water above the columns' height
}

// 8. A hull against a side wall, mostly out of the water: held fixed, and free.
TEST(HardCases, AHullAgainstASideWallAndMostlyOutOfTheWaterKeepsTheWaterOut) {
  const Scene s = hard_case("hull_at_side_wall");
  const Checked free = run_checked(s);
  const Checked fixed = run_checked(hard_case("hull_at_side_wall", {"/shelter/support=\"fixed\""}));
  for (const Checked* c : {&free, &fixed}) {
    ASSERT_EQ(c->result.status, RunStatus::Ok) << c->result.reason;
    expect_healthy(*c, kEnergyTolerance);
    expect_contained(*c);
    EXPECT_GT(c->result.metrics.at("fx_max"), 1.0);  // the bore loaded it
  }
  const auto y = column(free.result, "y");
  double y_min = 1e300;
  for (double v : y) y_min = std::min(y_min, v);
  std::printf(
      "hull at the side wall: fixed fx_max %.2f N, fx_mean %.2f N, h2 %.4f m (%.2f s); free: "
      "centre y from %.4f m down to %.4f m (half breadth %.3f m), the hull %.2g m past a wall at "
      "most, x drift %.4f m, roll_max %.2f deg (%.2f s)\n",
      fixed.result.metrics.at("fx_max"), fixed.result.metrics.at("fx_mean"),
      fixed.result.metrics.at("h2"), fixed.wall_s, y.front(), y_min, 0.5 * s.shelter->hull.breadth,
      free.watch.hull_past_wall, column(free.result, "x").back() - column(free.result, "x").front(),
      free.result.metrics.at("roll_max_deg"), free.wall_s);
}

// 9. The largest CFL and the coarsest dp the scene accepts.
TEST(HardCases, TheLargestCflAndCoarsestSpacingEndOkOrUnstableWithAReason) {
  const Scene s = hard_case("coarse_cfl_max");
  for (const double dp : {0.1, 0.05}) {
    const Checked c =
        run_checked(hard_case("coarse_cfl_max", {"/resolution/dp=" + std::to_string(dp)}));
    const RunResult& r = c.result;
    std::printf("coarsest dp %.2f at CFL 0.5: %zu fluid particles, %s%s%s, %ld steps, %.2f s\n", dp,
                r.particles.fluid, status_name(r.status).c_str(), r.reason.empty() ? "" : ": ",
                r.reason.c_str(), r.steps, c.wall_s);
    EXPECT_GT(r.particles.fluid, 0u);
    ASSERT_TRUE(r.status == RunStatus::Ok || r.status == RunStatus::Unstable) << r.reason;
    expect_finite_outputs(r);
    EXPECT_EQ(c.watch.mass_mismatch, 0);
    if (r.status == RunStatus::Unstable) {
      ASSERT_TRUE(r.instability.has_value());
      EXPECT_NE(r.reason.find("step " + std::to_string(r.instability->step)), std::string::npos);
    } else {
      EXPECT_NEAR(r.sim_time, s.time.end, 1e-9);
      expect_healthy(c, kEnergyTolerance);
    }
    EXPECT_LT(c.wall_s, s.time.max_wall_s);  // no hang
  }
}

// 10. Past the stable time step: the run must go unstable and say where.
TEST(HardCases, ATimeStepPastTheStableOneIsDetectedWithinAFewStepsAndReported) {
  const Scene s = hard_case("unstable_fixed_dt");
  const Checked c = run_checked(s);
  const RunResult& r = c.result;
  std::printf("fixed dt %.3g s (stable %.3g s): %s at step %ld: %s\n", *s.resolution.fixed_dt,
              0.2 * smoothing_length(s) / r.sound_speed, status_name(r.status).c_str(),
              r.instability ? r.instability->step : -1L, r.reason.c_str());
  ASSERT_EQ(r.status, RunStatus::Unstable);
  ASSERT_TRUE(r.instability.has_value());
  EXPECT_LE(r.instability->step, 10);  // within a few steps
  EXPECT_GT(*s.resolution.fixed_dt, 5 * 0.2 * smoothing_length(s) / r.sound_speed);
  // The reason names the step, the time, the field and the particle.
  EXPECT_NE(r.reason.find("step " + std::to_string(r.instability->step)), std::string::npos);
  EXPECT_NE(r.reason.find("t = "), std::string::npos);
  const bool field = r.reason.find("density") != std::string::npos ||
                     r.reason.find("velocity") != std::string::npos ||
                     r.reason.find("acceleration") != std::string::npos ||
                     r.reason.find("position") != std::string::npos;
  EXPECT_TRUE(field) << r.reason;
  EXPECT_NE(r.reason.find("fluid particle "), std::string::npos) << r.reason;
  // A partial series that ends at the failure: the last sample lies before it, within one
  // output interval (and one step), and every value in it is finite.
  expect_finite_outputs(r);
  const double last = r.series.back()[0];
  EXPECT_LE(last, r.instability->time + 1e-12);
  EXPECT_GE(last, r.instability->time - s.time.output_every - *s.resolution.fixed_dt - 1e-12);
  EXPECT_LT(r.sim_time, s.time.end);
}

// The expert override and the thrown columns are scene fields: checked by path, and left out of
// the resolved scene (and its hash) when unset, so every stored trial keeps its hash.
TEST(HardCases, TheNewSceneFieldsAreValidatedAndLeaveOldHashesAlone) {
  nlohmann::json doc =
      read_json_file(std::string(SHELTER_HARD_CASES_DIR) + "/unstable_fixed_dt.json");
  doc["resolution"]["fixed_dt"] = -1.0;
  try {
    parse_scene(doc);
    ADD_FAILURE() << "a negative fixed_dt was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/resolution/fixed_dt"), std::string::npos) << e.what();
  }
  doc["resolution"].erase("fixed_dt");
  const Scene plain = parse_scene(doc);
  doc["resolution"]["fixed_dt"] = nullptr;
  doc["fluid"]["columns"][0]["velocity"] = {0, 0, 0};
  EXPECT_EQ(parse_scene(doc).hash, plain.hash);
  doc["fluid"]["columns"][0]["velocity"] = {1, 0, 0};
  doc["resolution"]["fixed_dt"] = 1e-4;
  const Scene thrown = parse_scene(doc);
  EXPECT_NE(thrown.hash, plain.hash);
  EXPECT_EQ(thrown.fluid.columns[0].velocity[0], 1.0);
  EXPECT_EQ(*thrown.resolution.fixed_dt, 1e-4);
  EXPECT_EQ(parse_scene(scene_to_json(thrown)).hash, thrown.hash);  // the fields round-trip
  doc["fluid"]["columns"][0]["velocity"] = {1, 0};
  EXPECT_THROW(parse_scene(doc), std::exception);
}

}  // namespace
}  // namespace shelter
