#pragma once
/// The single-precision passes over the float copies of core/float_mirror.h: the
/// copies are refreshed from the double state, the neighbour sums run in float (pair_kernel.h),
/// and their results go back into the double state.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/pair_kernel.h"
#include "core/pair_terms.h"
#include "core/sim_state.h"

namespace shelter {

/// Which build of the float loops runs (core/pair_kernel.h).
using FloatBuild = FloatKernels;

/// Every build this CPU runs: the SIMD copies widest first, the old hand-written AVX-512 one where
/// the CPU has AVX-512, then the portable one.
std::vector<FloatBuild> float_builds();
/// The fastest build this CPU runs (float_builds().front()).
FloatBuild best_float_build();
/// The portable build ("single-portable").
FloatBuild portable_float_build();
/// The build of that name ("single-avx2" or "avx2", "single-portable" or "portable", ... and the
/// old hand-written "avx512-intrinsics"), if this CPU runs it.
std::optional<FloatBuild> float_build_named(std::string_view name);
/// The names float_build_named accepts on this CPU, comma-separated, for error messages.
std::string float_build_names();
/// "single-avx512", "single-avx2", "single-portable", ... as summary.json reports it.
const char* float_build_name(const FloatBuild& b);

/// Refreshes st.fluid_f32 from the fluid (after the sort, with this step's pressure).
void load_fluid_f32(SimState& st);
/// Refreshes the positions and cells of a boundary's copy (and its motion when it has one).
void load_boundary_geometry_f32(const SimState& st, const WallParticles& w, FloatBoundary& out);
/// Refreshes w.rho from w.p (equation of state) and the copy's p, rho - rho0, 1/rho and, with
/// ghost_velocity, its no-slip velocity.
void load_boundary_state_f32(const SimState& st, WallParticles& w, FloatBoundary& out,
                             bool ghost_velocity);
/// Adami et al. (2012) Eq. 27 in float for boundary w (its copy out, geometry loaded): sets
/// w.p, w.rho, with no slip w.vel, and the copy's state.
void adami_boundary_pressure_f32(SimState& st, WallParticles& w, FloatBoundary& out, bool no_slip,
                                 FloatBuild b);
/// The renormalised density gradient of every fluid particle (Antuono et al. 2010, Eq. 6) into
/// st.fluid_f32.grad_* (the fluid's copy loaded).
void density_gradient_f32(SimState& st, FloatBuild b);
/// The fluid pair loop in float: sets st.fluid.acc and st.fluid.drho, and with hull_reaction
/// (and a hull) st.fluid_hull_acc.
void pair_loop_f32(SimState& st, const PairTerms& terms, FloatBuild b, bool hull_reaction);

}  // namespace shelter
