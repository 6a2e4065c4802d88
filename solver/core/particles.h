#pragma once
/// Particle storage in structure-of-arrays form with named fields.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace shelter {

/// Reorders `field` so that new index k holds old index order[k] (the first order.size()).
template <class T>
void permute_field(std::vector<T>& field, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = field[order[k]];
  field.swap(out);
}

/// Fluid particles: state at the current step and the rates of the last force evaluation.
struct FluidParticles {
  std::vector<Eigen::Vector3d> pos;       ///< position (m)
  std::vector<Eigen::Vector3d> vel;       ///< velocity (m/s)
  std::vector<Eigen::Vector3d> acc;       ///< acceleration of the latest force pass (m/s^2)
  std::vector<Eigen::Vector3d> acc_prev;  ///< acceleration of the previous force pass
  std::vector<double> rho;                ///< density (kg/m^3)
  std::vector<double> drho;               ///< density rate of the latest force pass
  std::vector<double> drho_prev;          ///< density rate of the previous force pass
  std::vector<double> p;                  ///< pressure (Pa)
  double mass = 0;                        ///< mass of every fluid particle (kg)

  /// Calls f(field) for every per-particle field above: the one list that resize, permute and
  /// the byte count share, so that a new field cannot be forgotten by one of them.
  template <class F>
  void for_each_field(F&& f) {
    f(pos), f(vel), f(acc), f(acc_prev), f(rho), f(drho), f(drho_prev), f(p);
  }
  /// Number of particles.
  std::size_t size() const { return pos.size(); }
  /// Resizes every field (new entries zero).
  void resize(std::size_t n);
  /// Reorders every field so that new index k holds old index order[k]; `keep` of the
  /// new order is kept (a prefix), the rest dropped. Copies on `threads` OpenMP threads.
  void permute(const std::vector<std::uint32_t>& order, std::size_t keep, int threads = 1);
  /// Bytes held per particle by the fields above.
  static std::size_t bytes_per_particle();
};

/// "fluid particle 12 of 5120 at (x, y, z) m": names a particle in a failure reason (the index
/// is this step's cell order; the position is what identifies it to a user).
std::string describe_fluid_particle(const FluidParticles& f, std::size_t i);

/// Fixed boundary particles (walls and obstacles); pressure set from the fluid each step.
struct WallParticles {
  std::vector<Eigen::Vector3d> pos;  ///< position (m)
  std::vector<double> p;             ///< extrapolated pressure (Pa)
  std::vector<double> rho;           ///< density from the EOS of p
  std::vector<Eigen::Vector3d>
      vel;  ///< no-slip ghost velocity (Adami Eq. 22; empty with free slip)
  std::vector<Eigen::Vector3d> motion;  ///< velocity of a moving boundary (empty: at rest)
  std::vector<Eigen::Vector3d> accel;   ///< acceleration of a moving boundary (empty: at rest)
  /// From each particle to its ghost node across the nearest face, body axes (empty: none)
  std::vector<Eigen::Vector3d> ghost;
  double mass = 0;  ///< mass used in the fluid equations (rho0 dp^3)

  /// Number of particles.
  std::size_t size() const { return pos.size(); }
  /// Bytes held by the fields above (the ghost velocity and motion only where allocated).
  std::size_t bytes() const;
};

}  // namespace shelter
