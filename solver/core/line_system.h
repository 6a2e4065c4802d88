#pragma once
/// Mooring lines as chains of bonded spherical elements, integrated in sub-steps by symplectic
/// Euler (derivation: docs/solver.md, "Derivations").
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/edem_contact.h"
#include "scene/hull_geometry.h"

namespace shelter {

/// What holds an element: nothing (it moves), the ground (anchor) or the hull (fairlead).
enum class ElementRole : std::uint8_t { Free, Anchor, Fairlead };

/// Constants shared by every element and bond of a mooring.
struct LineProperties {
  double radius = 0.0025;                 ///< element radius r (m)
  double density = 1150;                  ///< element material density (kg/m^3)
  double young_modulus = 5e6;             ///< E of the element material (Pa), for contacts
  double poisson_ratio = 0.45;            ///< nu
  double damping_ratio = 0.05;            ///< zeta of bonds and contacts
  double friction = 0.5;                  ///< Coulomb coefficient of contacts
  double line_stiffness = 298;            ///< axial stiffness of one whole line (N/m)
  std::optional<double> breaking_strain;  ///< unset: bonds never break
  std::optional<double> floor_z;          ///< height of the ground plane; unset: no ground
  double fluid_density = 0;               ///< rho of the surrounding water; 0: no hydrodynamics
  double drag_coefficient = 1.2;          ///< C_d of an element
};

/// The hull as the lines see it during one sub-step.
struct HullFrame {
  const HullGeometry* geometry =
      nullptr;  ///< shape (body frame); null: lines do not touch the hull
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< body-to-world
  Eigen::Vector3d origin{0, 0, 0};                         ///< world position of the keel centre
  Eigen::Vector3d cog{0, 0, 0};                            ///< world centre of gravity
  Eigen::Vector3d velocity{0, 0, 0};                       ///< of the centre of gravity
  Eigen::Vector3d omega{0, 0, 0};                          ///< angular velocity (world)
  /// Velocity of a world point moving with the hull.
  Eigen::Vector3d point_velocity(const Eigen::Vector3d& p) const {
    return velocity + omega.cross(p - cog);
  }
};

/// What the lines did to the hull and the ground in one sub-step.
struct LineLoads {
  Eigen::Vector3d hull_force{0, 0, 0};    ///< on the hull (N): fairlead bonds and element contacts
  Eigen::Vector3d hull_torque{0, 0, 0};   ///< about the hull's centre of gravity (N m)
  Eigen::Vector3d anchor_force{0, 0, 0};  ///< summed pull of the lines on their anchors (N)
};

/// One void bond between neighbouring elements i < j of a line.
struct LineBond {
  std::uint32_t i = 0, j = 0;         ///< element indices
  double rest_length = 0;             ///< l0 (m)
  double stiffness = 0;               ///< axial k_b (N/m)
  bool pinned = false;                ///< axial only (first and last bond of a line)
  bool broken = false;                ///< released for good
  Eigen::Vector3d shear{0, 0, 0};     ///< tangential spring displacement at the bond's middle
  Eigen::Vector3d rotation{0, 0, 0};  ///< accumulated relative rotation of j against i
  double tension = 0;                 ///< axial force of the last sub-step (N, >= 0)
  double damping = 0;                 ///< axial c_n = 2 zeta sqrt(m* k_b) (N s/m), seed Eq. 19
  double shear_stiffness = 0;         ///< k_s = k_b / (2 (1 + nu)) (N/m), seed Eq. 18
  double shear_damping = 0;           ///< c_s = c_n / sqrt(2 (1 + nu)) (N s/m), seed Eq. 20
  double bend_stiffness = 0;          ///< k_b r^2 / 4 (N m/rad)
  double twist_stiffness = 0;         ///< k_s r^2 / 2 (N m/rad)
  double rotation_damping = 0;        ///< 2 zeta sqrt(I k_bend / 2) (N m s/rad)
  double strain = 0;                  ///< (l - l0) / l0 of the last sub-step
};

/// Every line of a mooring, integrated together: the EDEM of the seed (Ardianti et al. 2017,
/// §3.4, Eqs. 15-20, after Meguro & Hakuno 1989), void bonds of the parallel-bond stiffnesses
/// of Potyondy & Cundall (2004, Int. J. Rock Mech. Min. Sci. 41, Eqs. 3-5), the element contact
/// of core/edem_contact.h, buoyancy and a Morison drag. Stable for dt < 2 / max_frequency().
class LineSystem {
 public:
  /// Element mass and inertia follow from the radius and density.
  explicit LineSystem(const LineProperties& properties);

  /// Adds a line through the given element centres; the first and last elements take the given
  /// roles (inner elements are free). The rest length of each bond is `length / (n - 1)`.
  /// Returns the line's index.
  int add_line(const std::vector<Eigen::Vector3d>& centres, double length, ElementRole first,
               ElementRole last);
  /// Adds one free element (no bonds), e.g. for contact tests.
  std::uint32_t add_element(const Eigen::Vector3d& x, const Eigen::Vector3d& v);

  /// Sets the fairlead elements from the hull's pose; `fairleads[l]` is line l's fairlead in the
  /// body frame (origin at the keel centre).
  void attach(const HullFrame& hull, const std::vector<Eigen::Vector3d>& fairleads);
  /// One sub-step of length dt under gravity g; returns the loads on hull and anchors.
  LineLoads step(double dt, const Eigen::Vector3d& g, const HullFrame& hull);

  /// Highest angular frequency of the bonds and contacts (rad/s), for the sub-step.
  double max_frequency() const;
  /// Kinetic + gravitational (relative to z = 0) + elastic energy of the free elements and bonds
  /// (J).
  double energy(const Eigen::Vector3d& g) const;
  /// Lines with a released bond.
  int broken_lines() const;
  /// Number of lines.
  int lines() const { return static_cast<int>(line_first_.size()); }
  /// Axial force in the bond at line l's fairlead end (N).
  double fairlead_tension(int l) const;
  /// Axial force in the bond at line l's anchor end (N).
  double anchor_tension(int l) const;
  /// Largest bond strain of line l in the last sub-step.
  double max_strain(int l) const;
  /// Set when a force went non-finite: the reason (empty while healthy).
  const std::string& failure() const { return failure_; }
  /// Enables bond release past the given strain.
  void set_breaking_strain(double strain) { props_.breaking_strain = strain; }
  /// Enables buoyancy and drag in water of the given density.
  void set_fluid(double density, double drag_coefficient);

  /// Element mass (kg).
  double element_mass() const { return mass_; }
  /// Element radius (m).
  double element_radius() const { return props_.radius; }

  std::vector<Eigen::Vector3d> x;     ///< element centres (world)
  std::vector<Eigen::Vector3d> v;     ///< velocities
  std::vector<Eigen::Vector3d> w;     ///< angular velocities (world); the bonds carry the relative
                                      ///< rotations, so no element keeps its own attitude
  std::vector<ElementRole> role;      ///< what holds each element
  std::vector<int> line_of;           ///< line of each element (-1: loose element)
  std::vector<Eigen::Vector3d>
      fluid_velocity;           ///< water velocity at each element (set by the caller)
  std::vector<double> wet;      ///< submerged fraction of each element in [0, 1]
  std::vector<LineBond> bonds;  ///< all bonds, line by line

 private:
  void bond_forces(double dt);
  void contact_forces(double dt, const HullFrame& hull, LineLoads& loads);
  void pair_contact(std::uint32_t a, std::uint32_t b, double dt);
  double reduced_mass(std::uint32_t a, std::uint32_t b) const;

  LineProperties props_;
  double mass_, inertia_;
  std::vector<std::uint32_t> line_first_, line_last_;  // element ranges of each line
  std::vector<std::uint32_t> bond_first_, bond_last_;  // bond ranges (last exclusive)
  std::vector<Eigen::Vector3d> force_, moment_;
  std::vector<Eigen::Vector3d> ground_shear_, hull_shear_;
  struct PairHistory {
    Eigen::Vector3d shear{0, 0, 0};
    std::uint64_t stamp = 0;
  };
  std::unordered_map<std::uint64_t, PairHistory> pair_shear_;
  std::uint64_t stamp_ = 0;
  std::vector<std::uint32_t> sweep_;  // elements ordered by x - r (sweep and prune)
  std::string failure_;
};

}  // namespace shelter
