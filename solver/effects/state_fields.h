#pragma once
/// The names effects use to declare which parts of SimState they read, write and add to
/// (Effect::access, docs/solver.md "Effect order"). One constant per field, so a misspelt
/// name does not compile. A field used by one effect alone (st.initial_energy, st.vmax) and the
/// state effects share through connect() (the mooring lines) are not named.
#include <array>

namespace shelter::field {

inline constexpr const char* kFluidPos = "fluid.pos";    ///< fluid positions
inline constexpr const char* kFluidVel = "fluid.vel";    ///< fluid velocities
inline constexpr const char* kFluidRho = "fluid.rho";    ///< fluid densities
inline constexpr const char* kFluidP = "fluid.p";        ///< fluid pressures
inline constexpr const char* kFluidAcc = "fluid.acc";    ///< acc and acc_prev of the fluid
inline constexpr const char* kFluidDrho = "fluid.drho";  ///< drho and drho_prev of the fluid
/// Which fluid particles exist and their index order (a removal or a permutation adds to it).
inline constexpr const char* kFluidOrder = "fluid.order";
/// The fluid cell grid binned for the current index order (what a neighbour search needs).
inline constexpr const char* kFluidGrid = "fluid.grid";
inline constexpr const char* kFluidF32 = "fluid.f32";  ///< float copy of the fluid
/// The hull's part of the fluid's acceleration (st.fluid_hull_acc), for the hull's load.
inline constexpr const char* kFluidHullAcc = "fluid.hull_acc";
inline constexpr const char* kWallPos = "wall.pos";    ///< wall positions and wall cell grid
inline constexpr const char* kWallP = "wall.p";        ///< wall pressures
inline constexpr const char* kWallRho = "wall.rho";    ///< wall densities
inline constexpr const char* kWallVel = "wall.vel";    ///< wall ghost velocities (no slip)
inline constexpr const char* kWallF32 = "wall.f32";    ///< float copy of the walls
/// Body particle positions, their body-frame copy, mass and the body cell grid.
inline constexpr const char* kBodyPos = "body.pos";
inline constexpr const char* kBodyMotion = "body.motion";  ///< body particle velocity, accel
inline constexpr const char* kBodyP = "body.p";            ///< body particle pressures
inline constexpr const char* kBodyRho = "body.rho";        ///< body particle densities
inline constexpr const char* kBodyF32 = "body.f32";        ///< float copy of the body particles
/// Fluid force and moment on the body (st.body_force, st.body_moment).
inline constexpr const char* kBodyForce = "body.force";
/// Pose and velocity of the body (origin, rotation, cog, velocity, omega).
inline constexpr const char* kBodyState = "body.state";
inline constexpr const char* kBodySupport = "body.support";  ///< load on the ground
/// Momentum the wall_contact safeguard took from fluid moving into the hull this step.
inline constexpr const char* kBodyContact = "body.contact";
inline constexpr const char* kDt = "dt";  ///< the step being taken
/// t, step and sample_now: the Simulation's clock (effects only read it).
inline constexpr const char* kClock = "clock";
inline constexpr const char* kSeriesNames = "series.names";  ///< column names (appended in init)
inline constexpr const char* kSeriesRow = "series.row";      ///< the row being sampled (appended)
inline constexpr const char* kUnstable = "unstable";         ///< st.unstable (st.fail adds to it)
/// Run totals the summary reports (removed, leaked, left, corrections, initial_fluid, ...).
inline constexpr const char* kCounts = "counts";

/// Every field name.
inline constexpr std::array kAll = {
    kFluidPos,   kFluidVel,  kFluidRho,    kFluidP,       kFluidAcc,    kFluidDrho,
    kFluidOrder, kFluidGrid, kFluidF32,    kFluidHullAcc, kWallPos,     kWallP,
    kWallRho,    kWallVel,   kWallF32,     kBodyPos,      kBodyMotion,  kBodyP,
    kBodyRho,    kBodyF32,   kBodyForce,   kBodyState,    kBodySupport, kBodyContact,
    kDt,         kClock,     kSeriesNames, kSeriesRow,    kUnstable,    kCounts};

/// The state that exists before any effect runs: what build_particles sets (fluid and walls),
/// and what the Simulation owns or starts empty (clock, series, unstable, counts).
inline constexpr std::array kInitial = {kFluidPos,    kFluidVel,  kFluidRho, kFluidOrder,
                                        kWallPos,     kWallP,     kWallRho,  kClock,
                                        kSeriesNames, kSeriesRow, kUnstable, kCounts};

}  // namespace shelter::field
