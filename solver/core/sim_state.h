#pragma once
/// Everything that changes during a run, passed by reference to the effects (no globals).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/cell_grid.h"
#include "core/eos_tait.h"
#include "core/float_mirror.h"
#include "core/kernel_wendland.h"
#include "core/particles.h"

namespace shelter {

/// Why and where a run went numerically wrong.
struct Instability {
  std::string reason;  ///< human-readable cause
  long step = 0;       ///< step at which it was detected
  double time = 0;     ///< simulated time at detection
};

/// One row of the sampled series.
using SeriesRow = std::vector<double>;

/// The run's mutable state.
struct SimState {
  /// Builds the constants of a run (kernel, EOS) from scene-derived values.
  SimState(double h, double rho0, double c0, double gravity)
      : kernel(h), eos(rho0, c0), g(0, 0, -gravity) {}

  KernelWendland kernel;             ///< SPH kernel
  EosTait eos;                       ///< equation of state
  Eigen::Vector3d g;                 ///< gravity vector
  Eigen::Vector3d spacing{0, 0, 0};  ///< lattice spacing per axis (dp, adjusted on periodic axes)
  int threads = 1;                   ///< OpenMP threads for particle loops

  FluidParticles fluid;   ///< fluid particles
  WallParticles wall;     ///< boundary particles
  GridGeometry geometry;  ///< grid cells (shared by fluid and walls)
  CellGrid fluid_grid;    ///< fluid binned by cell
  CellGrid wall_grid;     ///< walls binned by cell
  WallParticles body;     ///< the shelter's boundary particles (empty without a shelter)
  CellGrid body_grid;     ///< body particles binned by cell

  Eigen::Vector3d body_origin{0, 0, 0};  ///< world position of the keel centre
  Eigen::Matrix3d body_rotation = Eigen::Matrix3d::Identity();  ///< body-to-world rotation
  Eigen::Vector3d body_cog{0, 0, 0};                            ///< world centre of gravity
  Eigen::Vector3d body_force{0, 0, 0};     ///< fluid force on the body (N), latest force pass
  Eigen::Vector3d body_moment{0, 0, 0};    ///< fluid moment about the centre of gravity (N m)
  /// The hull's pressure part of each fluid particle's acceleration, 3 per particle (m/s^2),
  /// when the WCSPH pair loop keeps it for fluid_body_force (empty otherwise)
  std::vector<double> fluid_hull_acc;
  Eigen::Vector3d body_support{0, 0, 0};   ///< load the body puts on the ground (N)
  Eigen::Vector3d body_velocity{0, 0, 0};  ///< velocity of the centre of gravity (m/s)
  Eigen::Vector3d body_omega{0, 0, 0};     ///< angular velocity (rad/s, world)
  std::vector<Eigen::Vector3d>
      body_local;  ///< body particles relative to the centre of gravity, body axes

  double t = 0;     ///< simulated time (s)
  double dt = 0;    ///< current time step (s)
  long step = 0;    ///< completed steps
  double vmax = 0;  ///< max fluid speed after the last force pass
  double amax = 0;  ///< max fluid acceleration after the last force pass

  std::size_t initial_fluid = 0;             ///< fluid particles at t = 0
  std::size_t removed_by_outflow = 0;        ///< fluid particles removed through outflow faces
  std::size_t leaked = 0;                    ///< fluid particles that crossed a wall (removed)
  std::size_t left_domain = 0;               ///< fluid particles that left through an open face
  std::size_t wall_contact_corrections = 0;  ///< particle-steps projected out of a wall
  /// Momentum the wall_contact safeguard took from fluid moving into the hull, summed over the
  /// run (N s, world axes): the impulse the hull would have felt from it
  Eigen::Vector3d hull_contact_impulse = Eigen::Vector3d::Zero();
  /// The same over this step alone, and its moment about the centre of gravity (N m s):
  /// fluid_body_force adds them to the hull's load as impulse / dt
  Eigen::Vector3d hull_contact_step_impulse = Eigen::Vector3d::Zero();
  Eigen::Vector3d hull_contact_step_moment = Eigen::Vector3d::Zero();
  std::size_t mooring_elements = 0;          ///< elements of the mooring lines
  double initial_energy = 0;                 ///< kinetic + potential energy at t = 0 (J)

  FloatFluid fluid_f32;    ///< float copy of the fluid (single precision only)
  FloatBoundary wall_f32;  ///< float copy of the walls (single precision only)
  FloatBoundary body_f32;  ///< float copy of the hull (single precision only)
  std::string
      pair_loop;  ///< build of the fluid pair loop that ran ("double", "single-avx512", ...)

  std::optional<Instability> unstable;  ///< set by a health check; ends the run
  /// Scheme-specific figures for the summary's numerics (e.g. the Poisson solve's iterations)
  std::map<std::string, double> numerics;

  std::vector<std::string> series_names;  ///< column names of the series
  std::vector<SeriesRow> series;          ///< sampled rows
  SeriesRow pending_row;                  ///< row being filled by the output effects this step
  bool sample_now = false;                ///< true in steps where the series is sampled

  /// Marks the run unstable (the first reason wins).
  void fail(const std::string& reason) {
    if (!unstable) unstable = Instability{reason, step, t};
  }
};

}  // namespace shelter
