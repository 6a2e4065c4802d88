#include "core/float_passes.h"

#include <algorithm>

namespace shelter {

namespace {

template <class... V>
void resize_all(std::size_t n, V&... v) {
  (v.resize(n), ...);
}

const float* ptr(const std::vector<float>& v) {
  return v.empty() ? nullptr : v.data();
}

/// Position relative to the grid origin, in float.
void store_position(const GridGeometry& g, const Eigen::Vector3d& x, float& fx, float& fy,
                    float& fz) {
  fx = static_cast<float>(x.x() - g.origin.x());
  fy = static_cast<float>(x.y() - g.origin.y());
  fz = static_cast<float>(x.z() - g.origin.z());
}

FluidPairView fluid_view(const SimState& st) {
  const FloatFluid& f = st.fluid_f32;
  return FluidPairView{ptr(f.x),
                       ptr(f.y),
                       ptr(f.z),
                       ptr(f.packed),
                       f.cell.data(),
                       st.fluid_grid.start_data(),
                       static_cast<long>(st.fluid.size())};
}

BoundaryPairView boundary_view(const FloatBoundary& b, const CellGrid& grid, double mass) {
  return BoundaryPairView{ptr(b.x),          ptr(b.y),
                          ptr(b.z),          ptr(b.p),
                          ptr(b.rel),        ptr(b.inv_rho),
                          ptr(b.vx),         ptr(b.vy),
                          ptr(b.vz),         ptr(b.mx),
                          ptr(b.my),         ptr(b.mz),
                          grid.start_data(), static_cast<float>(mass)};
}

PairConstants constants(const SimState& st, const PairTerms& terms) {
  PairConstants c{};
  const KernelWendland& k = st.kernel;
  const GridGeometry& g = st.geometry;
  const double h = k.h(), c0 = st.eos.c0(), rho0 = st.eos.rho0();
  c.h = static_cast<float>(h);
  c.radius = static_cast<float>(k.support());
  c.inv_h = static_cast<float>(1.0 / h);
  c.grad_factor = static_cast<float>(k.gradient_over_r(0.0));
  c.eta2 = static_cast<float>(0.01 * h * h);
  c.alpha_ch2 = static_cast<float>(2.0 * terms.alpha * c0 * h);  // 2: rho_ab = (rho_a + rho_b) / 2
  c.visc4 = static_cast<float>(4.0 * terms.nu);
  c.rho0 = static_cast<float>(rho0);
  c.diff_coef = static_cast<float>(2.0 * terms.delta * h * c0);
  c.hydro = static_cast<float>(rho0 * (-st.g.z()) / (c0 * c0));
  c.alpha = static_cast<float>(k.value(0.0));  // W(0) = alpha
  c.mass = static_cast<float>(st.fluid.mass);
  c.gx = static_cast<float>(st.g.x());
  c.gy = static_cast<float>(st.g.y());
  c.gz = static_cast<float>(st.g.z());
  c.nx = g.n[0];
  c.ny = g.n[1];
  c.nz = g.n[2];
  c.reach = g.reach;
  c.cell_x = static_cast<float>(g.cell.x());
  c.cell_y = static_cast<float>(g.cell.y());
  c.cell_z = static_cast<float>(g.cell.z());
  c.periodic_x = g.periodic[0];
  c.periodic_y = g.periodic[1];
  c.period_x = static_cast<float>(g.period.x());
  c.period_y = static_cast<float>(g.period.y());
  return c;
}

/// For every cell, whether the fluid grid holds a particle in the (2 reach + 1)^3 block around
/// it: the occupancy dilated by `reach` along x, y and z in turn (wrapped on periodic axes). With
/// c = lo + stride (q + n hi) for the axis' coordinate q, each (hi, q) is a run of `stride`
/// consecutive cells that take their neighbours along the axis at whole strides.
void mark_fluid_near(const SimState& st, std::vector<std::uint8_t>& near) {
  const GridGeometry& g = st.geometry;
  const std::uint32_t* start = st.fluid_grid.start_data();
  const long cells = g.cells();
  std::vector<std::uint8_t> in(static_cast<std::size_t>(cells));
  near.resize(in.size());
  for (long c = 0; c < cells; ++c) in[c] = start && start[c + 1] != start[c];
  long stride = 1;
  for (int a = 0; a < 3; ++a) {
    const int n = g.n[a], k = g.reach;
    const long lines = cells / (stride * n);  // values of hi
    const bool periodic = g.periodic[a];
    const std::uint8_t* src = in.data();
    std::uint8_t* dst = near.data();
    if (stride == 1 && !periodic && n > 2 * k) {  // along x: each line's interior branch-free
#pragma omp parallel for schedule(static) num_threads(st.threads)
      for (long hi = 0; hi < lines; ++hi) {
        const std::uint8_t* line = src + hi * n;
        std::uint8_t* out = dst + hi * n;
        for (int q = 0; q < n; ++q) {
          if (q >= k && q < n - k) {
            std::uint8_t any = 0;
            for (int d = -k; d <= k; ++d) any |= line[q + d];
            out[q] = any;
            continue;
          }
          std::uint8_t any = 0;
          for (int r = std::max(q - k, 0); r <= std::min(q + k, n - 1); ++r) any |= line[r];
          out[q] = any;
        }
      }
      in.swap(near);
      stride *= n;
      continue;
    }
#pragma omp parallel for collapse(2) schedule(static) num_threads(st.threads)
    for (long hi = 0; hi < lines; ++hi)
      for (int q = 0; q < n; ++q) {
        const long run = q + static_cast<long>(n) * hi;
        std::uint8_t* out = dst + run * stride;
        std::fill(out, out + stride, std::uint8_t{0});
        for (int d = -k; d <= k; ++d) {
          int r = q + d;
          if (r < 0 || r >= n) {
            if (!periodic) continue;
            r = r < 0 ? r + n : r - n;
          }
          const std::uint8_t* from = src + (run + (r - q)) * stride;
          for (long lo = 0; lo < stride; ++lo) out[lo] |= from[lo];
        }
      }
    if (a < 2) in.swap(near);
    stride *= n;
  }
}

}  // namespace

std::vector<FloatBuild> float_builds() {
  FloatKernels simd[8];
  const int n = simd_kernels(simd, 8);
  std::vector<FloatBuild> out(simd, simd + n);
  // The hand-written AVX-512 build of before: as fast as Highway's AVX-512 copy and giving the
  // same bits, so never the default; listed so that a run can time one against the other.
  FloatKernels old;
  if (avx512_intrinsics_kernels(&old)) out.push_back(old);
  out.push_back(portable_kernels());
  return out;
}

FloatBuild best_float_build() {
  return float_builds().front();
}

FloatBuild portable_float_build() {
  return portable_kernels();
}

std::optional<FloatBuild> float_build_named(std::string_view name) {
  for (const FloatBuild& b : float_builds()) {
    const std::string_view full = b.name;
    if (name == full || (full.substr(0, 7) == "single-" && name == full.substr(7))) return b;
  }
  return std::nullopt;
}

std::string float_build_names() {
  std::string out;
  for (const FloatBuild& b : float_builds())
    out += (out.empty() ? "" : ", ") + std::string(b.name + 7);
  return out;
}

const char* float_build_name(const FloatBuild& b) {
  return b.name;
}

void load_fluid_f32(SimState& st) {
  const FluidParticles& f = st.fluid;
  FloatFluid& o = st.fluid_f32;
  const std::size_t n = f.size();
  resize_all(n + kPositionPad, o.x, o.y, o.z);  // readable past the end (pair_kernel.h)
  o.packed.resize(kPackedFields * n);
  o.cell.resize(3 * n);
  const GridGeometry& g = st.geometry;
  const double rho0 = st.eos.rho0();
  const long ln = static_cast<long>(n);
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < ln; ++i) {
    store_position(g, f.pos[i], o.x[i], o.y[i], o.z[i]);
    float* q = o.packed.data() + kPackedFields * i;
    q[kPx] = o.x[i];
    q[kPy] = o.y[i];
    q[kPz] = o.z[i];
    q[kPp] = static_cast<float>(f.p[i]);
    q[kPvx] = static_cast<float>(f.vel[i].x());
    q[kPvy] = static_cast<float>(f.vel[i].y());
    q[kPvz] = static_cast<float>(f.vel[i].z());
    q[kPrel] = static_cast<float>(f.rho[i] - rho0);
    // The cell the double grid binned it in (a float coordinate could round into the next).
    for (int a = 0; a < 3; ++a) o.cell[3 * i + a] = g.coord(f.pos[i][a], a);
  }
  mark_fluid_near(st, o.near);
}

void load_boundary_geometry_f32(const SimState& st, const WallParticles& w, FloatBoundary& out) {
  const std::size_t n = w.size();
  const bool moving = !w.motion.empty();
  resize_all(n + kPositionPad, out.x, out.y, out.z);  // readable past the end (pair_kernel.h)
  out.cell.resize(3 * n);
  if (moving) resize_all(n, out.mx, out.my, out.mz);
  const GridGeometry& g = st.geometry;
  const long ln = static_cast<long>(n);
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < ln; ++i) {
    store_position(g, w.pos[i], out.x[i], out.y[i], out.z[i]);
    for (int a = 0; a < 3; ++a) out.cell[3 * i + a] = g.coord(w.pos[i][a], a);
    if (moving) {
      out.mx[i] = static_cast<float>(w.motion[i].x());
      out.my[i] = static_cast<float>(w.motion[i].y());
      out.mz[i] = static_cast<float>(w.motion[i].z());
    }
  }
}

void load_boundary_state_f32(const SimState& st, WallParticles& w, FloatBoundary& out,
                             bool ghost_velocity) {
  const std::size_t n = w.size();
  resize_all(n, out.p, out.rel, out.inv_rho);
  w.rho.resize(n);
  if (ghost_velocity) resize_all(n, out.vx, out.vy, out.vz);
  const double rho0 = st.eos.rho0();
  const long ln = static_cast<long>(n);
#pragma omp parallel for schedule(static) num_threads(st.threads)
  for (long i = 0; i < ln; ++i) {
    const double rho = w.p[i] > 0 ? st.eos.density(w.p[i]) : rho0;  // most walls are dry: no pow
    w.rho[i] = rho;
    out.p[i] = static_cast<float>(w.p[i]);
    out.rel[i] = static_cast<float>(rho - rho0);
    out.inv_rho[i] = static_cast<float>(1.0 / rho);
    if (ghost_velocity) {
      out.vx[i] = static_cast<float>(w.vel[i].x());
      out.vy[i] = static_cast<float>(w.vel[i].y());
      out.vz[i] = static_cast<float>(w.vel[i].z());
    }
  }
}

void adami_boundary_pressure_f32(SimState& st, WallParticles& w, FloatBoundary& out, bool no_slip,
                                 FloatBuild b) {
  w.p.resize(w.size());
  if (no_slip) w.vel.resize(w.size(), Eigen::Vector3d::Zero());
  AdamiArgs a{};
  a.fluid = fluid_view(st);
  a.x = ptr(out.x);
  a.y = ptr(out.y);
  a.z = ptr(out.z);
  a.cell = out.cell.data();
  a.near = st.fluid_f32.near.data();
  a.n = static_cast<long>(w.size());
  a.accel = w.accel.empty() ? nullptr : w.accel.front().data();
  a.c = constants(st, PairTerms{});
  a.p = w.p.data();
  a.ghost_velocity = no_slip && !w.vel.empty() ? w.vel.front().data() : nullptr;
  a.threads = st.threads;
  if (a.n > 0 && a.fluid.start) b.adami_pass(a);
  load_boundary_state_f32(st, w, out, no_slip);
}

void density_gradient_f32(SimState& st, FloatBuild b) {
  const PairConstants c = constants(st, PairTerms{});
  FloatFluid& o = st.fluid_f32;
  resize_all(st.fluid.size(), o.grad_x, o.grad_y, o.grad_z);
  DensityGradientArgs g{};
  g.fluid = fluid_view(st);
  g.c = c;
  g.gx = o.grad_x.data();
  g.gy = o.grad_y.data();
  g.gz = o.grad_z.data();
  g.threads = st.threads;
  b.density_gradient(g);
}

void pair_loop_f32(SimState& st, const PairTerms& terms, FloatBuild b, bool hull_reaction) {
  PairLoopArgs a{};
  a.fluid = fluid_view(st);
  a.wall = boundary_view(st.wall_f32, st.wall_grid, st.wall.mass);
  if (terms.body) a.body = boundary_view(st.body_f32, st.body_grid, st.body.mass);
  a.c = constants(st, terms);
  a.flags = PairFlags{terms.delta > 0, terms.renormalised, terms.alpha > 0,
                      terms.nu > 0,    terms.no_slip,      terms.body};
  if (terms.body && hull_reaction) {
    st.fluid_hull_acc.resize(3 * st.fluid.size());
    a.hull_acc = st.fluid_hull_acc.data();
  }
  if (st.fluid.size() == 0) return;
  if (a.flags.diffusion && a.flags.renormalised) {
    density_gradient_f32(st, b);
    a.fluid.grad_x = st.fluid_f32.grad_x.data();
    a.fluid.grad_y = st.fluid_f32.grad_y.data();
    a.fluid.grad_z = st.fluid_f32.grad_z.data();
  }
  a.acc = st.fluid.acc.front().data();
  a.drho = st.fluid.drho.data();
  a.threads = st.threads;
  st.pair_loop = float_build_name(b);
  b.pair_loop(a);
}

}  // namespace shelter
