#pragma once
/// Plain scene structs: what the solver sees after parsing. No JSON here (scene_json.h reads
/// and writes it), so the physics never depends on the file format.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace shelter {

/// A 3-vector of plain doubles, as read from a scene file.
using Vec3d = std::array<double, 3>;

/// An axis-aligned box [min, max].
struct Box {
  Vec3d min{0, 0, 0};  ///< lower corner (m)
  Vec3d max{0, 0, 0};  ///< upper corner (m)
};

/// One face of the domain box, e.g. "x-" is the face at min x.
struct Face {
  int axis = 0;        ///< 0 = x, 1 = y, 2 = z
  bool upper = false;  ///< false: the min face, true: the max face
};

/// The computational box, its wall, outflow and periodic faces.
struct Domain {
  Box box{{0, 0, 0}, {1, 1, 1}};  ///< extent (m)
  std::vector<Face> walls;        ///< free-slip wall faces
  std::vector<Face> outflow;      ///< faces through which fluid leaves (and is removed)
  std::array<bool, 3> periodic{false, false, false};  ///< periodic axes (quasi-2D slabs)
  bool no_slip = false;  ///< walls: false = free slip (the seed's), true = no slip
};

/// An initial water column: a box of water at rest, or thrown at a uniform velocity.
struct WaterColumn : Box {
  Vec3d velocity{0, 0, 0};  ///< initial velocity of its particles (m/s); default at rest
};

/// The fluid and its numerical scheme.
struct Fluid {
  double density = 1000.0;       ///< rho0 (kg/m^3)
  double viscosity = 1.0e-6;     ///< kinematic viscosity nu (m^2/s); 0 = inviscid
  /// Pressure scheme: "wcsph" or "isph"; unset in a file = "isph" when the scene has a shelter,
  /// else "wcsph" (the reader resolves it)
  std::string scheme = "wcsph";
  /// Particle shifting (Lind et al. 2012) after each step; unset in a file = on for isph, off
  /// for wcsph (the reader resolves it)
  bool shifting = false;
  double artificial_viscosity = 0.02;       ///< Monaghan alpha; 0 = off
  double density_diffusion = 0.1;           ///< delta-SPH coefficient; 0 = off
  /// The gradient the diffusion leaves alone: "hydrostatic" (Fourtakas et al. 2019) or
  /// "renormalised" (every linear field, Antuono et al. 2010)
  std::string diffusion_gradient = "hydrostatic";
  std::optional<double> sound_speed;        ///< c0 (m/s); unset = 10 x sqrt(2 g H_max)
  std::vector<WaterColumn> columns;         ///< initial water columns
  std::optional<double> still_water_depth;  ///< optional layer over the whole floor (m)
  double gravity = 9.81;                    ///< g (m/s^2), acting in -z
};

/// Particle spacing, smoothing length and time-step control.
struct Resolution {
  double dp = 0.01;               ///< fluid and wall particle spacing (m)
  std::optional<double> dp_body;  ///< body surface spacing (m); unset = dp
  double h_over_dp = 1.3;         ///< smoothing length ratio h/dp
  double cfl = 0.2;               ///< Courant number
  /// Expert override: a fixed fluid time step (s) in place of the CFL-limited one; unset =
  /// adaptive. Past the stable step the health checks end the run unstable.
  std::optional<double> fixed_dt;
  /// The relative residual |A p - b| / |b| the isph Poisson solve must reach; unset = 1e-6
  /// (PressureIsph::kTolerance). What it costs and buys: docs/accuracy-cost.md.
  std::optional<double> ppe_tolerance;
  /// Arithmetic of the fluid pair loop: "single" (float sums, the default) or "double".
  std::string precision = "single";
  /// Whether the file named the precision (the isph scheme defaults it to "double"); not part
  /// of the resolved scene.
  bool precision_given = false;
  /// Pressure of the hull's particles under wcsph: "adami" (the kernel average of Adami et al.
  /// 2012 Eq. 27, the default) or "first_order" (a linear fit at each particle's ghost node).
  std::string hull_boundary = "adami";
};

/// What a probe samples.
enum class ProbeKind { Elevation, Velocity, Pressure, Bore };

/// A named sampling point.
struct Probe {
  std::string name;  ///< column name in series.csv
  ProbeKind kind = ProbeKind::Elevation;
  Vec3d at{0, 0, 0};  ///< position; for elevation only x, y are used
};

/// End time, output cadence and the wall-clock budget.
struct TimeControl {
  double end = 1.0;            ///< simulated end time (s)
  double output_every = 0.01;  ///< series sampling interval (s)
  double max_wall_s = 3600.0;  ///< wall-clock budget; past it the run ends "timeout"
};

/// What is written besides summary and series.
struct Output {
  double vtk_every = 0.0;  ///< VTK snapshot interval (s); 0 = none
};

/// One end of the hull (bow upstream, stern downstream): its side profile is the superellipse
/// |u|^n + w^n = 1 over `length` x height, so n = 1 is a straight slope (trapezoid), n = 2 an
/// ellipse (streamline) and length 0 a vertical face (rectangular).
struct HullEnd {
  double length = 0.0;    ///< length of the shaped end as a fraction of the hull length
  double exponent = 1.0;  ///< superellipse exponent n
};

/// The parametric hull family (length along the flow x breadth x height): a box whose bow and
/// stern may be shaped (HullEnd), covering the seed's rectangle, trapezoid and streamline.
struct Hull {
  double length = 0.497;       ///< L (m)
  double breadth = 0.14;       ///< B (m)
  double height = 0.049;       ///< d (m)
  HullEnd bow;                 ///< upstream end
  HullEnd stern;               ///< downstream end
  double plan_rounding = 0.0;  ///< plan-view corner rounding (reserved: only 0 for now)
};

/// The layer between the keel and the ground: an elastomeric pad, compressed as a layer of
/// stiffness E / t per unit keel area, with a damping ratio from the material's loss factor.
struct GroundContact {
  double modulus = 5e6;        ///< compression modulus E of the pad (Pa): neoprene, Shore A 60
  double thickness = 0.005;    ///< pad thickness t (m)
  double damping_ratio = 0.1;  ///< fraction of critical damping (about half the loss factor 0.2)
};

/// How the shelter is held.
enum class Support { Fixed, Free, Moored };

/// The shelter: hull, pose, mass and support.
struct Shelter {
  Hull hull;                             ///< shape
  std::array<double, 2> position{0, 0};  ///< (x, y) of the hull's centre in plan
  double elevation = 0.0;                ///< height of the keel above the domain floor (m)
  double heading_deg = 0.0;              ///< rotation about z, degrees (0: bow towards -x)
  double mass = 1.7;                     ///< kg
  Support support =
      Support::Fixed;            ///< fixed (dynamometer), free (6 DOF) or moored (6 DOF on lines)
  double friction = 0.5;         ///< Coulomb coefficient between keel and ground
  GroundContact ground_contact;  ///< the keel-ground layer of free and moored shelters
  /// x from the `toe` bore gauge to the hull's centre; unset: the seed's 0.95 m (§4.1), or
  /// the domain's upstream end where that is nearer
  std::optional<double> toe_distance;
  Vec3d applied_force{0, 0, 0};  ///< steady external load through the centre of gravity (N, world)
};

/// One mooring line given explicitly: where it leaves the hull and where it is anchored.
struct MooringLineSpec {
  Vec3d fairlead{
      0, 0, 0};  ///< on the hull, body frame (m; origin at the keel centre, x along the length)
  Vec3d anchor{0, 0, 0};  ///< on the ground, world frame (m)
};

/// Elastic material of the line elements (for their contacts, seed Eqs. 17-20).
struct LineMaterial {
  double young_modulus = 5.0e6;  ///< E (Pa); rubber-like
  double poisson_ratio = 0.45;   ///< nu
  double density = 1150.0;       ///< kg/m^3 (a line slightly heavier than water sinks)
};

/// The elastic mooring of the seed (Ardianti et al. 2017, §3.4): lines of bonded spherical
/// elements.
struct Mooring {
  std::string layout = "corners4";        ///< "corners4", "corners4+sides2" or "explicit"
  std::vector<MooringLineSpec> lines;     ///< the lines when layout is "explicit"
  double line_length = 0.2;               ///< unstretched length of each line (m); seed lm/L = 0.4
  double stiffness = 298.0;               ///< axial stiffness of a whole line (N/m); seed 2.98 N/cm
  double diameter = 0.005;                ///< element diameter (m); seed 5 mm
  LineMaterial material;                  ///< element material
  int elements_per_line = 20;             ///< elements of a line, anchor and fairlead included
  double damping_ratio = 0.05;            ///< fraction of critical damping of bonds and contacts
  std::optional<double> breaking_strain;  ///< bond strain past which the line breaks (unset: never)
  /// The line's breaking load (N, at the scene's scale) a designer sizes it by; unset: the load
  /// that stretches the whole line to `breaking_strain` (stiffness x line_length x strain), or
  /// none when the line never breaks.
  std::optional<double> breaking_load;
  double slack = 0.0;                     ///< 1 - chord / length: > 0 slack, < 0 pretensioned
  double friction = 0.5;                  ///< Coulomb coefficient of element contacts
  double drag_coefficient = 1.2;          ///< Morison drag coefficient of a submerged element
};

/// A whole scene, SI units.
/// The scene as a Froude-scaled model of a prototype: gravity and the Froude number kept, so a
/// length scales by lambda, a time and a speed by sqrt(lambda), a force by lambda^3 rho_p /
/// rho_m (Hughes 1993, "Physical Models and Laboratory Techniques in Coastal Engineering",
/// Sec. 2.3, Table 2.3). The seed's model is at 1/30 to 1/100 (Ardianti et al. 2017, Sec. 2).
struct ModelScale {
  double lambda = 1;                ///< the prototype's length over the model's (>= 1)
  double prototype_density = 1025;  ///< the prototype's water: sea water (kg/m^3)
};

/// The site's design tsunami at full scale, as a hazard map gives it: the inundation depth and
/// flow speed at the structure. A scene that names one states its `scale`; the first water
/// column's height is then the one whose bore gives that depth and speed at the `toe` gauge
/// (scene/design_tsunami.h).
struct DesignTsunami {
  double depth_m = 0;    ///< the inundation depth at full scale (m)
  double speed_mps = 0;  ///< the flow speed at full scale (m/s)
  /// The first column's height and downstream face (its gate) as a calibration found them
  /// (optimizer/study/tsunami_calibration.h), or as a user sets them: when given they replace
  /// Ritter's first guess. {height_m, gate_x_m}, model scale.
  std::optional<std::array<double, 2>> column;
};

struct Scene {
  std::string name = "scene";      ///< short identifier
  std::string description;         ///< free text
  Domain domain;                   ///< the box
  Fluid fluid;                     ///< water and scheme
  Resolution resolution;           ///< dp, h, CFL
  std::vector<Box> obstacles;      ///< fixed boxes
  std::vector<Probe> probes;       ///< gauges
  TimeControl time;                ///< time control
  Output output;                   ///< optional outputs
  std::optional<Shelter> shelter;  ///< the shelter, when the scene has one
  std::optional<Mooring> mooring;  ///< its mooring, when the support is moored
  std::optional<ModelScale> scale;  ///< the prototype it models, when the scene states one
  std::optional<DesignTsunami> tsunami;  ///< the bore it asks for at full scale, if any
  std::string hash;                ///< sha256 of the resolved scene JSON (set by the parser)
};

/// Smoothing length h of a scene.
inline double smoothing_length(const Scene& s) {
  return s.resolution.h_over_dp * s.resolution.dp;
}

/// Layers of boundary particles behind a wall face or inside an obstacle: enough to fill the
/// kernel support 2h of a fluid particle on the face, which sees layers at 0.5, 1.5, ... dp.
inline int boundary_layers(const Scene& s) {
  return std::max(
      1, static_cast<int>(std::ceil(2.0 * smoothing_length(s) / s.resolution.dp - 0.5 - 1e-9)));
}

/// Spacing of the shelter's surface particles (dp_body, or dp).
inline double body_spacing(const Scene& s) {
  return s.resolution.dp_body.value_or(s.resolution.dp);
}

/// Whether the scene starts with any fluid.
inline bool has_fluid(const Scene& s) {
  return !s.fluid.columns.empty() || (s.fluid.still_water_depth && *s.fluid.still_water_depth > 0);
}

/// Name of a face, "x-" ... "z+".
inline std::string face_name(const Face& f) {
  return std::string(1, static_cast<char>('x' + f.axis)) + (f.upper ? "+" : "-");
}

}  // namespace shelter
