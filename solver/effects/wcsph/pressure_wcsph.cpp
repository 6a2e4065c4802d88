#include "effects/wcsph/pressure_wcsph.h"

#include <algorithm>
#include <cmath>

#include "core/pair_formulas.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> PressureWcsph::access() const {
  using namespace field;
  // PreForce: p from rho, and 1/rho (double) or the float copy (single) in the sorted order.
  StageAccess pre{kStagePreForce, {kFluidRho, kFluidGrid}, {kFluidP}, {}};
  StageAccess force{kStageForce, {kFluidGrid, kWallPos}, {kFluidAcc, kFluidDrho}, {}};
  if (hull_reaction_ && terms_.body) force.writes.push_back(kFluidHullAcc);
  if (single_) {
    pre.reads.insert(pre.reads.end(), {kFluidPos, kFluidVel});
    pre.writes.push_back(kFluidF32);
    force.reads.insert(force.reads.end(), {kFluidF32, kWallF32});
    if (terms_.body) force.reads.insert(force.reads.end(), {kBodyPos, kBodyF32});
  } else {
    force.reads.insert(force.reads.end(),
                       {kFluidPos, kFluidVel, kFluidRho, kFluidP, kWallP, kWallRho});
    if (terms_.no_slip && (terms_.alpha > 0 || terms_.nu > 0)) force.reads.push_back(kWallVel);
    if (terms_.body)
      force.reads.insert(force.reads.end(), {kBodyPos, kBodyMotion, kBodyP, kBodyRho});
  }
  return {pre, force};
}

namespace {

/// A lane of one double: the pair terms of core/pair_formulas.h evaluated in double, one pair
/// at a time.
using LaneDouble = LaneOne<double>;

using Constants = LaneConstants<LaneDouble>;

/// One neighbour's packed fields in double, for fluid_hits.
struct PackedPair {
  const double* packed;  ///< kPackedFields values
};

/// One boundary neighbour's fields in double, for boundary_hits (each array of one).
struct BoundaryPair {
  double x, y, z, p, rel, inv_rho, vx, vy, vz, mx, my, mz;
};

/// boundary_hits' view of a BoundaryPair.
struct BoundaryPairArrays {
  const double *x, *y, *z, *p, *rel, *inv_rho, *vx, *vy, *vz, *mx, *my, *mz;
  explicit BoundaryPairArrays(const BoundaryPair& b)
      : x(&b.x),
        y(&b.y),
        z(&b.z),
        p(&b.p),
        rel(&b.rel),
        inv_rho(&b.inv_rho),
        vx(&b.vx),
        vy(&b.vy),
        vz(&b.vz),
        mx(&b.mx),
        my(&b.my),
        mz(&b.mz) {}
};

constexpr std::uint32_t kFirst = 0;  // the one pair of a PackedPair or BoundaryPair

/// A fluid particle as the pair terms see it: at the origin of the separations, which the
/// neighbours carry as -r (so that r = 0 - (-r) exactly).
Self<LaneDouble> self_of(const Eigen::Vector3d& vi, double pi, double rel, double inv_rhoi) {
  Self<LaneDouble> me(0.0);
  me.vx = vi.x();
  me.vy = vi.y();
  me.vz = vi.z();
  me.p = pi;
  // A boundary cannot pull on the water: tension in the fluid does not draw it into a wall.
  me.p_wall = std::max(pi, 0.0);
  me.rel = rel;
  me.inv_rho = inv_rhoi;
  return me;
}

/// One fluid particle against one set of boundary particles (walls or the hull, Adami et al.
/// 2012): adds their terms, without the boundary's particle mass, to s.
template <bool kNoSlip, bool kArtificial, bool kLaminar, bool kMoving>
inline void boundary_terms(const WallParticles& w, const CellGrid& grid,
                           const std::vector<double>& inv_rho_w, const Constants& c, double radius,
                           double rho0, const Eigen::Vector3d& xi, const Self<LaneDouble>& me,
                           Sums<LaneDouble>& s) {
  grid.for_each_near(xi, radius, w.pos, [&](std::uint32_t j, const Eigen::Vector3d& r, double) {
    BoundaryPair b{};
    b.x = -r.x();
    b.y = -r.y();
    b.z = -r.z();
    b.p = w.p[j];
    b.rel = w.rho[j] - rho0;
    b.inv_rho = inv_rho_w[j];
    if constexpr (kNoSlip) {
      b.vx = w.vel[j].x();
      b.vy = w.vel[j].y();
      b.vz = w.vel[j].z();
    }
    if constexpr (kMoving) {
      b.mx = w.motion[j].x();
      b.my = w.motion[j].y();
      b.mz = w.motion[j].z();
    }
    boundary_hits<LaneDouble, kNoSlip, kArtificial, kLaminar, kMoving>(BoundaryPairArrays(b),
                                                                       &kFirst, 1, me, c, s);
  });
}

/// The fluid pair loop with the optional terms chosen at compile time. Particle masses are
/// uniform, so sums are taken without them and scaled once per particle.
template <bool kDiffusion, bool kArtificial, bool kLaminar, bool kNoSlip, bool kBody>
void pair_loop(SimState& st, const PairTerms& terms, const std::vector<double>& inv_rho,
               const std::vector<double>& inv_rho_wall, const std::vector<double>& inv_rho_body) {
  FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const double h = k.h(), radius = k.support();
  const double c0 = st.eos.c0(), rho0 = st.eos.rho0();
  const Constants c(h, k.gradient_over_r(0.0), terms.alpha, c0, rho0, -st.g.z());
  const double visc4 = 4.0 * terms.nu;
  const double m = f.mass;
  const double diff_coef = 2.0 * terms.delta * h * c0;
  const Eigen::Vector3d g = st.g;
  const long n = static_cast<long>(f.size());
  double* hull_acc = st.fluid_hull_acc.empty() ? nullptr : st.fluid_hull_acc.data();
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d xi = f.pos[i], vi = f.vel[i];
    const Self<LaneDouble> me = self_of(vi, f.p[i], f.rho[i] - rho0, inv_rho[i]);
    Sums<LaneDouble> sf(0.0), sw(0.0), sb(0.0);
    st.fluid_grid.for_each_near(
        xi, radius, f.pos, [&](std::uint32_t j, const Eigen::Vector3d& r, double) {
          if (j == static_cast<std::uint32_t>(i)) return;
          const double q[kPackedFields] = {-r.x(),       -r.y(),         -r.z(),
                                           f.p[j],       f.vel[j].x(),   f.vel[j].y(),
                                           f.vel[j].z(), f.rho[j] - rho0};
          fluid_hits<LaneDouble, kDiffusion, kArtificial, kLaminar>(PackedPair{q}, &kFirst, 1, me,
                                                                    c, sf);
        });
    Eigen::Vector3d acc = m * Eigen::Vector3d(sf.ax, sf.ay, sf.az);
    double drho = m * sf.drho;
    if constexpr (kLaminar) acc += (m * visc4) * Eigen::Vector3d(sf.vx, sf.vy, sf.vz);
    if constexpr (kDiffusion) drho += diff_coef * m * sf.diff;
    boundary_terms<kNoSlip, kArtificial, kLaminar, false>(st.wall, st.wall_grid, inv_rho_wall, c,
                                                          radius, rho0, xi, me, sw);
    acc += st.wall.mass * Eigen::Vector3d(sw.ax, sw.ay, sw.az);
    if constexpr (kNoSlip && kLaminar)
      acc += (st.wall.mass * visc4) * Eigen::Vector3d(sw.vx, sw.vy, sw.vz);
    drho += st.wall.mass * sw.drho;
    if constexpr (kBody) {  // the hull: free slip
      boundary_terms<false, kArtificial, kLaminar, true>(st.body, st.body_grid, inv_rho_body, c,
                                                         radius, rho0, xi, me, sb);
      const Eigen::Vector3d from_hull = st.body.mass * Eigen::Vector3d(sb.ax, sb.ay, sb.az);
      acc += from_hull;
      drho += st.body.mass * sb.drho;
      if (hull_acc)  // the reaction is the hull's load (fluid_body_force)
        for (int a = 0; a < 3; ++a) hull_acc[3 * i + a] = from_hull[a];
    }
    f.acc[i] = acc + g;
    f.drho[i] = drho;
  }
}

/// Picks the compiled variant for a set of runtime flags, one flag at a time.
template <bool... kFlags>
PressureWcsph::PairLoop pick(const bool* flags, int count) {
  if constexpr (sizeof...(kFlags) == 5) {
    (void)flags;
    (void)count;
    return &pair_loop<kFlags...>;
  } else {
    return flags[0] ? pick<kFlags..., true>(flags + 1, count - 1)
                    : pick<kFlags..., false>(flags + 1, count - 1);
  }
}

void inverse(const std::vector<double>& rho, std::vector<double>& out, int threads) {
  const long n = static_cast<long>(rho.size());
  out.resize(rho.size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long j = 0; j < n; ++j) out[j] = 1.0 / rho[j];
}

}  // namespace

PressureWcsph::PressureWcsph(const std::string& precision, FloatBuild build, bool hull_reaction)
    : single_(precision == "single"), build_(build), hull_reaction_(hull_reaction) {}

void PressureWcsph::bind_pair_terms(const PairTerms& terms) {
  terms_ = terms;
  const bool flags[5] = {terms.delta > 0, terms.alpha > 0, terms.nu > 0, terms.no_slip, terms.body};
  loop_ = pick<>(flags, 5);
}

void PressureWcsph::run(Stage stage, SimState& st) {
  if (stage == kStagePreForce) {
    FluidParticles& f = st.fluid;
    const long n = static_cast<long>(f.size());
    if (single_) {
#pragma omp parallel for schedule(static) num_threads(st.threads)
      for (long i = 0; i < n; ++i) f.p[i] = st.eos.pressure(f.rho[i]);
      load_fluid_f32(st);
      return;
    }
    st.pair_loop = "double";
    inv_rho_.resize(f.size());
#pragma omp parallel for schedule(static) num_threads(st.threads)
    for (long i = 0; i < n; ++i) {
      f.p[i] = st.eos.pressure(f.rho[i]);
      inv_rho_[i] = 1.0 / f.rho[i];
    }
    return;
  }
  if (single_) return pair_loop_f32(st, terms_, build_, hull_reaction_);
  if (terms_.body && hull_reaction_)
    st.fluid_hull_acc.resize(3 * st.fluid.size());  // the loop writes every particle's entry
  else
    st.fluid_hull_acc.clear();
  // Boundary densities were set in this step's PreForce stage (the Adami effects).
  inverse(st.wall.rho, inv_rho_wall_, st.threads);
  if (terms_.body) inverse(st.body.rho, inv_rho_body_, st.threads);
  if (!loop_) bind_pair_terms(terms_);
  loop_(st, terms_, inv_rho_, inv_rho_wall_, inv_rho_body_);
}

}  // namespace shelter
