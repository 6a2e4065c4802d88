#pragma once
/// The single-precision WCSPH pair loop: plain arrays in, accelerations and density rates out.
/// Builds of one loop (pair_math.h, its pair terms from pair_formulas.h): a portable one, and one
/// per instruction set from one SIMD source (pair_loop_simd.cpp, Google Highway), the widest this
/// CPU runs chosen at run time. This header holds no Eigen or std templates so that the SIMD
/// translation unit shares no inline code with the rest of the program.
#include <cstdint>

namespace shelter {

/// Fields of a fluid particle in the packed array (FluidPairView::packed), in this order.
enum PackedField { kPx, kPy, kPz, kPp, kPvx, kPvy, kPvz, kPrel, kPackedFields };

/// Floats that may be read past the last particle of the x, y, z arrays below (a full vector of
/// the widest SIMD build, so a scan loads whole vectors up to its row's end); whatever they hold,
/// the scan masks them out.
constexpr int kPositionPad = 16;

/// Fluid particles as float structure-of-arrays, positions relative to the grid origin and
/// density as rho - rho0 (a float keeps about seven digits of the difference, not three).
struct FluidPairView {
  const float *x, *y, *z;  ///< position - grid origin (m), kPositionPad readable past the end
  const float* packed;     ///< 8 per particle: x, y, z, p, vx, vy, vz, rho - rho0 (float_mirror.h)
  const std::int32_t* cell;    ///< cell coordinates x, y, z per particle (3 per particle)
  const std::uint32_t* start;  ///< cell start offsets (cells + 1)
  long n;                      ///< particle count
  /// Renormalised density gradient, one array per axis (null unless the diffusion uses it).
  const float *grad_x = nullptr, *grad_y = nullptr, *grad_z = nullptr;
};

/// Boundary particles (walls or the hull) as float structure-of-arrays.
struct BoundaryPairView {
  const float *x, *y, *z;      ///< position - grid origin (m), kPositionPad readable past the end
  const float* p;              ///< extrapolated pressure (Pa)
  const float* rel;            ///< rho - rho0 of the extrapolated pressure
  const float* inv_rho;        ///< 1 / rho
  const float *vx, *vy, *vz;   ///< no-slip ghost velocity (null when unused)
  const float *mx, *my, *mz;   ///< velocity of a moving boundary (null when at rest)
  const std::uint32_t* start;  ///< cell start offsets (cells + 1)
  float mass;                  ///< particle mass (kg)
};

/// Which optional terms the loop evaluates (each compiled in or out).
struct PairFlags {
  bool diffusion = false;     ///< delta-SPH density diffusion
  bool renormalised = false;  ///< diffusion corrected by the renormalised gradient (Antuono 2010)
  bool artificial = false;    ///< Monaghan artificial viscosity
  bool laminar = false;       ///< Lo & Shao laminar viscosity
  bool no_slip = false;       ///< viscous terms against walls
  bool body = false;          ///< a hull takes part
};

/// Constants of one force pass and the grid they are evaluated on.
struct PairConstants {
  float h, radius, inv_h, grad_factor, eta2, alpha_ch2, visc4;  ///< kernel and viscosity
  float rho0, diff_coef, hydro;  ///< rho0, 2 delta h c0, rho0 g / c0^2
  float alpha;                   ///< kernel normalisation 21 / (16 pi h^3)
  float mass;                    ///< fluid particle mass (kg)
  float gx, gy, gz;              ///< gravity (m/s^2)
  int nx, ny, nz, reach;         ///< cells per axis, cells searched each side
  float cell_x, cell_y, cell_z;  ///< cell size per axis (m)
  bool periodic_x, periodic_y;   ///< wrapped axes (z never is)
  float period_x, period_y;      ///< wrapped lengths (m)
};

/// Everything the loop reads and writes.
struct PairLoopArgs {
  FluidPairView fluid;    ///< fluid particles
  BoundaryPairView wall;  ///< walls and obstacles
  BoundaryPairView body;  ///< the hull (used when flags.body)
  PairConstants c;        ///< constants
  PairFlags flags;        ///< optional terms
  double* acc;            ///< out: acceleration, 3 per fluid particle (m/s^2, gravity included)
  double* drho;           ///< out: density rate per fluid particle
  /// out (when not null, with flags.body): the hull's part of acc, 3 per fluid particle (m/s^2)
  double* hull_acc = nullptr;
  int threads;  ///< OpenMP threads
};

/// The boundary pass of Adami et al. (2012) Eq. 27: pressure (and ghost velocity) of each
/// boundary particle extrapolated from its fluid neighbours.
struct AdamiArgs {
  FluidPairView fluid;       ///< fluid particles
  const float *x, *y, *z;    ///< boundary positions - grid origin (m)
  const std::int32_t* cell;  ///< boundary cell coordinates, 3 per particle
  const std::uint8_t* near;  ///< per grid cell: fluid within the search reach (else dry: p = 0)
  long n;                    ///< boundary particle count
  const double* accel;       ///< acceleration of a moving boundary, 3 per particle (null: at rest)
  PairConstants c;           ///< constants (kernel, grid, gravity)
  double* p;                 ///< out: pressure, clipped at 0 (Pa)
  double* ghost_velocity;    ///< out: -sum W v_f / sum W, 3 per particle (null: not wanted)
  int threads;               ///< OpenMP threads
};

/// The renormalised density gradient of every fluid particle from its fluid neighbours
/// (Antuono et al. 2010, Comput. Phys. Commun. 181, Eq. 6).
struct DensityGradientArgs {
  FluidPairView fluid;  ///< fluid particles
  PairConstants c;      ///< constants (kernel, grid, rho0 and the hydrostatic gradient)
  float *gx, *gy, *gz;  ///< out: grad rho per particle (kg/m^4)
  int threads;          ///< OpenMP threads
};

/// The portable build of the loop (any CPU): one pair at a time.
void pair_loop_portable(const PairLoopArgs& a);
/// The portable build of the boundary pass.
void adami_pass_portable(const AdamiArgs& a);
/// The portable build of the density gradient pass.
void density_gradient_portable(const DensityGradientArgs& a);

/// One build of the three float passes: its name and its entry points.
struct FloatKernels {
  const char* name;                                      ///< "single-avx512", "single-avx2", ...
  void (*pair_loop)(const PairLoopArgs&);                ///< the fluid pair loop
  void (*adami_pass)(const AdamiArgs&);                  ///< the boundary pass
  void (*density_gradient)(const DensityGradientArgs&);  ///< the density gradient pass
};

/// The portable build ("single-portable").
FloatKernels portable_kernels();
/// The SIMD builds of core/pair_loop_simd.cpp (one per instruction set compiled in) that this
/// CPU runs, widest first: writes at most `capacity` into out and returns how many.
int simd_kernels(FloatKernels* out, int capacity);
/// The hand-written AVX-512 build of before the SIMD source ("single-avx512-intrinsics"), kept
/// to measure against; false where this CPU or compiler has no AVX-512.
bool avx512_intrinsics_kernels(FloatKernels* out);

}  // namespace shelter
