#include "effects/isph/pressure_isph.h"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <sstream>
#include <utility>

#include "core/free_surface.h"
#include "effects/state_fields.h"

namespace shelter {

namespace {

enum RowKind { kFluidRow = 0, kWallRow = 1, kBodyRow = 2 };

/// The boundary particles of one kind as the Poisson rows see them.
struct BoundarySet {
  const WallParticles* particles;
  const CellGrid* grid;
  const std::vector<int>* rows;
  double volume;
  const PairList* near_fluid;  // fluid particle -> these boundary particles (null: the grid)
  const PairList* fluid_near;  // boundary particle -> fluid particles (null: the grid)
};

}  // namespace

std::vector<StageAccess> PressureIsph::access() const {
  using namespace field;
  // Force: the last pressure warm-starts the solve, the last acceleration gives the surface
  // particles' pressure; the hull's particles and motion enter when there is one.
  StageAccess force{kStageForce,
                    {kFluidPos, kFluidVel, kFluidAcc, kFluidP, kFluidGrid, kWallPos, kWallP, kDt},
                    {kFluidP, kFluidAcc, kWallP},
                    {kUnstable}};
  if (body_) {
    force.reads.insert(force.reads.end(), {kBodyPos, kBodyMotion, kBodyP});
    force.writes.push_back(kBodyP);
  }
  // A moving hull's velocity is an unknown: its Newton-Euler rows take the centre of gravity
  // and the safeguard's momentum of this step (the held load comes through connect()).
  if (moving_) force.reads.insert(force.reads.end(), {kBodyState, kBodyContact});
  return {{kStageInit, {kFluidOrder}, {kFluidRho, kFluidP}, {kSeriesNames}},
          force,
          {kStagePostStep, {kClock}, {}, {kSeriesRow}}};
}

PressureIsph::PressureIsph(const Scene& s, bool pair_lists, bool float_operator,
                           std::function<void(const PressureSystem&)> on_system, bool sweep,
                           long two_level_from)
    : cfl_(s.resolution.cfl),
      dp_(s.resolution.dp),
      tolerance_(s.resolution.ppe_tolerance.value_or(kTolerance)),
      no_slip_(s.domain.no_slip),
      body_(s.shelter.has_value()),
      moving_(s.shelter.has_value() && s.shelter->support != Support::Fixed),
      use_lists_(pair_lists),
      float_operator_(float_operator),
      sweep_(sweep),
      two_level_from_(two_level_from),
      on_system_(std::move(on_system)) {}

FluidPairLists PressureIsph::pair_lists() const {
  if (!lists_built_) return {};
  return {&fluid_fluid_, &fluid_wall_, body_ ? &fluid_body_ : nullptr};
}

void PressureIsph::build_pair_lists(SimState& st) {
  lists_built_ = false;
  if (!use_lists_) return;
  const auto start = std::chrono::steady_clock::now();
  const FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  // Each fluid pair found from both sides: with the search a vector of candidates at a time,
  // that takes less than half of finding it once and turning it round (build_own).
  fluid_fluid_.build(f.pos, st.fluid_grid, f.pos, k, st.threads);
  // The boundary particles' fluid neighbours are the fluid's boundary neighbours turned
  // round (the fluid is sorted by cell); a periodic domain searches them.
  fluid_wall_.build(f.pos, st.wall_grid, st.wall.pos, k, st.threads);
  if (!wall_fluid_.build_transposed(fluid_wall_, st.wall.size()))
    wall_fluid_.build(st.wall.pos, st.fluid_grid, f.pos, k, st.threads);
  if (!st.body.pos.empty()) {
    fluid_body_.build(f.pos, st.body_grid, st.body.pos, k, st.threads);
    if (!body_fluid_.build_transposed(fluid_body_, st.body.size()))
      body_fluid_.build(st.body.pos, st.fluid_grid, f.pos, k, st.threads);
  }
  lists_built_ = true;
  lists_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t bytes = fluid_fluid_.bytes() + fluid_wall_.bytes() + wall_fluid_.bytes();
  if (!st.body.pos.empty()) bytes += fluid_body_.bytes() + body_fluid_.bytes();
  list_bytes_max_ = std::max(list_bytes_max_, bytes);
}

void PressureIsph::connect(const std::vector<Effect*>& all) {
  for (Effect* e : all)
    if (auto* b = dynamic_cast<CoupledBody*>(e)) coupled_ = b;
}

void PressureIsph::init(SimState& st) {
  const double rho0 = st.eos.rho0();
  // Incompressible: every particle carries rho0 (the builder set the hydrostatic WCSPH density).
  std::fill(st.fluid.rho.begin(), st.fluid.rho.end(), rho0);
  std::fill(st.fluid.p.begin(), st.fluid.p.end(), 0.0);
  // The walls (scene builder) and the hull (shelter_hull) already carry rho0 and p = 0.
  st.pair_loop = "isph-double";
  st.series_names.push_back("ppe_iterations");
  st.series_names.push_back("ppe_residual");
}

void PressureIsph::run(Stage stage, SimState& st) {
  if (stage == kStageForce) return force(st);
  if (st.sample_now) {
    st.pending_row.push_back(last_.iterations);
    st.pending_row.push_back(last_.residual);
  }
}

void PressureIsph::force(SimState& st) {
  FluidParticles& f = st.fluid;
  // The forces at t = 0 come before the integrator has chosen a step: the rest pressure does
  // not depend on dt (v* - v = g dt in the source and 1/dt in front of it), so any step serves.
  const double dt = st.dt > 0 ? st.dt : cfl_ * std::sqrt(st.kernel.h() / std::max(st.g.norm(), 1e-9));
  build_pair_lists(st);
  if (concentration_r_) {
    const ConcentrationGradient c{st.kernel.value(dp_), *concentration_r_, &concentration_};
    position_divergence(st, div_r_, &surface_normal_, pair_lists(), &c);
  } else {
    position_divergence(st, div_r_, &surface_normal_, pair_lists());
  }
  flag_free_surface(div_r_, free_surface_);
  surface_pressure(st);
  predict(st, dt, st.dt <= 0);
  particle_rows_ = number_unknowns(st);
  // The body's unknowns from the first step on (the t = 0 pass holds the hull at rest).
  coupled_now_ = moving_ && coupled_ && st.dt > 0 && coupled_->coupling().active &&
                 body_rows_.prepare(st, coupled_->coupling(), row_fluid_, row_body_, p_surface_, dt,
                                    particle_rows_);
  const int n = particle_rows_ + (coupled_now_ ? IsphBodyRows::kUnknowns : 0);
  const auto assembly_start = std::chrono::steady_clock::now();
  assemble(st, dt);
  // Warm start from the pressure each unknown had after the last solve (the body's from 0).
  x_.resize(n);
  for (int k = particle_rows_; k < n; ++k) x_[k] = 0;
  for (int k = 0; k < particle_rows_; ++k) {
    const auto [kind, i] = rows_[k];
    x_[k] = kind == kFluidRow ? f.p[i] : kind == kWallRow ? st.wall.p[i] : st.body.p[i];
  }
  // The sweep's slabs: each unknown by its particle's x, the body's unknowns swept last.
  if (float_operator_ && sweep_) {
    slab_x_.resize(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      if (k >= particle_rows_) {
        slab_x_[k] = 0;
        continue;
      }
      const auto [kind, i] = rows_[k];
      slab_x_[k] = (kind == kFluidRow  ? f.pos[i]
                    : kind == kWallRow ? st.wall.pos[i]
                                       : st.body.pos[i])
                       .x();
    }
    slab_groups(slab_x_, kSweepSlabs, st.kernel.support(), n - particle_rows_, sweep_groups_);
  }
  assemble_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - assembly_start).count();
  // The observer (a benchmark keeping systems) is timed in neither the assembly nor the solve.
  if (on_system_)
    on_system_(PressureSystem{A_, b_, x_, tolerance_,
                              float_operator_ && sweep_ ? &sweep_groups_ : nullptr});
  const auto solve_start = std::chrono::steady_clock::now();
  if (!float_operator_)
    last_ = solve_bicgstab(A_, b_, x_, tolerance_, kMaxIterations);
  else if (sweep_)
    last_ = solve_bicgstab_sgs(A_, b_, x_, tolerance_, kMaxIterations, st.threads, sweep_groups_,
                               sgs_workspace_);
  else if (n >= two_level_from_) {
    last_ = solve_bicgstab_float(A_, b_, x_, tolerance_, kMaxIterations, st.threads, workspace_,
                                 &coarse_, n - particle_rows_);
    coarse_max_ = std::max(coarse_max_, coarse_.count);
    if (!coarse_.factorised && last_.iterations > 0) ++coarse_fallbacks_;
    ++two_level_solves_;
  } else
    last_ = solve_bicgstab_float(A_, b_, x_, tolerance_, kMaxIterations, st.threads, workspace_);
  solve_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - solve_start).count();
  nonzeros_max_ = std::max<long>(nonzeros_max_, static_cast<long>(A_.nonZeros()));
  ++solves_;
  bytes_max_ = std::max(bytes_max_, held_bytes());
  iterations_sum_ += last_.iterations;
  iterations_max_ = std::max(iterations_max_, last_.iterations);
  residual_max_ = std::max(residual_max_, last_.residual);
  unknowns_max_ = std::max<long>(unknowns_max_, n);
  long surface = 0;
  for (unsigned char c : free_surface_) surface += c;
  surface_sum_ += f.size() ? static_cast<double>(surface) / static_cast<double>(f.size()) : 0.0;
  if (!last_.converged) {
    std::ostringstream m;
    m << "pressure Poisson solve did not converge: relative residual " << last_.residual
      << " after " << last_.iterations << " BiCGSTAB iterations (tolerance " << tolerance_ << ", "
      << n << " unknowns); reduce the time step (cfl)";
    st.fail(m.str());
    return;
  }
  scatter(st);
  pressure_acceleration(st);
}

std::size_t PressureIsph::held_bytes() const {
  auto held = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t total = sparse_bytes(A_, row_scratch_) + workspace_.bytes() + sgs_workspace_.bytes() +
                      coarse_.bytes() +
                      sizeof(double) * static_cast<std::size_t>(b_.size() + x_.size());
  if (lists_built_) {
    total += fluid_fluid_.bytes() + fluid_wall_.bytes() + wall_fluid_.bytes();
    if (body_) total += fluid_body_.bytes() + body_fluid_.bytes();
  }
  total += held(div_r_) + held(slab_x_) + held(free_surface_) + held(surface_normal_) +
           held(concentration_) + held(p_surface_) + held(visc_) + held(vstar_) + held(row_fluid_) +
           held(row_wall_) + held(row_body_) + held(rows_) + held(sweep_groups_.group);
  return total;
}

void PressureIsph::surface_pressure(SimState& st) {
  const FluidParticles& f = st.fluid;
  const double depth = 0.5 * dp_, rho0 = st.eos.rho0();
  p_surface_.assign(f.size(), 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!free_surface_[i] || surface_normal_[i].squaredNorm() == 0) continue;
    // Outward normal; f.acc still holds the last step's acceleration (0 before the first).
    const Eigen::Vector3d n = -surface_normal_[i].normalized();
    p_surface_[i] = std::max(0.0, -depth * rho0 * (st.g - f.acc[i]).dot(n));
  }
}

void PressureIsph::predict(SimState& st, double dt, bool at_rest) {
  const FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const long n = static_cast<long>(f.size());
  const double eta2 = 0.01 * k.h() * k.h(), rho0 = st.eos.rho0();
  const FluidPairLists lists = pair_lists();
  // Morris et al. (1997), J. Comput. Phys. 136, Eq. 8, with rho_a = rho_b = rho0:
  // nu lap v_a = sum_b 2 nu V_b r_ab . grad_a W_ab / (r^2 + eta^2) v_ab.
  const double nu = terms_.nu;
  const double cf = 2.0 * nu * f.mass / rho0, cw = 2.0 * nu * st.wall.mass / rho0;
  visc_.assign(f.size(), Eigen::Vector3d::Zero());
  vstar_.resize(f.size());
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d xi = f.pos[i], vi = f.vel[i];
    Eigen::Vector3d visc = Eigen::Vector3d::Zero();
    if (nu > 0) {
      Eigen::Vector3d sf = Eigen::Vector3d::Zero(), sw = Eigen::Vector3d::Zero();
      for_each_neighbour(lists.fluid, st.fluid_grid, k, i, xi, f.pos,
                         [&](std::uint32_t j, const Eigen::Vector3d&, double r2, double fr) {
                           if (j == static_cast<std::uint32_t>(i)) return;
                           sf += (fr * r2 / (r2 + eta2)) * (vi - f.vel[j]);
                         });
      // No slip: the walls are at rest (the hull stays free slip, as in WCSPH).
      if (no_slip_ && !st.wall.pos.empty())
        for_each_neighbour(lists.wall, st.wall_grid, k, i, xi, st.wall.pos,
                           [&](std::uint32_t, const Eigen::Vector3d&, double r2, double fr) {
                             sw += (fr * r2 / (r2 + eta2)) * vi;
                           });
      visc = cf * sf + cw * sw;
    }
    visc_[i] = visc;
    // Before the first step (at_rest) the pressure is the one that holds the fluid against
    // gravity: a thrown column's velocity would enter as v / dt with an arbitrary dt.
    vstar_[i] = (at_rest ? Eigen::Vector3d::Zero() : vi) + dt * (st.g + visc);
  }
}

int PressureIsph::number_unknowns(SimState& st) {
  const FluidParticles& f = st.fluid;
  const double radius = st.kernel.support();
  const bool lists = lists_built_;
  rows_.clear();
  row_fluid_.assign(f.size(), -1);
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!free_surface_[i]) {
      row_fluid_[i] = static_cast<int>(rows_.size());
      rows_.push_back({kFluidRow, static_cast<int>(i)});
    }
  // A boundary particle is an unknown when fluid lies within its kernel support.
  auto boundary_rows = [&](const WallParticles& w, const PairList& near_fluid, std::vector<int>& row, int kind) {
    const long n = static_cast<long>(w.size());
    std::vector<unsigned char> near(w.size(), 0);
#pragma omp parallel for schedule(static) num_threads(st.threads)
    for (long i = 0; i < n; ++i) {
      bool any = false;
      if (lists)
        any = near_fluid.count(static_cast<std::size_t>(i)) > 0;
      else
        st.fluid_grid.for_each_near(w.pos[i], radius, f.pos, [&](std::uint32_t, const Eigen::Vector3d&, double) { any = true; });
      near[i] = any ? 1 : 0;
    }
    row.assign(w.size(), -1);
    for (std::size_t i = 0; i < w.size(); ++i)
      if (near[i]) {
        row[i] = static_cast<int>(rows_.size());
        rows_.push_back({kind, static_cast<int>(i)});
      }
  };
  boundary_rows(st.wall, wall_fluid_, row_wall_, kWallRow);
  row_body_.clear();
  if (!st.body.pos.empty()) boundary_rows(st.body, body_fluid_, row_body_, kBodyRow);
  return static_cast<int>(rows_.size());
}

void PressureIsph::assemble(SimState& st, double dt) {
  const FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const double eta2 = 0.01 * k.h() * k.h(), rho0 = st.eos.rho0();
  const double vf = f.mass / rho0;
  const bool body = !st.body.pos.empty();
  const FluidPairLists lists = pair_lists();
  const BoundarySet sets[2] = {
      {&st.wall, &st.wall_grid, &row_wall_, st.wall.mass / rho0, lists.wall, lists_built_ ? &wall_fluid_ : nullptr},
      {&st.body, &st.body_grid, &row_body_, body ? st.body.mass / rho0 : 0.0, lists.body,
       lists_built_ ? &body_fluid_ : nullptr}};
  const int nsets = body ? 2 : (st.wall.pos.empty() ? 0 : 1);
  const int particles = particle_rows_;
  auto row = [&](int k_row, RowEntries& e, double& rhs) {
    if (k_row >= particles) return body_rows_.row(k_row - particles, e, rhs);
    const auto [kind, i] = rows_[k_row];
    if (kind == kFluidRow) {
      // -lap p_a / rho0 ... as sum_b c_ab (p_a - p_b) = -rho0 div v*_a / dt, c_ab > 0.
      const Eigen::Vector3d xi = f.pos[i], vi = vstar_[i];
      double diag = 0, div = 0, known = 0;
      e.add(k_row, 0.0);  // the diagonal, filled below
      for_each_neighbour(lists.fluid, st.fluid_grid, k, i, xi, f.pos,
                         [&](std::uint32_t j, const Eigen::Vector3d& r, double r2, double fr) {
        if (j == static_cast<std::uint32_t>(i)) return;
        const double c = -2.0 * vf * fr * r2 / (r2 + eta2);
        diag += c;
        if (row_fluid_[j] >= 0)
          e.add(row_fluid_[j], -c);
        else
          known += c * p_surface_[j];  // a free-surface neighbour's pressure is given
        div -= vf * fr * (vi - vstar_[j]).dot(r);
      });
      // Walls and the hull enter the Laplacian with their own pressure (their rows below) but
      // not the divergence: their impermeability is their rows' Neumann condition.
      for (int s = 0; s < nsets; ++s) {
        const BoundarySet& B = sets[s];
        for_each_neighbour(B.near_fluid, *B.grid, k, i, xi, B.particles->pos,
                           [&](std::uint32_t j, const Eigen::Vector3d&, double r2, double fr) {
          const double c = -2.0 * B.volume * fr * r2 / (r2 + eta2);
          diag += c;
          e.add((*B.rows)[j], -c);
        });
      }
      e.value(0) = diag > 0 ? diag : 1.0;  // an isolated particle: p = its source
      rhs = -rho0 * div / dt + known;
      return;
    }
    // Adami et al. (2012) Eq. 27 as an equation of the boundary particle's pressure, with the
    // acceleration the fluid needs to leave the step at the wall's normal velocity,
    // (v*_f - v_w) / dt, in place of Adami's g - a_w (the two agree for fluid at rest):
    // p_w sum_f W_wf - sum_f p_f W_wf = rho0 sum_f W_wf (v*_f - v_w) / dt . r_wf.
    const WallParticles& w = kind == kWallRow ? st.wall : st.body;
    const PairList* fluid_near = kind == kWallRow ? sets[0].fluid_near : sets[1].fluid_near;
    const Eigen::Vector3d xw = w.pos[i];
    const Eigen::Vector3d vw = w.motion.empty() ? Eigen::Vector3d::Zero() : w.motion[i];
    double sum_w = 0, source = 0, known = 0;
    Eigen::Vector3d s = Eigen::Vector3d::Zero();  // sum_f W_wf r_wf
    e.add(k_row, 0.0);
    for_each_neighbour(fluid_near, st.fluid_grid, k, i, xw, f.pos,
                       [&](std::uint32_t j, const Eigen::Vector3d& r, double r2, double) {
      const double wk = k.value(std::sqrt(r2));
      sum_w += wk;
      s += wk * r;
      source += wk * (vstar_[j] - vw).dot(r);  // r = x_w - x_f
      if (row_fluid_[j] >= 0)
        e.add(row_fluid_[j], -wk);
      else
        known += wk * p_surface_[j];
    });
    e.value(0) = sum_w > 0 ? sum_w : 1.0;
    rhs = rho0 * source / dt + known;
    // A moving hull: v_w = v_w,pred + dV + dOmega x arm, the correction on the left.
    if (kind == kBodyRow && coupled_now_)
      body_rows_.add_hull_columns(xw - st.body_cog, s, rho0 / dt, e);
  };
  const int n = particles + (coupled_now_ ? IsphBodyRows::kUnknowns : 0);
  // A fluid row visits its fluid, wall and hull neighbours, a boundary row its fluid ones: the
  // threads share the rows by those visits, since the boundary rows come last and are shorter.
  if (lists_built_)
    split_rows_by_cost(
        n, st.threads,
        [&](int k_row) {
          if (k_row >= particles) return 64.0;
          const auto [kind, i] = rows_[k_row];
          const auto p = static_cast<std::size_t>(i);
          if (kind == kFluidRow)
            return 4.0 + static_cast<double>(fluid_fluid_.count(p) + fluid_wall_.count(p) +
                                             (body ? fluid_body_.count(p) : 0));
          return 4.0 + static_cast<double>(kind == kWallRow ? wall_fluid_.count(p)
                                                            : body_fluid_.count(p));
        },
        row_scratch_);
  else
    row_scratch_.first_row.clear();
  assemble_rows(n, st.threads, row, A_, b_, row_scratch_);
}

void PressureIsph::scatter(SimState& st) {
  FluidParticles& f = st.fluid;
  for (std::size_t i = 0; i < f.size(); ++i) f.p[i] = row_fluid_[i] >= 0 ? x_[row_fluid_[i]] : p_surface_[i];
  for (std::size_t i = 0; i < st.wall.size(); ++i) st.wall.p[i] = row_wall_[i] >= 0 ? x_[row_wall_[i]] : 0.0;
  for (std::size_t i = 0; i < row_body_.size(); ++i) st.body.p[i] = row_body_[i] >= 0 ? x_[row_body_[i]] : 0.0;
  // As in WCSPH (Adami's clipping), a boundary does not pull on the water.
  for (double& p : st.wall.p) p = std::max(p, 0.0);
  for (double& p : st.body.p) p = std::max(p, 0.0);
}

void PressureIsph::pressure_acceleration(SimState& st) {
  FluidParticles& f = st.fluid;
  const KernelWendland& k = st.kernel;
  const double rho0 = st.eos.rho0(), inv_rho2 = 1.0 / (rho0 * rho0);
  const bool body = !st.body.pos.empty();
  const long n = static_cast<long>(f.size());
  const FluidPairLists lists = pair_lists();
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3d xi = f.pos[i];
    const double pi = f.p[i], pi_wall = std::max(pi, 0.0);
    Eigen::Vector3d af = Eigen::Vector3d::Zero(), aw = Eigen::Vector3d::Zero(), ab = Eigen::Vector3d::Zero();
    for_each_neighbour(lists.fluid, st.fluid_grid, k, i, xi, f.pos,
                       [&](std::uint32_t j, const Eigen::Vector3d& r, double, double fr) {
                         if (j == static_cast<std::uint32_t>(i)) return;
                         af -= (fr * (pi + f.p[j])) * r;
                       });
    if (!st.wall.pos.empty())
      for_each_neighbour(lists.wall, st.wall_grid, k, i, xi, st.wall.pos,
                         [&](std::uint32_t j, const Eigen::Vector3d& r, double, double fr) {
                           aw -= (fr * (pi_wall + st.wall.p[j])) * r;
                         });
    if (body)
      for_each_neighbour(lists.body, st.body_grid, k, i, xi, st.body.pos,
                         [&](std::uint32_t j, const Eigen::Vector3d& r, double, double fr) {
                           ab -= (fr * (pi_wall + st.body.p[j])) * r;
                         });
    f.acc[i] = st.g + visc_[i] + inv_rho2 * (f.mass * af + st.wall.mass * aw + st.body.mass * ab);
  }
}

void PressureIsph::finish(SimState& st) {
  if (solves_ == 0) return;
  st.numerics["ppe_solves"] = static_cast<double>(solves_);
  st.numerics["ppe_iterations_mean"] = iterations_sum_ / static_cast<double>(solves_);
  st.numerics["ppe_iterations_max"] = iterations_max_;
  st.numerics["ppe_residual_max"] = residual_max_;
  st.numerics["ppe_unknowns_max"] = static_cast<double>(unknowns_max_);
  st.numerics["free_surface_fraction_mean"] = surface_sum_ / static_cast<double>(solves_);
  // The Poisson system's size and the wall time of its assembly and solve, so that another
  // solver or preconditioner can be compared with this one on the same steps.
  st.numerics["ppe_nonzeros_max"] = static_cast<double>(nonzeros_max_);
  st.numerics["ppe_assembly_s"] = assemble_s_;
  st.numerics["ppe_solve_s"] = solve_s_;
  st.numerics["ppe_solve_s_mean"] = solve_s_ / static_cast<double>(solves_);
  if (two_level_solves_ > 0) {
    st.numerics["ppe_two_level_solves"] = static_cast<double>(two_level_solves_);
    st.numerics["ppe_coarse_unknowns_max"] = coarse_max_;
    // Solves whose coarse operator was singular and that were preconditioned by the diagonal.
    st.numerics["ppe_coarse_fallbacks"] = coarse_fallbacks_;
  }
  if (use_lists_) {
    st.numerics["isph_pair_lists_s"] = lists_s_;
    st.numerics["isph_pair_list_bytes_max"] = static_cast<double>(list_bytes_max_);
  }
}

}  // namespace shelter
